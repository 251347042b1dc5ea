#pragma once
//! \file shapes.h
//! Small closed meshes for tests, built exactly so that tests can state exact expectations.

#include "tuft/head.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace tuft::test {

//! An icosphere: the icosahedron with every triangle split in four `subdivisions` times, every
//! vertex projected onto the sphere. Closed, 2-manifold, outward-oriented; 20 * 4^s triangles,
//! 10 * 4^s + 2 vertices. H is the centre.
inline HeadMesh icosphere(int subdivisions = 3, double radius = 1.0, Vec3 center = Vec3(0.0)) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> unit = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                            {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                            {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (Vec3& v : unit) v = glm::normalize(v);
  std::vector<std::array<std::uint32_t, 3>> tris = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::pair<std::uint32_t, std::uint32_t> key(std::min(a, b), std::max(a, b));
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      unit.push_back(glm::normalize(unit[a] + unit[b]));
      const auto index = static_cast<std::uint32_t>(unit.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    finer.reserve(tris.size() * 4);
    for (const auto& t : tris) {
      const std::uint32_t ab = midpoint(t[0], t[1]);
      const std::uint32_t bc = midpoint(t[1], t[2]);
      const std::uint32_t ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    tris = std::move(finer);
  }
  HeadMesh mesh;
  mesh.name = "icosphere";
  mesh.vertices.reserve(unit.size());
  for (const Vec3& v : unit) mesh.vertices.push_back(center + radius * v);
  mesh.triangles = std::move(tris);
  mesh.center = center;
  return mesh;
}

//! A UV sphere: `stacks` rings of latitude (poles included as single vertices) and `slices`
//! meridians. Closed, 2-manifold, outward-oriented; 2 * slices * (stacks - 1) triangles,
//! slices * (stacks - 1) + 2 vertices. Needs slices >= 3, stacks >= 2. H is the centre.
inline HeadMesh uvSphere(int slices = 16, int stacks = 8, double radius = 1.0,
                         Vec3 center = Vec3(0.0)) {
  const double pi = std::acos(-1.0);
  HeadMesh mesh;
  mesh.name = "uv-sphere";
  mesh.center = center;
  mesh.vertices.push_back(center + Vec3(0, 0, radius));
  for (int i = 1; i < stacks; ++i) {
    const double phi = pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double theta = 2 * pi * j / slices;
      mesh.vertices.push_back(center + radius * Vec3(std::sin(phi) * std::cos(theta),
                                                     std::sin(phi) * std::sin(theta),
                                                     std::cos(phi)));
    }
  }
  mesh.vertices.push_back(center + Vec3(0, 0, -radius));
  const auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
  };
  const auto south = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  for (int j = 0; j < slices; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  for (int j = 0; j < slices; ++j)
    mesh.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  return mesh;
}

//! An axis-aligned box with corners `lo` and `hi`: 8 vertices, 12 outward triangles.
inline HeadMesh box(Vec3 lo = Vec3(-1.0), Vec3 hi = Vec3(1.0)) {
  HeadMesh mesh;
  mesh.name = "box";
  for (int i = 0; i < 8; ++i)
    mesh.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  mesh.center = 0.5 * (lo + hi);
  return mesh;
}

//! Six times the signed volume of a head mesh: positive for a closed, outward-oriented mesh.
inline double signedVolume6(const HeadMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += glm::dot(mesh.vertices[t[0]], glm::cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return v;
}

} // namespace tuft::test
