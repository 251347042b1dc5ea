//! \file curl.cpp
//! The curl of a tuft's centre line (docs/styles.md).

#include "tuft/curl.h"

#include <algorithm>
#include <cmath>

namespace tuft {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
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

double curlPhase(const Curl& curl, double u) { return kTwoPi * curl.turns * u; }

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

Vec2 curlOffset(const Curl& curl, double u, double amplitude, double ramp) {
  if (!curl.active() || !(u > 0.0)) return {0.0, 0.0};
  const double a = amplitude * curlEnvelope(u, ramp);
  const double phi = curlPhase(curl, u);
  if (curl.kind == CurlKind::Wave) return {0.0, a * std::sin(phi)};
  return {a * std::cos(phi), a * std::sin(phi)};
}

Vec2 curlOffsetDerivative(const Curl& curl, double u, double amplitude, double ramp) {
  if (!curl.active() || !(u > 0.0)) return {0.0, 0.0};
  const double x = ramp > 0.0 ? std::min(1.0, u / ramp) : 1.0;
  const double e = x * x * (3.0 - 2.0 * x);
  const double de = x < 1.0 ? 6.0 * x * (1.0 - x) / ramp : 0.0;
  const double phi = curlPhase(curl, u), dphi = kTwoPi * curl.turns;
  const double c = std::cos(phi), s = std::sin(phi);
  // d/du (A e sin phi) and d/du (A e cos phi).
  const double dSin = amplitude * (de * s + e * dphi * c);
  if (curl.kind == CurlKind::Wave) return {0.0, dSin};
  return {amplitude * (de * c - e * dphi * s), dSin};
}

double safeCurlAmplitude(const Curl& curl, double amplitude, double curledLength,
                         double ringReach) {
  if (!curl.active() || !(amplitude > 0.0)) return 0.0;
  if (!(curledLength > 0.0) || !(ringReach > 0.0)) return amplitude;
  const double w = kTwoPi * std::abs(curl.turns) / curledLength; // radians per unit length
  const double c = kCurlBendLimit / ringReach;                   // the largest curvature
  if (curl.kind == CurlKind::Wave) return std::min(amplitude, c / (w * w));
  // Spiral: A w^2 / (1 + A^2 w^2) <= c below the first root of c A^2 w^2 - A w^2 + c = 0;
  // there are roots when the peak w / 2 (at A = 1 / w) exceeds c.
  if (!(w > 2.0 * c)) return amplitude;
  const double low = (1.0 - std::sqrt(1.0 - 4.0 * c * c / (w * w))) / (2.0 * c);
  return std::min(amplitude, low);
}

} // namespace tuft
