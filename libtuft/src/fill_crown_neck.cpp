// The tuft generator towards the crown and the neck (paper 4.2; docs/generator.md, "Towards the
// crown and the neck"): the parents M, how far each column runs (eq. 7's steps, eq. 8's
// region), and each crown and neck tuft's stroke, its parent rotated rigidly about H.

#include "fill_internal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tuft::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;

//! Rodrigues' rotation by `angle` about the unit `axis`, as columns.
struct Rotation {
  Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  Vec3 operator*(const Vec3& v) const { return x * v.x + y * v.y + z * v.z; }
};

Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double c, double s) {
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

//! The rotation that first turns by `elevationTurn` about the horizontal axis through H
//! perpendicular to the meridian plane of azimuth `theta` (raising a root in that plane for
//! positive angles), then by `azimuthTurn` about Z.
Rotation meridianRotation(double theta, double elevationTurn, double azimuthTurn) {
  // axis = u x Z with u the root's horizontal direction: a positive turn raises the root.
  const Vec3 axis(std::sin(theta), -std::cos(theta), 0.0);
  const double c = std::cos(elevationTurn), s = std::sin(elevationTurn);
  const double cz = std::cos(azimuthTurn), sz = std::sin(azimuthTurn);
  const auto turnZ = [&](const Vec3& v) {
    return Vec3(cz * v.x - sz * v.y, sz * v.x + cz * v.y, v.z);
  };
  Rotation r;
  r.x = turnZ(rotateAbout(Vec3(1, 0, 0), axis, c, s));
  r.y = turnZ(rotateAbout(Vec3(0, 1, 0), axis, c, s));
  r.z = turnZ(rotateAbout(Vec3(0, 0, 1), axis, c, s));
  return r;
}

std::uint8_t lerpChannel(std::uint8_t a, std::uint8_t b, double t) {
  const long v = std::lround(a + (double(b) - double(a)) * t);
  return static_cast<std::uint8_t>(std::clamp<long>(v, 0, 255));
}

Color lerpColor(const Color& a, const Color& b, double t) {
  Color c;
  c.r = lerpChannel(a.r, b.r, t);
  c.g = lerpChannel(a.g, b.g, t);
  c.b = lerpChannel(a.b, b.b, t);
  return c;
}

// Moves the points of `moved` along its own control polygon so that their arc lengths are
// those of the matching points of `shape`'s polygon (extending the last segment when `moved`
// is the shorter): a stroke that followed the scalp keeps the length of the tuft it came from.
void keepPolygonLength(const Vec3* shape, std::vector<Vec3>& moved) {
  const std::size_t n = moved.size();
  if (n < 2) return;
  std::vector<double> target(n, 0.0), along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    target[i] = target[i - 1] + glm::length(shape[i] - shape[i - 1]);
    along[i] = along[i - 1] + glm::length(moved[i] - moved[i - 1]);
  }
  const std::vector<Vec3> polygon = moved;
  std::size_t k = 0; // segment [k, k + 1] of `polygon`
  for (std::size_t i = 1; i < n; ++i) {
    while (k + 2 < n && along[k + 1] < target[i]) ++k;
    const double span = along[k + 1] - along[k];
    if (!(span > 0.0)) continue;
    const double t = (target[i] - along[k]) / span; // > 1 past the end: extended
    moved[i] = polygon[k] + (polygon[k + 1] - polygon[k]) * t;
  }
}

} // namespace

std::vector<Parent> crownNeckParents(const Tuft& start, const Tuft& end, bool sameTuft,
                                     const AroundFill& around, const HeadSurface& head,
                                     bool followScalp) {
  const Vec3 h = head.center();
  const std::size_t count = around.count, n = around.points;
  // Crown and neck tufts copy T_A's and T_B's own strokes.
  std::vector<Parent> parents;
  parents.reserve(count + 2);
  const auto userParent = [&](const Tuft& tuft) {
    Parent m;
    m.points = tuft.points.data();
    m.count = tuft.points.size();
    m.theta = azimuth(tuft.points.front() - h);
    m.phi = elevation(tuft.points.front() - h);
    m.d = tuft.d;
    m.p = tuft.p;
    m.color = tuft.color;
    m.style = tuft.style;
    m.weight = &tuft == &start ? 0.0 : 1.0;
    return m;
  };
  parents.push_back(userParent(start));
  for (std::size_t l = 1; l <= count; ++l) {
    Parent m;
    m.points = &around.strokes[(l - 1) * n];
    m.count = n;
    m.theta = around.theta[l - 1];
    m.phi = around.phi[l - 1];
    m.d = around.d[l - 1];
    m.p = around.p[l - 1];
    m.color = lerpColor(start.color, end.color, around.fractions[l - 1]);
    m.weight = double(l) / around.steps;
    m.style = interpolateStyle(start.style, end.style, m.weight); // eq. 4 for styles
    parents.push_back(m);
  }
  if (!sameTuft) parents.push_back(userParent(end));
  if (followScalp) {
    for (Parent& m : parents) {
      m.heights.resize(m.count);
      for (std::size_t i = 0; i < m.count; ++i) {
        const Vec3 from = m.points[i] - h;
        const auto scalp = head.scalpPoint(from);
        m.heights[i] = scalp ? glm::length(from) - glm::length(scalp->point - h)
                             : std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  return parents;
}

bool crownStepExists(double phi, std::uint32_t y, double deltaU) {
  return phi + y * deltaU < kHalfPi - kPoleMargin;
}

bool neckStepExists(double theta, double phi, std::uint32_t y, double deltaD) {
  return phi - y * deltaD > -kHalfPi && hairGrows(theta, phi - y * deltaD);
}

void crownNeckStroke(const Parent& m, const HeadSurface& head, double elevationTurn,
                     double azimuthTurn, bool followScalp, std::vector<Vec3>& points) {
  const Vec3 h = head.center();
  // A rigid rotation about the horizontal axis through H, then the root snapped onto the
  // scalp with the stroke translated along.
  const Rotation r = meridianRotation(m.theta, elevationTurn, azimuthTurn);
  points.resize(m.count);
  for (std::size_t i = 0; i < m.count; ++i) points[i] = r * (m.points[i] - h);
  Vec3 shift = h;
  if (const auto hit = head.scalpPoint(points[0])) shift = hit->point - points[0];
  if (!followScalp) {
    for (Vec3& v : points) v += shift;
    return;
  }
  // Each point keeps the parent point's height above the scalp, measured along the rays from
  // H: on a head that is not round (a nape narrower than the back of the head) the rigid
  // rotation would carry the stroke into it. A point whose ray misses the head on either side
  // stays where the rigid rotation put it.
  for (std::size_t i = 0; i < m.count; ++i) {
    const auto after = head.scalpPoint(points[i]);
    if (after && !std::isnan(m.heights[i]))
      points[i] = after->point + glm::normalize(points[i]) * m.heights[i];
    else
      points[i] += shift;
  }
  keepPolygonLength(m.points, points);
  // Spacing the points out again can leave one of them just under a curved scalp: it goes
  // back to its height above it.
  for (std::size_t i = 1; i < m.count; ++i) {
    const Vec3 to = points[i] - h;
    const auto under = head.scalpPoint(to);
    if (under && !std::isnan(m.heights[i]) && glm::length(to) < glm::length(under->point - h))
      points[i] = under->point + glm::normalize(to) * std::max(m.heights[i], 0.0);
  }
}

} // namespace tuft::detail
