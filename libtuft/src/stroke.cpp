#include "tuft/stroke.h"

#include "bezier.h"
#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace tuft {

namespace {

using detail::bezierDerivative;
using detail::bezierPoint;

// Length of segment i between local parameters u0 <= u1.
double segmentLength(const Stroke& s, std::size_t i, double u0, double u1) {
  return detail::segmentLength(s.segments[i], u0, u1);
}

} // namespace

Vec3 buriedRoot(const Vec3& root, const Vec3& headCenter, double f) {
  const Vec3 toCenter = headCenter - root;
  const double distance = glm::length(toCenter);
  if (!(distance > 1e-12)) throw InvalidInput("the root coincides with the head reference point H");
  return root + (f / distance) * toCenter;
}

Stroke makeCurve(const std::vector<Vec3>& points) {
  const std::size_t n = points.size();
  if (n < 2) throw InvalidInput("a curve needs at least 2 points");
  Stroke s;
  s.points = points;
  s.knots.resize(n);
  s.knots[0] = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double chord = glm::length(points[i] - points[i - 1]);
    if (!(chord > 1e-12) || !std::isfinite(chord))
      throw InvalidInput("point " + std::to_string(i) + " coincides with the previous point");
    // Centripetal parametrisation (alpha = 1/2): no cusps or self-intersections inside a
    // segment, and the least overshoot of the Catmull-Rom family.
    s.knots[i] = s.knots[i - 1] + std::sqrt(chord);
  }

  // Tangents d(position)/dt. Inside: the non-uniform Catmull-Rom derivative (the derivative
  // at P_i of the quadratic through P_{i-1}, P_i, P_{i+1} at their knots). At the ends:
  // one-sided, the derivative of the quadratic through the last three points there (the
  // chord itself for a single segment), which keeps a stroke drawn along a circle on it.
  std::vector<Vec3> tangent(n);
  const auto& t = s.knots;
  auto chordSlope = [&](std::size_t i) { return (points[i + 1] - points[i]) / (t[i + 1] - t[i]); };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    tangent[i] = (h1 * chordSlope(i - 1) + h0 * chordSlope(i)) / (h0 + h1);
  }
  if (n == 2) {
    tangent[0] = tangent[1] = chordSlope(0);
  } else {
    const double h0 = t[1] - t[0], h1 = t[2] - t[1];
    tangent[0] = chordSlope(0) - h0 * (chordSlope(1) - chordSlope(0)) / (h0 + h1);
    const double g0 = t[n - 2] - t[n - 3], g1 = t[n - 1] - t[n - 2];
    tangent[n - 1] = chordSlope(n - 2) + g1 * (chordSlope(n - 2) - chordSlope(n - 3)) / (g0 + g1);
  }

  // A point where the stroke turns straight back (the next point on the line back towards the
  // previous one: a tuft doubling back on itself, or S_2 on the ray from S_1 towards H, which
  // P_0 lies on) has a zero Catmull-Rom tangent and no direction: it is swept as a cusp,
  // leaving along the chord to the next point (docs/project-format.md, "tufts").
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 out = chordSlope(i + 1 < n ? i : i - 1);
    const Vec3 in = chordSlope(i > 0 ? i - 1 : i);
    const double scale = std::max(glm::length(out), glm::length(in));
    if (!(glm::length(tangent[i]) > 1e-12 * scale)) tangent[i] = out;
  }

  // docs/method.md, "The stroke": Bezier inner points P_i + T_i/3 and P_{i+1} - T_{i+1}/3,
  // scaled by the segment's parameter span h, so that d/dt matches at every joint (C1).
  s.segments.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    s.segments[i] = {points[i], points[i] + tangent[i] * (h / 3.0),
                     points[i + 1] - tangent[i + 1] * (h / 3.0), points[i + 1]};
  }
  return s;
}

Stroke makeStroke(const std::vector<Vec3>& controlPoints, const Vec3& headCenter, double f) {
  if (controlPoints.size() < 2) throw InvalidInput("a tuft needs at least 2 control points");
  std::vector<Vec3> points;
  points.reserve(controlPoints.size() + 1);
  points.push_back(buriedRoot(controlPoints.front(), headCenter, f)); // P_0 (3.1)
  points.insert(points.end(), controlPoints.begin(), controlPoints.end());
  return makeCurve(points);
}

std::size_t segmentAt(const Stroke& s, double t) {
  const auto it = std::upper_bound(s.knots.begin() + 1, s.knots.end() - 1, t);
  return static_cast<std::size_t>(it - s.knots.begin()) - 1;
}

namespace {
// Segment index and local parameter u in [0, 1] of a global parameter.
std::pair<std::size_t, double> localParameter(const Stroke& s, double t) {
  t = std::clamp(t, s.knots.front(), s.knots.back());
  const std::size_t i = segmentAt(s, t);
  return {i, (t - s.knots[i]) / (s.knots[i + 1] - s.knots[i])};
}
} // namespace

Vec3 strokePoint(const Stroke& s, double t) {
  const auto [i, u] = localParameter(s, t);
  return bezierPoint(s.segments[i], u);
}

Vec3 strokeDerivative(const Stroke& s, double t) {
  const auto [i, u] = localParameter(s, t);
  return bezierDerivative(s.segments[i], u) / (s.knots[i + 1] - s.knots[i]);
}

Vec3 strokeTangent(const Stroke& s, double t) {
  return glm::normalize(strokeDerivative(s, t));
}

double strokeLength(const Stroke& s, double t0, double t1) {
  if (t1 < t0) std::swap(t0, t1);
  const auto [i0, u0] = localParameter(s, t0);
  const auto [i1, u1] = localParameter(s, t1);
  if (i0 == i1) return segmentLength(s, i0, u0, u1);
  double total = segmentLength(s, i0, u0, 1.0);
  for (std::size_t i = i0 + 1; i < i1; ++i) total += segmentLength(s, i, 0.0, 1.0);
  return total + segmentLength(s, i1, 0.0, u1);
}

double strokeLength(const Stroke& s) {
  double total = 0.0;
  for (std::size_t i = 0; i < s.segments.size(); ++i) total += segmentLength(s, i, 0.0, 1.0);
  return total;
}

double parameterAtLength(const Stroke& s, double length) {
  if (length <= 0.0) return s.knots.front();
  // Walk whole segments, then Newton's method (safeguarded by bisection) inside one.
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const double segment = segmentLength(s, i, 0.0, 1.0);
    if (length > segment && i + 1 < s.segments.size()) {
      length -= segment;
      continue;
    }
    if (length >= segment) return s.knots[i + 1];
    double lo = 0.0, hi = 1.0, u = length / segment;
    for (int iteration = 0; iteration < 50; ++iteration) {
      const double error = segmentLength(s, i, 0.0, u) - length;
      if (std::abs(error) < 1e-13 * (1.0 + segment)) break;
      if (error > 0)
        hi = u;
      else
        lo = u;
      const double speed = glm::length(bezierDerivative(s.segments[i], u));
      double next = u - error / std::max(speed, 1e-300);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      u = next;
    }
    return s.knots[i] + u * (s.knots[i + 1] - s.knots[i]);
  }
  return s.knots.back();
}

} // namespace tuft
