#pragma once
//! \file json_io.h
//! Internal to libtuft: reading JSON text into a document without ever crashing, and writing
//! a document in the project file's layout. nlohmann-json stays behind this header's users
//! (it is a private dependency of tuft_core and never appears in public headers).

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tuft::json_io {

//! Objects keep their keys in document order, so that the first unknown key reported is the
//! first one in the file and written files keep the schema's key order.
using Json = nlohmann::ordered_json;

//! How deeply arrays and objects may nest; the project format needs 4 levels.
constexpr int kMaxNesting = 64;

//! The part of a document that its reader reads (for a project: docs/project-format.md, "Keys").
//! parseText builds only that part: the value of a key the shape does not know, the content of
//! a container where a scalar or the other kind of container is expected, and the elements of
//! an array after its first element of the wrong kind are checked for syntax and nesting but
//! not kept, so that what the reader never looks at costs no memory (docs/reliability.md,
//! "Limits"). A key the shape does not know stays in its object (as a discarded value), so that
//! the reader can still report it.
struct Shape {
  enum class Kind { Any, Scalar, Array, Object };
  Kind kind = Kind::Any;          //!< Any: everything below is kept
  const Shape* element = nullptr; //!< Array: the shape of every element (nullptr: Any)
  //! Array: the elements kept; later ones are only counted (elementCount), for a reader that
  //! refuses an array longer than this before it reads any element.
  std::size_t maxElements = static_cast<std::size_t>(-1);
  std::vector<std::pair<std::string, const Shape*>> members; //!< Object: the keys it knows
  //! The shape of member `key`, or nullptr when the object does not know it.
  const Shape* member(const std::string& key) const;
};

//! Parses JSON text (strict: no comments, no trailing text, UTF-8 strings). Throws
//! InvalidInput "<source>: line L, column C: <reason>" for syntax errors and nesting deeper
//! than kMaxNesting, "<source>: <json path>: duplicate key" for a key given twice in one
//! object, and "<source>: <json path>: expected a finite number" for a number that overflows
//! a double (1e999). An empty (or all-whitespace) text is "<source>: top level: the file is
//! empty". Messages are valid UTF-8 whatever the text: a byte of the text quoted in a reason
//! that is not part of valid UTF-8 is written as \xHH.
//! With a `shape`, only what it describes is built (Shape); a container that is not kept, in
//! place of a scalar or of the other kind of container, is stored as a stand-in that
//! describe() names as "an array" or "an object" (and that is_number() but is not finite, so a
//! reader's number check refuses it as it would the container). Nothing that is not kept is
//! checked for duplicate keys. Memory: see docs/reliability.md, "Limits".
Json parseText(const std::string& text, const std::string& source, const Shape* shape = nullptr);

//! The number of elements of an array as the text has them: size(), or for an array cut at its
//! Shape's maxElements, the length the text gave (such an array ends in a marker element, so
//! that its size() is larger than maxElements too). 0 for a value that is not an array.
std::size_t elementCount(const Json& array);

//! "line L, column C" of the 1-based byte position `position` (nlohmann's count of bytes read
//! when an error is found; a position past the end is the end of the text). Columns count
//! bytes.
std::string lineColumn(const std::string& text, std::size_t position);

//! The value as a short phrase for "got ..." in messages: strings quoted (at most 40 bytes
//! shown), numbers as formatNumber, true/false/null, "an array", "an object".
std::string describe(const Json& value);

//! The shortest decimal text that reads back as exactly `value`, with a plain exponent
//! ("0.05", "-1", "1e12", "2.5e-7"); "inf", "-inf" and "nan" for the rest.
std::string formatNumber(double value);

//! The document as text: 2-space indent, objects one key per line, arrays of scalars on one
//! line ([1.5, 2, 3]), other arrays one element per line, a final newline. Numbers are written
//! so that they read back exactly; invalid UTF-8 in strings is replaced (U+FFFD) rather than
//! thrown on.
std::string writeText(const Json& document);

//! Whether `text` is valid UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool validUtf8(const std::string& text);

} // namespace tuft::json_io
