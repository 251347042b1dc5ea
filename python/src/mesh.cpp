// tuft.Mesh: the swept hair (tuft/mesh.h). Its arrays are numpy views of the core's own
// buffers, without a copy: each view keeps the Mesh alive, and they are read-only, because
// the mesh they show is what the sweep made (copy one to change it).

#include "binding.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>

#include <cstring>

namespace tuft::python {

namespace {

struct Mesh {
  HairMesh mesh;
  std::string projectName;
  std::shared_ptr<const Hairstyle> hairstyle;
};

template <class T> using View = nb::ndarray<nb::numpy, const T, nb::c_contig>;

// A read-only view of `count` x `columns` values at `data`, owned by the Mesh `owner`.
template <class T>
View<T> view(const Mesh& owner, const void* data, std::size_t count, std::size_t columns) {
  static const T none[3]{};
  const T* values = count ? static_cast<const T*>(data) : none;
  nb::handle self = nb::find(&owner);
  if (columns == 1) return View<T>(values, {count}, self);
  return View<T>(values, {count, columns}, self);
}

// Every vertex's colour, its tuft's (the .vtp export's "Colors": libtuft/vtk polydata.cpp),
// the default tuft colour outside every range.
nb::ndarray<nb::numpy, std::uint8_t> colors(const Mesh& m) {
  const std::size_t n = m.mesh.vertexCount();
  auto* rgb = new std::uint8_t[3 * n + 1];
  const auto fill = [&](std::size_t first, std::size_t count, const Color& c) {
    for (std::size_t i = first; i < first + count; ++i) {
      rgb[3 * i] = c.r;
      rgb[3 * i + 1] = c.g;
      rgb[3 * i + 2] = c.b;
    }
  };
  fill(0, n, Color{});
  for (const TuftRange& r : m.mesh.tufts) {
    const std::size_t end = std::min<std::size_t>(std::size_t(r.firstVertex) + r.vertexCount, n);
    if (r.firstVertex < end) fill(r.firstVertex, end - r.firstVertex, r.color);
  }
  nb::capsule owner(rgb, [](void* p) noexcept { delete[] static_cast<std::uint8_t*>(p); });
  return nb::ndarray<nb::numpy, std::uint8_t>(rgb, {n, 3}, owner);
}

} // namespace

nb::object wrapMesh(HairMesh&& mesh, std::string projectName,
                    std::shared_ptr<const Hairstyle> hairstyle) {
  return nb::cast(Mesh{std::move(mesh), std::move(projectName), std::move(hairstyle)},
                  nb::rv_policy::move);
}

void bindMesh(nb::module_& m) {
  nb::class_<Mesh>(m, "Mesh",
                   "The swept hair: every tuft's closed tube in one set of flat arrays "
                   "(numpy views of the core's buffers, read-only, no copies).")
      .def_prop_ro(
          "points",
          [](const Mesh& s) {
            return view<float>(s, s.mesh.positions.data(), s.mesh.vertexCount(), 3);
          },
          nb::rv_policy::automatic, "Vertex positions, float32, shape (n, 3).")
      .def_prop_ro(
          "normals",
          [](const Mesh& s) {
            return view<float>(s, s.mesh.normals.data(), s.mesh.vertexCount(), 3);
          },
          nb::rv_policy::automatic, "Unit outward normals, float32, shape (n, 3).")
      .def_prop_ro(
          "uv",
          [](const Mesh& s) {
            return view<float>(s, s.mesh.texCoords.data(), s.mesh.vertexCount(), 2);
          },
          nb::rv_policy::automatic,
          "Texture coordinates, float32, shape (n, 2): u around the tuft in [0, 1), v from "
          "the root (0) to the tip (1).")
      .def_prop_ro(
          "radius",
          [](const Mesh& s) {
            return view<float>(s, s.mesh.radius.data(), s.mesh.vertexCount(), 1);
          },
          nb::rv_policy::automatic, "Tube radius at each vertex's ring, float32, shape (n,).")
      .def_prop_ro(
          "arc_fraction",
          [](const Mesh& s) {
            return view<float>(s, s.mesh.arcFraction.data(), s.mesh.vertexCount(), 1);
          },
          nb::rv_policy::automatic,
          "Arc-length fraction s in [0, 1] of each vertex's ring, float32, shape (n,).")
      .def_prop_ro(
          "tuft_id",
          [](const Mesh& s) {
            return view<std::int32_t>(s, s.mesh.vertexTuft.data(), s.mesh.vertexCount(), 1);
          },
          nb::rv_policy::automatic, "The tuft id of each vertex, int32, shape (n,).")
      .def_prop_ro(
          "triangles",
          [](const Mesh& s) {
            return view<std::uint32_t>(s, s.mesh.triangles.data(), s.mesh.triangleCount(), 3);
          },
          nb::rv_policy::automatic, "Vertex indices, uint32, shape (m, 3), outward-oriented.")
      .def_prop_ro(
          "triangle_tuft_id",
          [](const Mesh& s) {
            return view<std::int32_t>(s, s.mesh.triangleTuft.data(), s.mesh.triangleCount(), 1);
          },
          nb::rv_policy::automatic, "The tuft id of each triangle, int32, shape (m,).")
      .def_prop_ro("colors", &colors, nb::rv_policy::automatic,
                   "Each vertex's tuft colour (sRGB), uint8, shape (n, 3) (computed: a new "
                   "array).")
      .def_prop_ro(
          "tuft_ranges",
          [](const Mesh& s) {
            const std::size_t k = s.mesh.tufts.size();
            auto* rows = new std::int64_t[5 * k + 1];
            for (std::size_t i = 0; i < k; ++i) {
              const TuftRange& r = s.mesh.tufts[i];
              const std::int64_t row[5] = {r.tuftId, r.firstVertex, r.vertexCount, r.firstTriangle,
                                           r.triangleCount};
              std::memcpy(rows + 5 * i, row, sizeof row);
            }
            nb::capsule owner(rows,
                              [](void* p) noexcept { delete[] static_cast<std::int64_t*>(p); });
            return nb::ndarray<nb::numpy, std::int64_t>(rows, {k, 5}, owner);
          },
          nb::rv_policy::automatic,
          "One row per tuft, in order: tuft id, first vertex, vertex count, first triangle, "
          "triangle count (int64, shape (k, 5)).")
      .def_prop_ro(
          "vertex_count", [](const Mesh& s) { return s.mesh.vertexCount(); }, "Number of vertices.")
      .def_prop_ro(
          "triangle_count", [](const Mesh& s) { return s.mesh.triangleCount(); },
          "Number of triangles.")
      .def_prop_ro(
          "bounds",
          [](const Mesh& s) {
            const Bounds b = s.mesh.bounds();
            if (b.empty()) return nb::object(nb::none());
            return nb::object(nb::make_tuple(std::array<double, 3>{b.min.x, b.min.y, b.min.z},
                                             std::array<double, 3>{b.max.x, b.max.y, b.max.z}));
          },
          nb::sig("def bounds(self, /) -> tuple[tuple[float, float, float], "
                  "tuple[float, float, float]] | None"),
          "(min, max) corners of the positions; None for an empty mesh.")
      .def_prop_ro(
          "project_name", [](const Mesh& s) { return s.projectName; },
          "The name of the project it was swept from.")
      .def(
          "to_vtk",
          [](nb::handle self) { return nb::module_::import_("tuft._vtk").attr("to_vtk")(self); },
          nb::sig("def to_vtk(self) -> object"),
          "The mesh as a vtkPolyData with the arrays and names of ``tuft export`` 's .vtp "
          "(Normals, TCoords, Radius, ArcFraction, TuftId, Colors; cell TuftId; field "
          "FormatVersion, ProjectName), sharing the buffers where VTK can. Needs VTK's wheel.")
      .def(
          "to_pyvista",
          [](nb::handle self) {
            return nb::module_::import_("tuft._vtk").attr("to_pyvista")(self);
          },
          nb::sig("def to_pyvista(self) -> object"),
          "The mesh as a pyvista.PolyData (to_vtk wrapped). Needs PyVista.")
      .def("__repr__", [](const Mesh& s) {
        return "<tuft.Mesh \"" + s.projectName + "\": " + std::to_string(s.mesh.tufts.size()) +
               " tufts, " + std::to_string(s.mesh.vertexCount()) + " points, " +
               std::to_string(s.mesh.triangleCount()) + " triangles>";
      });
}

} // namespace tuft::python
