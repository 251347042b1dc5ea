#pragma once
// The Python module tuft._tuft (docs/python.md): a project with its tufts and fills as live
// objects, the head it grows on, and the swept hair as numpy arrays. Every edit goes through
// the core's edit API (tuft/edits.h) and is validated with the project file's rules and
// messages (validateProject) before it replaces the project.

#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/project.h"

#include <nanobind/nanobind.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace tuft::python {

namespace nb = nanobind;
//! JSON in the project file's key order (the reader reports the first bad key of an object).
using Json = nlohmann::ordered_json;

//! A head mesh with its ray queries, built once and shared by every project that uses it.
struct Head {
  HeadMesh mesh;
  std::shared_ptr<const HeadSurface> surface;
  explicit Head(HeadMesh m);
};

//! One project as Python sees it. Tuft and Fill objects hold the state and an id, so that
//! they always show the current project.
struct ProjectState {
  Project project;
  std::string path;           //!< the file it was loaded from or last saved to; empty for a new one
  std::string folder;         //!< where relative head paths are resolved: the file's folder or "."
  std::shared_ptr<Head> head; //!< loaded on first use (headFor), or set by the user
  std::uint64_t revision = 0; //!< counts the edits, for the generated hairstyle's cache
  std::shared_ptr<const Hairstyle> hairstyle; //!< of `revision` and `head`, when generated
  std::uint64_t hairstyleRevision = 0;

  //! What messages name the project by: its file, or "project".
  std::string source() const { return path.empty() ? std::string("project") : path; }
  //! Validates `edited` (InvalidInput with the file format's message) and makes it current.
  void commit(Project edited);
};

//! The head of the state's project (loading it through the head reference on first use).
std::shared_ptr<Head> headFor(ProjectState& state);

//! A Python value as JSON, the way a project file would hold it (numpy values included).
//! TypeError for what JSON cannot hold.
Json toJson(nb::handle value);

//! The project `state` holds with `list`[`index`].`key` (JSON path keys, e.g. "curl") set to
//! `value` as the project file reader would read it; throws the reader's InvalidInput (the
//! same message as a file holding that value) when it cannot.
Project parsedWith(const ProjectState& state, const char* list, std::size_t index,
                   const std::string& key, const Json& value);

void bindHead(nb::module_& m);
void bindProject(nb::module_& m);
void bindMesh(nb::module_& m);

//! Wraps a swept mesh into the Python Mesh (defined in mesh.cpp).
nb::object wrapMesh(HairMesh&& mesh, std::string projectName,
                    std::shared_ptr<const Hairstyle> hairstyle);

} // namespace tuft::python
