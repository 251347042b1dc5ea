#pragma once
// Small hair meshes built by hand for the VTK bridge tests, with every number known.

#include "tuft/mesh.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace tuft::test {

// One tuft as an octahedron: root apex (z = -1), a ring of 4 vertices of radius 1 in z = 0,
// tip apex (z = +1), around `center`. 6 vertices, 8 outward-oriented triangles: the layout
// of a swept tuft with sides = 4 and one ring.
inline void appendOctahedronTuft(HairMesh& mesh, std::int32_t id, const glm::vec3& center,
                                 Color color) {
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  const auto firstTriangle = static_cast<std::uint32_t>(mesh.triangleCount());
  auto add = [&](const glm::vec3& offset, glm::vec2 uv, float radius, float s) {
    mesh.positions.push_back(center + offset);
    mesh.normals.push_back(glm::normalize(offset));
    mesh.texCoords.push_back(uv);
    mesh.radius.push_back(radius);
    mesh.arcFraction.push_back(s);
    mesh.vertexTuft.push_back(id);
  };
  add({0, 0, -1}, {0, 0}, 0, 0);
  const glm::vec3 ring[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int i = 0; i < 4; ++i) add(ring[i], {i / 4.0f, 0.5f}, 1, 0.5f);
  add({0, 0, 1}, {0, 1}, 0, 1);
  const std::uint32_t root = first, tip = first + 5;
  for (std::uint32_t i = 0; i < 4; ++i) {
    const std::uint32_t a = first + 1 + i, b = first + 1 + (i + 1) % 4;
    mesh.triangles.insert(mesh.triangles.end(), {b, a, root}); // faces down
    mesh.triangles.insert(mesh.triangles.end(), {a, b, tip});  // faces up
    mesh.triangleTuft.push_back(id);
    mesh.triangleTuft.push_back(id);
  }
  TuftRange range;
  range.tuftId = id;
  range.firstVertex = first;
  range.vertexCount = 6;
  range.firstTriangle = firstTriangle;
  range.triangleCount = 8;
  range.color = color;
  mesh.tufts.push_back(range);
}

constexpr Color kRed{200, 30, 40};
constexpr Color kGreen{20, 180, 60};

// Two octahedron tufts: id 7 (red) around the origin, id 9 (green) around (3, 0, 0).
// 12 vertices, 16 triangles, bounds x -1..4, y -1..1, z -1..1.
inline HairMesh twoTufts() {
  HairMesh mesh;
  appendOctahedronTuft(mesh, 7, {0, 0, 0}, kRed);
  appendOctahedronTuft(mesh, 9, {3, 0, 0}, kGreen);
  return mesh;
}

} // namespace tuft::test
