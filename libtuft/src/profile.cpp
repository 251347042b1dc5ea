#include "tuft/profile.h"

#include <algorithm>
#include <cmath>

namespace tuft {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
}

double peakFraction(int p) { return std::clamp(p / 100.0, 0.01, 0.99); }

// Spec 1.2: 0 at s = 0, D at s = p', 0 at s = 1.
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

} // namespace tuft
