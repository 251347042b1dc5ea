#pragma once
//! \file self_intersection.h
//! Whether a tuft's surface passes through itself: every pair of its triangles that share no
//! vertex is tested for a crossing (an edge of one through the inside of the other), pruned by a
//! uniform grid. For the tests of tuft styles, where a twist or a curl could fold a tuft.

#include "tuft/mesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace tuft::test {

namespace detail {

// Whether the segment [p, q] passes through the inside of triangle (a, b, c), with a margin
// `eps` (relative to the triangle's size) so that touching at an edge or a vertex does not
// count.
inline bool segmentCrossesTriangle(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a,
                                   const glm::dvec3& b, const glm::dvec3& c, double eps) {
  const glm::dvec3 d = q - p, e1 = b - a, e2 = c - a;
  const glm::dvec3 h = glm::cross(d, e2);
  const double det = glm::dot(e1, h);
  if (std::abs(det) < 1e-30) return false; // parallel: a crossing shows up on another edge
  const double inv = 1.0 / det;
  const glm::dvec3 s = p - a;
  const double u = glm::dot(s, h) * inv;
  if (u < eps || u > 1.0 - eps) return false;
  const glm::dvec3 k = glm::cross(s, e1);
  const double v = glm::dot(d, k) * inv;
  if (v < eps || u + v > 1.0 - eps) return false;
  const double t = glm::dot(e2, k) * inv;
  return t > eps && t < 1.0 - eps;
}

} // namespace detail

//! Pairs of triangles of `range` that share no vertex and cross each other.
inline std::size_t selfIntersections(const HairMesh& m, const TuftRange& range, double eps = 1e-9) {
  const std::uint32_t first = range.firstTriangle, count = range.triangleCount;
  std::vector<glm::dvec3> lo(count), hi(count);
  double size = 0.0;
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::uint32_t* v = &m.triangles[3 * std::size_t(first + t)];
    lo[t] = hi[t] = glm::dvec3(m.positions[v[0]]);
    for (int k = 1; k < 3; ++k) {
      lo[t] = glm::min(lo[t], glm::dvec3(m.positions[v[k]]));
      hi[t] = glm::max(hi[t], glm::dvec3(m.positions[v[k]]));
    }
    size += glm::length(hi[t] - lo[t]);
  }
  if (count == 0) return 0;
  const double cell = std::max(1e-9, 2.0 * size / count);
  // Cells of the grid -> triangles whose bounding box touches them.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
  const auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  for (std::uint32_t t = 0; t < count; ++t) {
    const glm::dvec3 a = glm::floor(lo[t] / cell), b = glm::floor(hi[t] / cell);
    for (auto x = std::int64_t(a.x); x <= std::int64_t(b.x); ++x)
      for (auto y = std::int64_t(a.y); y <= std::int64_t(b.y); ++y)
        for (auto z = std::int64_t(a.z); z <= std::int64_t(b.z); ++z)
          grid[key(x, y, z)].push_back(t);
  }
  std::size_t crossings = 0;
  std::vector<std::uint64_t> tested;
  for (const auto& entry : grid) {
    const std::vector<std::uint32_t>& cellTris = entry.second;
    for (std::size_t i = 0; i < cellTris.size(); ++i)
      for (std::size_t j = i + 1; j < cellTris.size(); ++j) {
        const std::uint32_t a = std::min(cellTris[i], cellTris[j]);
        const std::uint32_t b = std::max(cellTris[i], cellTris[j]);
        bool overlap = true;
        for (int k = 0; k < 3; ++k)
          if (lo[a][k] > hi[b][k] || lo[b][k] > hi[a][k]) overlap = false;
        if (!overlap) continue;
        const std::uint32_t* va = &m.triangles[3 * std::size_t(first + a)];
        const std::uint32_t* vb = &m.triangles[3 * std::size_t(first + b)];
        bool shared = false;
        for (int x = 0; x < 3; ++x)
          for (int y = 0; y < 3; ++y) shared = shared || va[x] == vb[y];
        if (shared) continue;
        tested.push_back((std::uint64_t(a) << 32) | b);
      }
  }
  std::sort(tested.begin(), tested.end());
  tested.erase(std::unique(tested.begin(), tested.end()), tested.end());
  for (const std::uint64_t pair : tested) {
    const std::uint32_t* va = &m.triangles[3 * std::size_t(first + std::uint32_t(pair >> 32))];
    const std::uint32_t* vb = &m.triangles[3 * std::size_t(first + std::uint32_t(pair))];
    glm::dvec3 pa[3], pb[3];
    for (int k = 0; k < 3; ++k)
      pa[k] = glm::dvec3(m.positions[va[k]]), pb[k] = glm::dvec3(m.positions[vb[k]]);
    bool crosses = false;
    for (int k = 0; k < 3 && !crosses; ++k)
      crosses = detail::segmentCrossesTriangle(pa[k], pa[(k + 1) % 3], pb[0], pb[1], pb[2], eps) ||
                detail::segmentCrossesTriangle(pb[k], pb[(k + 1) % 3], pa[0], pa[1], pa[2], eps);
    if (crosses) ++crossings;
  }
  return crossings;
}

} // namespace tuft::test
