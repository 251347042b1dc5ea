#include "tuft/profile.h"

#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tuft {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;

// The profile curve as knots y_0 = 0, y_1..y_n = values, y_(n+1) = 0, evenly spaced by
// h = 1/(n+1).
struct CurveKnots {
  const std::vector<double>& values;
  std::size_t n;
  double y(std::ptrdiff_t k) const {
    return k <= 0 || k > std::ptrdiff_t(n) ? 0.0 : values[std::size_t(k - 1)];
  }
  // Secant slope delta_k of the interval [x_k, x_(k+1)] in value units per interval.
  double secant(std::ptrdiff_t k) const { return y(k + 1) - y(k); }
  // Fritsch-Carlson tangent at knot k (per interval, like the secants). Inside: 0 at a local
  // extremum, else the harmonic mean of the neighbouring secants (at most twice the smaller,
  // which keeps every piece monotone). Ends: the three-point one-sided estimate, limited to
  // 0..3 times the end secant (the same guarantee).
  double tangent(std::ptrdiff_t k) const {
    const auto last = std::ptrdiff_t(n + 1);
    if (k == 0 || k == last) {
      const double d0 = k == 0 ? secant(0) : -secant(last - 1);
      const double d1 = k == 0 ? secant(1) : -secant(last - 2);
      double m = 0.5 * (3.0 * d0 - d1);
      if (m * d0 <= 0.0)
        m = 0.0;
      else if (d0 * d1 <= 0.0 && std::abs(m) > 3.0 * std::abs(d0))
        m = 3.0 * d0;
      return k == 0 ? m : -m;
    }
    const double a = secant(k - 1), b = secant(k);
    if (a * b <= 0.0) return 0.0;
    return 2.0 * a * b / (a + b);
  }
};

// The piece that holds s and the local parameter in it.
std::ptrdiff_t curvePiece(std::size_t n, double s, double& local) {
  // NaN counts as 0 (std::clamp would keep it, and its conversion to an integer is undefined).
  const double x = (s > 0.0 ? std::min(s, 1.0) : 0.0) * double(n + 1);
  const auto k = std::min<std::ptrdiff_t>(std::ptrdiff_t(x), std::ptrdiff_t(n));
  local = x - double(k);
  return k;
}
} // namespace

double peakFraction(int p) {
  return std::clamp(p / 100.0, 0.01, 0.99);
}

// Paper 3.2: 0 at s = 0, D at s = p', 0 at s = 1 (the smooth shape: docs/method.md).
double profileDiameter(ProfileShape shape, double s, double maxDiameter, double peak) {
  if (!(s > 0.0) || !(s < 1.0)) return 0.0;
  if (s <= peak) {
    const double x = s / peak;
    return shape == ProfileShape::Smooth ? maxDiameter * std::sin(kHalfPi * x) : maxDiameter * x;
  }
  const double x = (s - peak) / (1.0 - peak);
  return shape == ProfileShape::Smooth ? maxDiameter * std::cos(kHalfPi * x)
                                       : maxDiameter * (1.0 - x);
}

double profileSlope(ProfileShape shape, double s, double maxDiameter, double peak) {
  s = std::clamp(s, 0.0, 1.0);
  if (s <= peak) {
    const double x = s / peak;
    return shape == ProfileShape::Smooth ? maxDiameter * kHalfPi / peak * std::cos(kHalfPi * x)
                                         : maxDiameter / peak;
  }
  const double x = (s - peak) / (1.0 - peak);
  return shape == ProfileShape::Smooth
             ? -maxDiameter * kHalfPi / (1.0 - peak) * std::sin(kHalfPi * x)
             : -maxDiameter / (1.0 - peak);
}

double curvePosition(std::size_t i, std::size_t count) {
  return double(i + 1) / double(count + 1);
}

double curveDiameter(const std::vector<double>& values, double s, double maxDiameter) {
  if (values.empty() || !(s > 0.0) || !(s < 1.0)) return 0.0;
  const CurveKnots knots{values, values.size()};
  double t = 0.0;
  const std::ptrdiff_t k = curvePiece(knots.n, s, t);
  // Cubic Hermite on [x_k, x_(k+1)] with tangents per interval (so h drops out).
  const double t2 = t * t, t3 = t2 * t;
  const double y = (2 * t3 - 3 * t2 + 1) * knots.y(k) + (t3 - 2 * t2 + t) * knots.tangent(k) +
                   (-2 * t3 + 3 * t2) * knots.y(k + 1) + (t3 - t2) * knots.tangent(k + 1);
  return maxDiameter * std::max(0.0, y); // >= 0 already; max() guards the last bit
}

double curveSlope(const std::vector<double>& values, double s, double maxDiameter) {
  if (values.empty()) return 0.0;
  const CurveKnots knots{values, values.size()};
  double t = 0.0;
  const std::ptrdiff_t k = curvePiece(knots.n, s, t);
  const double t2 = t * t;
  const double perPiece = (6 * t2 - 6 * t) * knots.y(k) + (3 * t2 - 4 * t + 1) * knots.tangent(k) +
                          (-6 * t2 + 6 * t) * knots.y(k + 1) +
                          (3 * t2 - 2 * t) * knots.tangent(k + 1);
  return maxDiameter * perPiece * double(knots.n + 1); // d/ds = d/dt * (n + 1)
}

double profileDiameter(ProfileShape shape, const std::vector<double>& curve, double s,
                       double maxDiameter, double peak) {
  return shape == ProfileShape::Curve ? curveDiameter(curve, s, maxDiameter)
                                      : profileDiameter(shape, s, maxDiameter, peak);
}

double profileSlope(ProfileShape shape, const std::vector<double>& curve, double s,
                    double maxDiameter, double peak) {
  return shape == ProfileShape::Curve ? curveSlope(curve, s, maxDiameter)
                                      : profileSlope(shape, s, maxDiameter, peak);
}

ProfileValue profileValue(ProfileShape shape, const std::vector<double>& curve, double s,
                          double maxDiameter, double peak) {
  if (shape != ProfileShape::Smooth)
    return {profileDiameter(shape, curve, s, maxDiameter, peak),
            profileSlope(shape, curve, s, maxDiameter, peak)};
  // The two functions above with their common angle: the same operations, one sincos.
  const double clamped = std::clamp(s, 0.0, 1.0);
  const bool inside = s > 0.0 && s < 1.0, rising = clamped <= peak;
  const double x = rising ? clamped / peak : (clamped - peak) / (1.0 - peak);
  const double sine = std::sin(kHalfPi * x), cosine = std::cos(kHalfPi * x);
  if (rising) return {inside ? maxDiameter * sine : 0.0, maxDiameter * kHalfPi / peak * cosine};
  return {inside ? maxDiameter * cosine : 0.0, -maxDiameter * kHalfPi / (1.0 - peak) * sine};
}

std::vector<double> resampleProfileCurve(const std::vector<double>& values, std::size_t count) {
  if (values.empty()) throw InvalidInput("profile curve: there are no values to resample");
  if (count < kMinProfileCurveValues || count > kMaxProfileCurveValues)
    throw InvalidInput("profile curve: " + std::to_string(count) + " values is outside " +
                       std::to_string(kMinProfileCurveValues) + ".." +
                       std::to_string(kMaxProfileCurveValues));
  std::vector<double> out(count);
  // 1e-3 keeps a resampled value valid (> 0) where the curve runs close to 0 near the ends.
  for (std::size_t i = 0; i < count; ++i)
    out[i] = std::clamp(curveDiameter(values, curvePosition(i, count), 1.0), 1e-3, 1.0);
  return out;
}

} // namespace tuft
