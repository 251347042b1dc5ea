// The tuft generator's random placement (paper 4.3; docs/generator.md, "Random placement"):
// the jitter of a generated tuft's root, and whether a jittered tuft is kept (eq. 8).

#include "fill_internal.h"

namespace tuft::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfPi = 0.5 * kPi;
//! Largest root jitter of 4.3, in azimuth and in elevation.
constexpr double kJitter = kPi / 20.0;

} // namespace

double Jitter::next() {
  const double u = (static_cast<double>(engine_()) + 0.5) * (1.0 / 4294967296.0); // (0, 1)
  return (2.0 * u - 1.0) * kJitter;
}

bool keepJittered(double theta, double phi, double dTheta, double dPhi) {
  const double phiJ = phi + dPhi;
  if (!(phiJ > -kHalfPi + kPoleMargin && phiJ < kHalfPi - kPoleMargin)) return false;
  return !hairGrows(theta, phi) || hairGrows(theta + dTheta, phiJ);
}

} // namespace tuft::detail
