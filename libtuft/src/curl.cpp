//! \file curl.cpp
//! The curl of a tuft's centre line (docs/styles.md).

#include "tuft/curl.h"

#include <algorithm>
#include <cmath>

namespace tuft {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
//! "No limit" for an amplitude.
constexpr double kUnlimited = 1e300;
} // namespace

const char* curlName(CurlKind kind) {
  switch (kind) {
  case CurlKind::None:
    return "none";
  case CurlKind::Wave:
    return "wave";
  case CurlKind::Spiral:
    return "spiral";
  }
  return "unknown";
}

std::optional<CurlKind> curlFromName(const std::string& name) {
  if (name == "none") return CurlKind::None;
  if (name == "wave") return CurlKind::Wave;
  if (name == "spiral") return CurlKind::Spiral;
  return std::nullopt;
}

double curlRamp(const Curl& curl, double amplitude, double curledLength, double ringReach) {
  const double turns = std::abs(curl.turns);
  double ramp = turns > 0.25 ? 0.25 / turns : 1.0; // a quarter turn, or the whole curl
  if (amplitude > 0.0 && curledLength > 0.0 && ringReach > 0.0)
    ramp = std::max(ramp, std::sqrt(6.0 * amplitude * ringReach / kCurlBendLimit) / curledLength);
  return std::min(ramp, 1.0);
}

double curlEnvelope(double u, double ramp) {
  if (!(u > 0.0)) return 0.0;
  const double x = ramp > 0.0 ? std::min(1.0, u / ramp) : 1.0;
  return x * x * (3.0 - 2.0 * x);
}

namespace {

// E(u) = integral of the envelope from 0 to u: ramp (x^3 - x^4 / 2) inside the ramp (x = u /
// ramp), ramp / 2 + (u - ramp) after it.
double envelopeIntegral(double u, double ramp) {
  if (!(u > 0.0)) return 0.0;
  if (!(ramp > 0.0)) return u;
  if (u >= ramp) return 0.5 * ramp + (u - ramp);
  const double x = u / ramp;
  return ramp * x * x * x * (1.0 - 0.5 * x);
}

// d(phi)/du.
double phaseRate(const Curl& curl, double u, double ramp) {
  return kTwoPi * curl.turns * curlEnvelope(u, ramp) / envelopeIntegral(1.0, ramp);
}

} // namespace

double curlPhase(const Curl& curl, double u, double ramp) {
  return kTwoPi * curl.turns * envelopeIntegral(u, ramp) / envelopeIntegral(1.0, ramp);
}

Vec2 curlOffset(const Curl& curl, double u, double amplitude, double ramp) {
  if (!curl.active() || !(u > 0.0)) return {0.0, 0.0};
  const double a = amplitude * curlEnvelope(u, ramp);
  const double phi = curlPhase(curl, u, ramp);
  if (curl.kind == CurlKind::Wave) return {0.0, a * std::sin(phi)};
  return {a * std::cos(phi), a * std::sin(phi)};
}

Vec2 curlOffsetDerivative(const Curl& curl, double u, double amplitude, double ramp) {
  if (!curl.active() || !(u > 0.0)) return {0.0, 0.0};
  const double x = ramp > 0.0 ? std::min(1.0, u / ramp) : 1.0;
  const double e = x * x * (3.0 - 2.0 * x);
  const double de = x < 1.0 ? 6.0 * x * (1.0 - x) / ramp : 0.0;
  const double phi = curlPhase(curl, u, ramp), dphi = phaseRate(curl, u, ramp);
  const double c = std::cos(phi), s = std::sin(phi);
  // d/du (A e sin phi) and d/du (A e cos phi).
  const double dSin = amplitude * (de * s + e * dphi * c);
  if (curl.kind == CurlKind::Wave) return {0.0, dSin};
  return {amplitude * (de * c - e * dphi * s), dSin};
}

double narrowCurlLimit(const Curl& curl, double curledLength, double ringReach) {
  const double w = kTwoPi * std::abs(curl.turns) / curledLength; // radians per unit length
  const double c = kCurlBendLimit / ringReach;                   // the largest curvature
  if (!(w > 0.0) || !(c > 0.0) || !std::isfinite(c)) return kUnlimited;
  if (curl.kind == CurlKind::Wave) return c / (w * w);
  // Spiral: A w^2 / (1 + A^2 w^2) <= c outside the roots of c A^2 w^2 - A w^2 + c = 0; there
  // are roots when the peak w / 2 (at A = 1 / w) exceeds c.
  if (!(w > 2.0 * c)) return kUnlimited;
  return (1.0 - std::sqrt(1.0 - 4.0 * c * c / (w * w))) / (2.0 * c);
}

double safeCurlAmplitude(const Curl& curl, double amplitude, double curledLength,
                         double ringReach) {
  if (!curl.active() || !(amplitude > 0.0)) return 0.0;
  if (!(curledLength > 0.0) || !(ringReach > 0.0)) return amplitude;
  const double narrow = narrowCurlLimit(curl, curledLength, ringReach);
  if (amplitude <= narrow || curl.kind == CurlKind::Wave) return std::min(amplitude, narrow);
  // A wide spiral: above the larger root, with its turns far enough apart.
  const double w = kTwoPi * std::abs(curl.turns) / curledLength;
  const double c = kCurlBendLimit / ringReach;
  const double high = (1.0 + std::sqrt(1.0 - 4.0 * c * c / (w * w))) / (2.0 * c);
  if (amplitude >= high && kTwoPi / w >= kSpiralSpacing * ringReach) return amplitude;
  return narrow;
}

} // namespace tuft
