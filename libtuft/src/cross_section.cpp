//! \file cross_section.cpp
//! The cross-section presets (docs/styles.md).

#include "tuft/cross_section.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Named {
  CrossSectionShape shape;
  const char* name;
};
constexpr std::array<Named, 5> kNames{{{CrossSectionShape::Round, "round"},
                                       {CrossSectionShape::Ellipse, "ellipse"},
                                       {CrossSectionShape::Triangle, "triangle"},
                                       {CrossSectionShape::Diamond, "diamond"},
                                       {CrossSectionShape::Crescent, "crescent"}}};

} // namespace

const char* crossSectionName(CrossSectionShape shape) {
  for (const Named& n : kNames)
    if (n.shape == shape) return n.name;
  return "unknown";
}

std::optional<CrossSectionShape> crossSectionFromName(const std::string& name) {
  for (const Named& n : kNames)
    if (name == n.name) return n.shape;
  return std::nullopt;
}

double thicknessRatio(double flatness) {
  return 1.0 - (1.0 - kMinThicknessRatio) * std::clamp(flatness, 0.0, 1.0);
}

Vec2 crossSectionPoint(CrossSectionShape shape, double flatness, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double a = thicknessRatio(flatness);
  switch (shape) {
  case CrossSectionShape::Round:
    return {c, s};
  case CrossSectionShape::Ellipse:
    return {a * c, s};
  case CrossSectionShape::Triangle: {
    // Distance to the side whose midpoint direction m is nearest: the inradius 1/2 over
    // cos(theta - m). Sides face pi/3, pi and 5 pi/3, so a corner points along +x.
    const double third = 2.0 * kPi / 3.0;
    const double m = kPi / 3.0 + third * std::round((theta - kPi / 3.0) / third);
    const double rho = 0.5 / std::cos(theta - m);
    return {a * rho * c, rho * s};
  }
  case CrossSectionShape::Diamond: {
    const double rho = 1.0 / (std::abs(c) + std::abs(s));
    return {a * rho * c, rho * s};
  }
  case CrossSectionShape::Crescent:
    return {0.5 * a * c + 0.25 * std::cos(2.0 * theta), s};
  }
  return {c, s};
}

CrossSectionRing crossSectionRing(CrossSectionShape shape, double flatness, int sides) {
  if (sides < 3 || sides > 64)
    throw InvalidInput("cross-section: sides " + std::to_string(sides) + " is outside 3..64");
  CrossSectionRing ring;
  const auto m = static_cast<std::size_t>(sides);
  ring.points.resize(m);
  ring.normals.resize(m);
  // A crescent sampled coarsely can zigzag across itself (its two arcs are close and bent).
  // Sampled at angles symmetric under theta -> pi - theta, every vertex of the outer arc has
  // one of the inner arc at its height, and the two arcs are straight between the same
  // heights, so the outer one stays outside. theta_j = 2 pi j / M is symmetric for even M; for
  // odd M the angles are turned by pi / (2M).
  const double first =
      shape == CrossSectionShape::Crescent && sides % 2 == 1 ? kPi / (2.0 * sides) : 0.0;
  for (std::size_t j = 0; j < m; ++j)
    ring.points[j] = crossSectionPoint(shape, flatness, first + 2.0 * kPi * double(j) / sides);
  ring.reach = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    ring.reach = std::max(ring.reach, glm::length(ring.points[j]));
    if (shape == CrossSectionShape::Round) {
      ring.normals[j] = ring.points[j];
      continue;
    }
    // The bisector of the two sides at the vertex: the sides run counter-clockwise (theta grows
    // from +x to +y), so each one's outward normal is the side turned clockwise. Equal weights,
    // so that a coarse ring of a thin shape (5 sides of a flat ribbon) gets the direction its
    // corner faces, not the direction of the smooth curve through it.
    const Vec2 before = glm::normalize(ring.points[j] - ring.points[(j + m - 1) % m]);
    const Vec2 after = glm::normalize(ring.points[(j + 1) % m] - ring.points[j]);
    ring.normals[j] = glm::normalize(Vec2(before.y + after.y, -before.x - after.x));
  }
  return ring;
}

} // namespace tuft
