// The head a hairstyle grows on. The core keeps head meshes VTK-free (tuft/head.h) but reads
// no mesh file itself: its readers are the VTK bridge's (tuft/vtk/head_io.h). Here a file's
// triangles come from tuft/_heads.py (the bundled heads' PLY without VTK, other formats
// through VTK's wheel when it is installed), and everything after the reading is the core's
// (tuft/head_load.h: orientation, transform, the bundled heads' metadata, H), as for the
// command-line tool, so that a project's head is the same mesh, to the bit.

#include "binding.h"

#include "tuft/error.h"
#include "tuft/head_load.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <filesystem>

namespace tuft::python {

using namespace nb::literals;

Head::Head(HeadMesh m) : mesh(std::move(m)), surface(std::make_shared<const HeadSurface>(mesh)) {}

namespace {

nb::object heads() {
  return nb::module_::import_("tuft._heads");
}

// `value` as a C-contiguous numpy array of `dtype` (any array-like: lists, other dtypes).
nb::object asArray(nb::handle value, const char* dtype) {
  nb::module_ np = nb::module_::import_("numpy");
  return np.attr("ascontiguousarray")(value, "dtype"_a = dtype);
}

// A HeadMesh from vertex and triangle arrays of any array-like kind; the triangles' indices
// are checked against the vertices (validateHead) after negative ones are refused here.
HeadMesh headFromArrays(nb::handle vertices, nb::handle triangles, const std::string& name) {
  const auto v = nb::cast<nb::ndarray<const double, nb::c_contig, nb::device::cpu>>(
      asArray(vertices, "float64"));
  const auto t = nb::cast<nb::ndarray<const std::int64_t, nb::c_contig, nb::device::cpu>>(
      asArray(triangles, "int64"));
  if (v.ndim() != 2 || v.shape(1) != 3)
    throw InvalidInput(name + ": vertices must be an array of shape (n, 3)");
  if (t.ndim() != 2 || t.shape(1) != 3)
    throw InvalidInput(name + ": triangles must be an array of shape (m, 3)");
  HeadMesh head;
  head.name = name;
  head.vertices.resize(v.shape(0));
  for (std::size_t i = 0; i < v.shape(0); ++i)
    head.vertices[i] = Vec3(v.data()[3 * i], v.data()[3 * i + 1], v.data()[3 * i + 2]);
  head.triangles.resize(t.shape(0));
  for (std::size_t i = 0; i < t.shape(0); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int64_t index = t.data()[3 * i + k];
      if (index < 0 || index > std::int64_t(UINT32_MAX))
        throw InvalidInput(name + ": triangle " + std::to_string(i) + " refers to vertex " +
                           std::to_string(index) + " of " + std::to_string(v.shape(0)));
      head.triangles[i][k] = static_cast<std::uint32_t>(index);
    }
  return head;
}

// A head file as stored (tuft/head_load.h's HeadFileReader): its triangles from
// tuft/_heads.py, in the file's frame.
HeadMesh readStoredHead(const std::string& path) {
  nb::tuple arrays = nb::cast<nb::tuple>(heads().attr("read_mesh")(path));
  return headFromArrays(arrays[0], arrays[1], path);
}

std::string dataDirectory() {
  return nb::cast<std::string>(heads().attr("data_directory")());
}

Axis axisArgument(const std::string& text, const char* what) {
  return parseAxis(text, what);
}

template <class T, std::size_t Columns, class Source>
nb::ndarray<nb::numpy, T> copiedArray(const Source& rows, std::size_t count) {
  T* data = new T[count * Columns];
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < Columns; ++k) data[Columns * i + k] = static_cast<T>(rows[i][k]);
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return nb::ndarray<nb::numpy, T>(data, {count, Columns}, owner);
}

} // namespace

std::shared_ptr<Head> headFor(ProjectState& state) {
  // The messages name the head file (or the builtin), not the project: as the command-line
  // tool says them (libtuft/vtk scene.cpp).
  if (!state.head)
    state.head = std::make_shared<Head>(
        loadHead(state.project.head, state.folder, dataDirectory(), readStoredHead));
  return state.head;
}

