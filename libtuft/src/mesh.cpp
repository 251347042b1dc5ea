#include "tuft/mesh.h"

#include "tuft/error.h"

#include <algorithm>
#include <string>

namespace tuft {

namespace {

// Whether every array of `piece` has the size its vertex and triangle counts give.
bool consistent(const HairMesh& piece) {
  const std::size_t v = piece.positions.size();
  return piece.normals.size() == v && piece.texCoords.size() == v && piece.radius.size() == v &&
         piece.arcFraction.size() == v && piece.triangles.size() % 3 == 0;
}

// Whether the vertex range [first, end) and the triangle range [firstTriangle, triangleEnd)
// lie inside every array of `mesh`.
bool inside(const HairMesh& mesh, std::size_t end, std::size_t triangleEnd) {
  return end <= mesh.positions.size() && end <= mesh.normals.size() &&
         end <= mesh.texCoords.size() && end <= mesh.radius.size() &&
         end <= mesh.arcFraction.size() && end <= mesh.vertexTuft.size() &&
         3 * triangleEnd <= mesh.triangles.size() && triangleEnd <= mesh.triangleTuft.size();
}

// Copies source over v[first, first + source.size()).
template <class T> void copyAt(const MeshArray<T>& source, MeshArray<T>& v, std::size_t first) {
  std::copy(source.begin(), source.end(), v.begin() + std::ptrdiff_t(first));
}

} // namespace

std::size_t HairMesh::byteSize() const {
  return positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
         texCoords.size() * sizeof(glm::vec2) + radius.size() * sizeof(float) +
         arcFraction.size() * sizeof(float) + vertexTuft.size() * sizeof(std::int32_t) +
         triangles.size() * sizeof(std::uint32_t) + triangleTuft.size() * sizeof(std::int32_t);
}

Bounds HairMesh::bounds() const {
  Bounds b;
  for (const glm::vec3& p : positions) b.extend(Vec3(p));
  return b;
}

void HairMesh::clear() {
  positions.clear();
  normals.clear();
  texCoords.clear();
  radius.clear();
  arcFraction.clear();
  vertexTuft.clear();
  triangles.clear();
  triangleTuft.clear();
  tufts.clear();
}

void writeTuftRange(HairMesh& mesh, std::size_t index, const HairMesh& piece, std::int32_t id,
                    const Color& color) {
  if (index >= mesh.tufts.size())
    throw InvalidInput("writeTuftRange: tuft index " + std::to_string(index) +
                       " is outside a mesh of " + std::to_string(mesh.tufts.size()) + " tufts");
  TuftRange& range = mesh.tufts[index];
  if (!consistent(piece) || piece.vertexCount() != range.vertexCount ||
      piece.triangleCount() != range.triangleCount)
    throw InvalidInput("writeTuftRange: a tuft of " + std::to_string(piece.vertexCount()) +
                       " vertices and " + std::to_string(piece.triangleCount()) +
                       " triangles does not fit tufts[" + std::to_string(index) + "] (id " +
                       std::to_string(range.tuftId) + ") of " + std::to_string(range.vertexCount) +
                       " and " + std::to_string(range.triangleCount));
  const std::size_t first = range.firstVertex, firstTriangle = range.firstTriangle;
  if (!inside(mesh, first + range.vertexCount, firstTriangle + range.triangleCount))
    throw InvalidInput("writeTuftRange: tufts[" + std::to_string(index) + "] (id " +
                       std::to_string(range.tuftId) + ") lies outside the mesh arrays");
  copyAt(piece.positions, mesh.positions, first);
  copyAt(piece.normals, mesh.normals, first);
  copyAt(piece.texCoords, mesh.texCoords, first);
  copyAt(piece.radius, mesh.radius, first);
  copyAt(piece.arcFraction, mesh.arcFraction, first);
  std::fill_n(mesh.vertexTuft.begin() + std::ptrdiff_t(first), range.vertexCount, id);
  // The piece's triangles index its own vertices from 0.
  const auto shift = static_cast<std::uint32_t>(first);
  std::uint32_t* indices = mesh.triangles.data() + 3 * firstTriangle;
  const std::uint32_t* source = piece.triangles.data();
  for (std::size_t i = 0, n = piece.triangles.size(); i < n; ++i) indices[i] = source[i] + shift;
  std::fill_n(mesh.triangleTuft.begin() + std::ptrdiff_t(firstTriangle), range.triangleCount, id);
  range.tuftId = id;
  range.color = color;
}

void HairMesh::resize(std::size_t vertices, std::size_t triangleCount) {
  positions.resize(vertices);
  normals.resize(vertices);
  texCoords.resize(vertices);
  radius.resize(vertices);
  arcFraction.resize(vertices);
  vertexTuft.resize(vertices);
  triangles.resize(3 * triangleCount);
  triangleTuft.resize(triangleCount);
}

void appendTuft(HairMesh& out, const HairMesh& piece, std::int32_t id, const Color& color) {
  if (!consistent(piece))
    throw InvalidInput("appendTuft: the tuft's arrays do not have one entry per vertex");
  TuftRange range;
  range.tuftId = id;
  range.firstVertex = static_cast<std::uint32_t>(out.vertexCount());
  range.vertexCount = static_cast<std::uint32_t>(piece.vertexCount());
  range.firstTriangle = static_cast<std::uint32_t>(out.triangleCount());
  range.triangleCount = static_cast<std::uint32_t>(piece.triangleCount());
  range.color = color;
  out.resize(out.vertexCount() + piece.vertexCount(), out.triangleCount() + piece.triangleCount());
  out.tufts.push_back(range);
  writeTuftRange(out, out.tufts.size() - 1, piece, id, color);
}

} // namespace tuft
