//! \file projection_plane.cpp
//! The projection plane of paper section 3.1 (tuft/projection_plane.h).

#include "tuft/projection_plane.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace tuft {

std::optional<Vec3> rayOnPlane(const Vec3& origin, const Vec3& direction, const Vec3& planePoint,
                               const Vec3& planeNormal) {
  const double denominator = glm::dot(direction, planeNormal);
  if (std::abs(denominator) < 1e-9) return std::nullopt;
  const double t = glm::dot(planePoint - origin, planeNormal) / denominator;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  const Vec3 point = origin + t * direction;
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
    return std::nullopt;
  return point;
}

} // namespace tuft