void bindHead(nb::module_& m) {
  nb::class_<Head>(m, "Head",
                   "A head mesh in the modelling frame (Z up, the face towards -Y) with its "
                   "reference point H (``center``), as the generator and the sweep use it.")
      .def(
          "__init__",
          [](Head* self, nb::handle vertices, nb::handle triangles,
             std::optional<std::array<double, 3>> center, const std::string& name) {
            HeadMesh head = headFromArrays(vertices, triangles, name.empty() ? "head" : name);
            validateHead(head, head.name);
            head.center =
                center ? Vec3((*center)[0], (*center)[1], (*center)[2]) : fitCraniumCenter(head);
            validateHead(head, head.name);
            new (self) Head(std::move(head));
          },
          "vertices"_a, "triangles"_a, "center"_a = nb::none(), "name"_a = "",
          "A head from vertex positions (n x 3) and triangles (m x 3 vertex indices), already "
          "in the modelling frame. ``center`` is H; by default the centre of the sphere fitted "
          "to the upper half of the mesh, as for an imported head file. Raises ProjectError "
          "for a mesh the generator cannot use (no triangles, a non-finite vertex, an index out "
          "of range).")
      .def_static(
          "builtin",
          [](const std::string& name) {
            return Head(loadBuiltinHead(name, dataDirectory(), readStoredHead));
          },
          "name"_a = "mannequin",
          "A bundled head (``tuft.builtin_heads()`` lists them) with its stored H.")
      .def_static(
          "read",
          [](const std::filesystem::path& path, const std::string& up, const std::string& front) {
            HeadMesh head = readHead(path.string(), axisArgument(up, "up"),
                                     axisArgument(front, "front"), readStoredHead);
            head.center = fitCraniumCenter(head);
            return Head(std::move(head));
          },
          "path"_a, "up"_a = "+z", "front"_a = "-y",
          "A head file rotated from its ``up`` and ``front`` axes (``\"+x\"`` .. ``\"-z\"``) "
          "into the modelling frame, with H fitted to its cranium. PLY is read without VTK; "
          "OBJ, STL and VTP need VTK's wheel (``pip install vtk``).")
      .def_prop_ro(
          "vertices",
          [](const Head& h) {
            return copiedArray<double, 3>(h.mesh.vertices, h.mesh.vertices.size());
          },
          nb::rv_policy::automatic, "Vertex positions, float64, shape (n, 3) (a copy).")
      .def_prop_ro(
          "triangles",
          [](const Head& h) {
            return copiedArray<std::uint32_t, 3>(h.mesh.triangles, h.mesh.triangles.size());
          },
          nb::rv_policy::automatic, "Vertex indices, uint32, shape (m, 3) (a copy).")
      .def_prop_ro(
          "center",
          [](const Head& h) {
            return std::array<double, 3>{h.mesh.center.x, h.mesh.center.y, h.mesh.center.z};
          },
          "H, the head reference point (x, y, z).")
      .def_prop_ro(
          "name", [](const Head& h) { return h.mesh.name; },
          "Where it came from: the builtin's name or the file.")
      .def(
          "to_vtk",
          [](nb::handle self) {
            return nb::module_::import_("tuft._vtk").attr("head_to_vtk")(self);
          },
          nb::sig("def to_vtk(self) -> object"),
          "The head as a vtkPolyData (double points, triangle cells). Needs VTK's wheel.")
      .def(
          "to_pyvista",
          [](nb::handle self) {
            return nb::module_::import_("tuft._vtk").attr("head_to_pyvista")(self);
          },
          nb::sig("def to_pyvista(self) -> object"),
          "The head as a pyvista.PolyData. Needs PyVista.")
      .def("__repr__", [](const Head& h) {
        return "<tuft.Head " + h.mesh.name + ": " + std::to_string(h.mesh.vertices.size()) +
               " vertices, " + std::to_string(h.mesh.triangles.size()) + " triangles>";
      });
}

} // namespace tuft::python
