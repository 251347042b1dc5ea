// Python values as the project file would hold them, and the file reader's verdict on them:
// a value the typed setters cannot take (a float for an integer, an unknown name) gets the
// message a file holding it would get, because it is read by the same reader.

#include "binding.h"

#include "tuft/error.h"

#include <nanobind/stl/string.h>

#include <climits>
#include <cmath>

namespace tuft::python {

Json toJson(nb::handle value) {
  if (value.is_none()) return nullptr;
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True;
  if (PyLong_Check(value.ptr())) {
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow == 0) return static_cast<std::int64_t>(integer);
    // Beyond 64 bits: a number as a JSON reader would see it.
    return PyLong_AsDouble(value.ptr());
  }
  if (PyFloat_Check(value.ptr())) return PyFloat_AsDouble(value.ptr());
  if (PyUnicode_Check(value.ptr())) return nb::cast<std::string>(value);
  if (PyDict_Check(value.ptr())) {
    Json object = Json::object();
    for (auto [key, item] : nb::borrow<nb::dict>(value)) {
      if (!PyUnicode_Check(key.ptr())) throw nb::type_error("dictionary keys must be strings");
      object[nb::cast<std::string>(key)] = toJson(item);
    }
    return object;
  }
  // numpy scalars and arrays: as the Python values they stand for.
  if (nb::hasattr(value, "tolist") && !PyList_Check(value.ptr()))
    return toJson(value.attr("tolist")());
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    Json array = Json::array();
    for (nb::handle item : value) array.push_back(toJson(item));
    return array;
  }
  throw nb::type_error(
      ("a " + nb::cast<std::string>(nb::str(value.type().attr("__name__"))) +
       " cannot be a value of a project file (numbers, strings, booleans, lists, dicts)")
          .c_str());
}

Project parsedWith(const ProjectState& state, const char* list, std::size_t index,
                   const std::string& key, const Json& value) {
  Json document = Json::parse(serializeProject(state.project));
  document[list][index][key] = value;
  // No file checks (baseDir ""), as for every edit: the head file was checked when loaded.
  return parseProject(document.dump(), state.source());
}

void ProjectState::commit(Project edited) {
  validateProject(edited, source());
  project = std::move(edited);
  ++revision;
}

} // namespace tuft::python
