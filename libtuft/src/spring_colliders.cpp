//! \file spring_colliders.cpp
//! The head's spring-bone colliders (spring.h, fitHeadColliders; docs/rig.md, "Colliders"): a
//! sphere in the cranium and a capsule down the neck, both inside the head's surface, so that
//! a joint resting on the scalp is pushed no farther than its own hitRadius.

#include "tuft/spring.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tuft {

namespace {

//! The fraction of the upper half's vertices allowed nearer the cranium centre than the
//! sphere's radius before the inscribed limit (the eye sockets, the ears' bowls).
constexpr double kCraniumQuantile = 0.02;
//! Samples along the capsule's segment where the distance to the surface is measured.
constexpr int kCapsuleSamples = 64;
//! Each collider is made this fraction smaller than the largest that fits, so that rounding
//! cannot put its surface outside the head's.
constexpr double kInsideMargin = 1e-3;

//! Distance from `p` to the surface when `p` is inside the head, else 0.
double depthInside(const HeadSurface& head, const Vec3& p) {
  const double d = head.nearest(p).signedDistance;
  return d < 0 ? -d : 0;
}

} // namespace

HeadColliders fitHeadColliders(const HeadSurface& head) {
  const HeadMesh& mesh = head.mesh();
  const Bounds bounds = headBounds(mesh);
  if (bounds.empty()) throw InvalidInput(mesh.name + ": cannot fit colliders: no vertices");
  const double height = bounds.max.z - bounds.min.z;

  HeadColliders out;

  // The cranium: centred where the sphere fitted to the upper half is, its radius the
  // distance below which kCraniumQuantile of the upper half's vertices lie, and never more
  // than the distance from the centre to the nearest surface point (so the ball is inside).
  const Vec3 center = fitCraniumCenter(mesh);
  const double middle = 0.5 * (bounds.min.z + bounds.max.z);
  std::vector<double> distances;
  for (const Vec3& v : mesh.vertices)
    if (v.z > middle) distances.push_back(glm::length(v - center));
  double sphereRadius = 0;
  if (!distances.empty()) {
    const std::size_t q = static_cast<std::size_t>(kCraniumQuantile * (distances.size() - 1));
    std::nth_element(distances.begin(), distances.begin() + std::ptrdiff_t(q), distances.end());
    sphereRadius = distances[q];
  }
  sphereRadius = std::min(sphereRadius, depthInside(head, center)) * (1 - kInsideMargin);
  if (sphereRadius > 0) out.spheres.push_back({center, sphereRadius});

  // The neck: the centroids of the vertices in two bands above the bottom (its lowest tenth,
  // and the tenth above the next) give its axis; its radius is the smallest distance of those
  // vertices from the axis, then limited so that the capsule is inside the surface. It runs
  // from one radius above the bottom (the cut under the neck) up to the sphere's lowest point.
  auto bandCentroid = [&](double lo, double hi, std::size_t& count) {
    Vec3 sum(0.0);
    count = 0;
    for (const Vec3& v : mesh.vertices)
      if (v.z >= lo && v.z <= hi) {
        sum += v;
        ++count;
      }
    return count ? sum / double(count) : sum;
  };
  // The bottom's own vertices (a flat cut's cap) are left out: they are not on the neck's side.
  const double floor = bounds.min.z + 0.02 * height;
  std::size_t lowCount = 0, highCount = 0;
  const Vec3 low = bandCentroid(floor, bounds.min.z + 0.1 * height, lowCount);
  const Vec3 high =
      bandCentroid(bounds.min.z + 0.2 * height, bounds.min.z + 0.3 * height, highCount);
  if (lowCount == 0 || highCount == 0 || !(high.z > low.z)) return out;
  const Vec3 axis = glm::normalize(high - low);
  double neckRadius = 1e300;
  for (const Vec3& v : mesh.vertices)
    if (v.z >= floor && v.z <= bounds.min.z + 0.3 * height) {
      const Vec3 d = v - low;
      neckRadius = std::min(neckRadius, glm::length(d - axis * glm::dot(d, axis)));
    }
  // Points of the axis at a height: low + axis * (z - low.z) / axis.z.
  auto atHeight = [&](double z) { return low + axis * ((z - low.z) / axis.z); };
  const double topZ =
      out.spheres.empty() ? bounds.min.z + 0.5 * height : center.z - out.spheres[0].radius;
  const Vec3 b = atHeight(bounds.min.z + neckRadius);
  const Vec3 a = atHeight(topZ);
  if (!(a.z > b.z)) return out;
  // The distance to the surface changes by at most the step between samples: the least
  // sampled depth less half a step bounds the depth of the whole segment.
  double depth = 1e300;
  for (int i = 0; i <= kCapsuleSamples; ++i)
    depth = std::min(depth, depthInside(head, a + (b - a) * (double(i) / kCapsuleSamples)));
  depth -= 0.5 * glm::length(b - a) / kCapsuleSamples;
  const double capsuleRadius = std::min(neckRadius, depth) * (1 - kInsideMargin);
  if (capsuleRadius > 0) out.capsules.push_back({a, b, capsuleRadius});
  return out;
}

} // namespace tuft
