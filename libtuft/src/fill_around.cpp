// The tuft generator around the head (paper 4.1; docs/generator.md, "Around the head"): the
// N tufts W_1..W_N between T_A and T_B, with the parameters of eq. 4, the roots of eq. 5 and
// the segments of eq. 6.

#include "fill_internal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tuft::detail {

namespace {

//! The integer a generated tuft stores for a real eq. 4 value: rounded to nearest (halves
//! away from zero) and clamped to 1..100, as Tuft::d and Tuft::p are.
int roundParameter(double value) {
  return static_cast<int>(std::clamp<long>(std::lround(value), 1, 100));
}

} // namespace

AroundFill planAround(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const Tuft& start,
                      const Tuft& end, const FillSpan& span, const HeadSurface& head) {
  AroundFill around;
  const std::size_t count = static_cast<std::size_t>(span.count);
  const std::size_t n = a.size();
  around.count = count;
  around.points = n;

  // Eq. 4 with real values; the rounded integers only go into the generated tufts.
  const double steps = double(count + 1);
  around.steps = steps;
  std::vector<double>& diameters = around.diameters;
  diameters.resize(count + 2);
  diameters.front() = start.d;
  diameters.back() = end.d;
  for (std::size_t l = 1; l <= count; ++l)
    diameters[l] = start.d + (end.d - start.d) * (double(l) / steps);
  around.fractions = rootFractions(diameters); // eq. 5
  const std::vector<double>& t = around.fractions;

  around.thetaA = azimuth(a[0]);
  around.phiA = elevation(a[0]);
  const double thetaB = azimuth(b[0]);
  around.radiusA = glm::length(a[0]);
  around.radiusB = glm::length(b[0]);

  // Eq. 6 and the "in the same way" decision: each segment's direction relative to its own
  // root's azimuth, so that a tuft's shape turns with its root around the head.
  around.blend.resize(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 sa = a[i] - a[i - 1], sb = b[i] - b[i - 1];
    SegmentBlend& s = around.blend[i - 1];
    s.azimuth = wrapAngle(azimuth(sa) - around.thetaA);
    s.azimuthDelta = wrapAngle(wrapAngle(azimuth(sb) - thetaB) - s.azimuth);
    s.elevation = elevation(sa);
    s.elevationDelta = elevation(sb) - s.elevation;
    s.length = glm::length(sa);
    s.lengthDelta = glm::length(sb) - s.length;
  }

  // The lattice: W_1..W_N without jitter (eq. 5), the parents of 4.2 whether or not the
  // generated W tufts are jittered, so that every tuft is within pi/20 of its place.
  around.theta.resize(count);
  around.phi.resize(count);
  around.strokes.resize(count * n);
  for (std::size_t l = 1; l <= count; ++l) {
    around.theta[l - 1] = around.thetaA + t[l - 1] * span.alpha; // eq. 5
    around.phi[l - 1] = around.phiA + t[l - 1] * span.beta;
    aroundStroke(around, head, l, around.theta[l - 1], around.phi[l - 1],
                 &around.strokes[(l - 1) * n]);
  }
  around.d.resize(count);
  around.p.resize(count);
  for (std::size_t l = 1; l <= count; ++l) {
    around.d[l - 1] = roundParameter(diameters[l]);
    around.p[l - 1] = roundParameter(start.p + (end.p - start.p) * (double(l) / steps)); // eq. 4
  }
  return around;
}

void aroundStroke(const AroundFill& around, const HeadSurface& head, std::size_t l, double theta,
                  double phi, Vec3* out) {
  const Vec3 h = head.center();
  const double s = double(l) / around.steps;
  const Vec3 dir = direction(theta, phi);
  out[0] = h + (around.radiusA + (around.radiusB - around.radiusA) * s) * dir;
  if (const auto hit = head.scalpPoint(dir)) out[0] = hit->point; // else keep the interpolated
  for (std::size_t i = 1; i < around.points; ++i) {
    const SegmentBlend& g = around.blend[i - 1];
    const double tl = around.fractions[l - 1];
    const Vec3 seg =
        direction(theta + g.azimuth + tl * g.azimuthDelta, g.elevation + tl * g.elevationDelta);
    out[i] = out[i - 1] + (g.length + g.lengthDelta * s) * seg; // eq. 6
  }
}

} // namespace tuft::detail
