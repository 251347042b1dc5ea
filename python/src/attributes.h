#pragma once
// The attributes of tufts and fills: their Python names, the project file's keys, and how a
// value is read into the core's structs. A value that has the file's JSON type is applied
// here (and the edited project validated: tuft/project.h's validateProject); one that has not
// (a float for d, an unknown shape name) is read by the file reader itself (parsedWith), so
// that it gets the message a file holding it gets.

#include "binding.h"

#include <string>
#include <vector>

namespace tuft::python {

//! One attribute: its Python name and its key in the project file.
struct Attribute {
  const char* python;
  const char* file;
  const char* doc;
};

//! The writable attributes of a tuft and of a fill.
const std::vector<Attribute>& tuftAttributes();
const std::vector<Attribute>& fillAttributes();

//! The file key of a Python attribute name; throws AttributeError for an unknown one.
const Attribute& tuftAttribute(const std::string& python);
const Attribute& fillAttribute(const std::string& python);

//! Sets `tuft`'s attribute from `value` when the value has the file's type; false when it has
//! not (nothing changed then).
bool applyTuft(Tuft& tuft, const Attribute& attribute, const Json& value);
bool applyFill(Fill& fill, const Attribute& attribute, const Json& value);

//! The attribute's value as Python sees it.
nb::object tuftValue(const Tuft& tuft, const Attribute& attribute);
nb::object fillValue(const Fill& fill, const Attribute& attribute);

} // namespace tuft::python
