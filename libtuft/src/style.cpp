//! \file style.cpp
//! Checks and interpolation of tuft styles (docs/styles.md).

#include "tuft/style.h"

#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

void checkRange(const std::string& who, const char* field, double value, double lo, double hi,
                const char* range) {
  if (!std::isfinite(value)) throw InvalidInput(who + ": " + field + " is not a finite number");
  if (value < lo || value > hi)
    throw InvalidInput(who + ": " + field + " " + number(value) + " is outside " + range);
}

double lerp(double a, double b, double w) {
  return a + (b - a) * w;
}

} // namespace

void checkStyle(const TuftStyle& style, const std::string& who) {
  if (!crossSectionFromName(crossSectionName(style.shape)))
    throw InvalidInput(who + ": not a known cross-section shape");
  checkRange(who, "flatness", style.flatness, 0.0, 1.0, "0..1");
  checkRange(who, "twist", style.twist, -kMaxTwistDegrees, kMaxTwistDegrees, "-3600..3600");
  if (!curlFromName(curlName(style.curl.kind))) throw InvalidInput(who + ": not a known curl kind");
  checkRange(who, "curl amplitude", style.curl.amplitude, 0.0, kMaxCurlAmplitude, "0..10");
  checkRange(who, "curl turns", style.curl.turns, -kMaxCurlTurns, kMaxCurlTurns, "-20..20");
  checkRange(who, "curl start", style.curl.start, 0.0, 1.0, "[0, 1)");
  if (!(style.curl.start < 1.0))
    throw InvalidInput(who + ": curl start 1 is outside [0, 1) (the curl would have no length)");
}

TuftStyle interpolateStyle(const TuftStyle& a, const TuftStyle& b, double w) {
  TuftStyle out;
  const bool roundA = a.shape == CrossSectionShape::Round;
  const bool roundB = b.shape == CrossSectionShape::Round;
  const bool ellipseFamily = (roundA || a.shape == CrossSectionShape::Ellipse) &&
                             (roundB || b.shape == CrossSectionShape::Ellipse);
  if (ellipseFamily && roundA != roundB) {
    // A round tuft is an ellipse of flatness 0, whatever flatness it stores.
    out.shape = CrossSectionShape::Ellipse;
    out.flatness = lerp(roundA ? 0.0 : a.flatness, roundB ? 0.0 : b.flatness, w);
  } else {
    out.shape = a.shape;
    out.flatness = lerp(a.flatness, b.flatness, w);
  }
  out.twist = lerp(a.twist, b.twist, w);

  // An inactive curl counts as the other one with amplitude 0, so that a curl grows in.
  Curl ca = a.curl, cb = b.curl;
  if (!ca.active() && cb.active()) {
    ca = cb;
    ca.amplitude = 0.0;
  } else if (ca.active() && !cb.active()) {
    cb = ca;
    cb.amplitude = 0.0;
  }
  out.curl.kind = ca.kind;
  out.curl.amplitude = lerp(ca.amplitude, cb.amplitude, w);
  out.curl.turns = lerp(ca.turns, cb.turns, w);
  out.curl.start = lerp(ca.start, cb.start, w);
  return out;
}

double twistAngle(const TuftStyle& style, double s, double rootFraction) {
  if (!(s > rootFraction) || style.twist == 0.0) return 0.0;
  const double along = rootFraction < 1.0 ? (s - rootFraction) / (1.0 - rootFraction) : 1.0;
  return style.twist * (kPi / 180.0) * std::min(1.0, along);
}

} // namespace tuft
