#pragma once
// Mesh checks shared by the tests: closedness and manifoldness through OpenMesh, signed
// volume, finiteness.

#include "tuft/mesh.h"

// OpenMesh's PropertyT<VectorT>::push_back() appends a default-constructed (deliberately
// uninitialised) vector, which GCC 12 reports as maybe-uninitialized in every includer.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace tuft::test {

struct TopologyReport {
  bool built = false; //!< OpenMesh accepted every face (no complex edge or vertex)
  std::size_t boundaryEdges = 0;
  std::size_t nonManifoldVertices = 0;
  std::size_t faces = 0, vertices = 0, edges = 0;
  bool closedManifold() const { return built && boundaryEdges == 0 && nonManifoldVertices == 0; }
};

//! Builds an OpenMesh triangle mesh from vertices [first, first+count) and the given
//! triangles, and reports what OpenMesh sees.
inline TopologyReport checkTopology(const HairMesh& m, std::uint32_t firstVertex,
                                    std::uint32_t vertexCount, std::uint32_t firstTriangle,
                                    std::uint32_t triangleCount) {
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  Mesh mesh;
  std::vector<Mesh::VertexHandle> handles(vertexCount);
  for (std::uint32_t i = 0; i < vertexCount; ++i) {
    const glm::vec3& p = m.positions[firstVertex + i];
    handles[i] = mesh.add_vertex(Mesh::Point(p.x, p.y, p.z));
  }
  TopologyReport r;
  r.built = true;
  for (std::uint32_t t = firstTriangle; t < firstTriangle + triangleCount; ++t) {
    const std::uint32_t* v = &m.triangles[3 * std::size_t(t)];
    for (int k = 0; k < 3; ++k)
      if (v[k] < firstVertex || v[k] >= firstVertex + vertexCount) return r.built = false, r;
    const Mesh::FaceHandle f = mesh.add_face(
        handles[v[0] - firstVertex], handles[v[1] - firstVertex], handles[v[2] - firstVertex]);
    if (!f.is_valid()) r.built = false; // OpenMesh refuses faces that would be non-manifold
  }
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e)) ++r.boundaryEdges;
  for (auto v : mesh.vertices())
    if (!mesh.is_manifold(v) || mesh.is_isolated(v)) ++r.nonManifoldVertices;
  r.faces = mesh.n_faces();
  r.vertices = mesh.n_vertices();
  r.edges = mesh.n_edges();
  return r;
}

inline TopologyReport checkTopology(const HairMesh& m, const TuftRange& range) {
  return checkTopology(m, range.firstVertex, range.vertexCount, range.firstTriangle,
                       range.triangleCount);
}

//! Signed volume of a tuft's triangles (positive when they face outwards).
inline double signedVolume(const HairMesh& m, const TuftRange& range) {
  double volume = 0.0;
  for (std::uint32_t t = range.firstTriangle; t < range.firstTriangle + range.triangleCount; ++t) {
    const std::uint32_t* v = &m.triangles[3 * std::size_t(t)];
    const glm::dvec3 a(m.positions[v[0]]), b(m.positions[v[1]]), c(m.positions[v[2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

//! Whether every float array of the mesh holds finite values only.
inline bool allFinite(const HairMesh& m) {
  auto finite3 = [](const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (const auto& p : m.positions)
    if (!finite3(p)) return false;
  for (const auto& n : m.normals)
    if (!finite3(n)) return false;
  for (const auto& t : m.texCoords)
    if (!std::isfinite(t.x) || !std::isfinite(t.y)) return false;
  for (float r : m.radius)
    if (!std::isfinite(r)) return false;
  for (float s : m.arcFraction)
    if (!std::isfinite(s)) return false;
  return true;
}

//! Triangles of `r` that face against their vertex normals (the mean of the three): a normal
//! turned inwards, or a triangle wound the wrong way, shows up here. (At the sharp edge of a
//! thin ribbon the area-weighted normals of a vertex's triangles nearly cancel, so a per-vertex
//! test would read noise there.)
inline std::size_t trianglesAgainstTheirNormals(const HairMesh& m, const TuftRange& r) {
  std::size_t wrong = 0;
  for (std::uint32_t t = r.firstTriangle; t < r.firstTriangle + r.triangleCount; ++t) {
    const std::uint32_t* v = &m.triangles[3 * std::size_t(t)];
    const glm::dvec3 a(m.positions[v[0]]), b(m.positions[v[1]]), c(m.positions[v[2]]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    if (!(glm::length(face) > 1e-14)) continue; // no direction
    const glm::dvec3 normals =
        glm::dvec3(m.normals[v[0]]) + glm::dvec3(m.normals[v[1]]) + glm::dvec3(m.normals[v[2]]);
    if (glm::dot(face, normals) <= 0.0) ++wrong;
  }
  return wrong;
}

} // namespace tuft::test
