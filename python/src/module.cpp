// The module tuft._tuft; the package tuft (python/tuft/__init__.py) re-exports it.

#include "binding.h"

#include "tuft/error.h"
#include "tuft/project.h"

namespace tuft::python {

NB_MODULE(_tuft, m) {
  m.doc() = "The tuft geometry core: project files, fills and the sweep (docs/python.md).";
  // The core's error classes (tuft/error.h). Translators are tried newest first: the
  // subclasses come after their bases.
  nb::exception<tuft::Error> error(m, "Error", PyExc_RuntimeError);
  nb::exception<tuft::InvalidInput> projectError(m, "ProjectError", PyExc_ValueError);
  nb::exception<tuft::LimitExceeded> limitError(m, "LimitError", projectError);
  nb::exception<tuft::IoError> fileError(m, "FileError", PyExc_OSError);
  error.attr("__doc__") = "A failure of the core that is none of the others.";
  projectError.attr("__doc__") =
      "A project, a value or a head the core does not accept; the message names the file, the "
      "JSON path and the reason, as the project file reader says it. Nothing was changed.";
  limitError.attr("__doc__") =
      "A ProjectError for asking more than a documented limit (triangles, tufts, points).";
  fileError.attr("__doc__") = "A file could not be read or written (the reason is the system's).";
  m.attr("FORMAT_VERSION") = kProjectFormatVersion;
  // VTK arrays made by Mesh.to_vtk keep their Mesh alive for as long as VTK keeps them, which
  // can be past the interpreter's end: no instance is lost, nanobind just cannot see that.
  nb::set_leak_warnings(false);

  bindHead(m);
  bindProject(m);
  bindMesh(m);
}

} // namespace tuft::python
