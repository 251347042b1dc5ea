#pragma once
//! \file profile.h
//! The diameter profile of a tuft (paper section 3.2, docs/method.md): 0 at the root, the maximum
//! diameter D at the arc-length fraction p', 0 again at the tip; or an editable profile curve
//! (docs/styles.md), a handful of values along the tuft joined smoothly, 0 at both ends.

#include <cstddef>
#include <vector>

namespace tuft {

//! How the diameter rises to D and falls back to 0.
enum class ProfileShape {
  Smooth, //!< D sin(pi/2 s/p') then D cos(pi/2 (s-p')/(1-p')): the leaf shapes of Fig. 3
  Linear, //!< straight lines 0 -> D -> 0
  Curve   //!< the tuft's own profile curve (curveDiameter); p is not used
};

//! Fewest and most values of a profile curve.
constexpr std::size_t kMinProfileCurveValues = 1;
constexpr std::size_t kMaxProfileCurveValues = 16;

//! p' = p/100 clamped into [0.01, 0.99], for the integer parameter p (1..100).
double peakFraction(int p);

//! Diameter at arc-length fraction s in [0, 1] (0 outside), for maximum D at fraction peak.
//! For ProfileShape::Curve, which needs its values, use the overload below.
double profileDiameter(ProfileShape shape, double s, double maxDiameter, double peak);

//! d(diameter)/ds at s, the one-sided value at the kinks of the linear profile (the left
//! one at s = peak).
double profileSlope(ProfileShape shape, double s, double maxDiameter, double peak);

//! The arc-length fraction of the i-th of `count` profile curve values: (i + 1)/(count + 1).
//! The values sit evenly along the tuft; the ends s = 0 and s = 1 are always 0.
double curvePosition(std::size_t i, std::size_t count);

//! Diameter at s of the profile curve whose values (relative to D, in (0, 1]) lie at
//! curvePosition(i, n): the monotone cubic Hermite interpolant (Fritsch-Carlson) through
//! (0, 0), the values and (1, 0), times D. Monotone between neighbouring values, so it never
//! dips below 0 nor rises above the largest value, and it is C1. 0 outside (0, 1) and for an
//! empty curve.
double curveDiameter(const std::vector<double>& values, double s, double maxDiameter);

//! d(diameter)/ds of curveDiameter (continuous; the left value at the ends).
double curveSlope(const std::vector<double>& values, double s, double maxDiameter);

//! profileDiameter for any shape: Curve reads `curve`, the others ignore it.
double profileDiameter(ProfileShape shape, const std::vector<double>& curve, double s,
                       double maxDiameter, double peak);

//! profileSlope for any shape: Curve reads `curve`, the others ignore it.
double profileSlope(ProfileShape shape, const std::vector<double>& curve, double s,
                    double maxDiameter, double peak);

//! A diameter and its slope at one arc-length fraction.
struct ProfileValue {
  double diameter = 0.0; //!< profileDiameter
  double slope = 0.0;    //!< profileSlope
};

//! profileDiameter and profileSlope at s together, equal to them to the bit (the smooth
//! shape's sine and cosine come from one evaluation of the angle). The sweep's per-sample call.
ProfileValue profileValue(ProfileShape shape, const std::vector<double>& curve, double s,
                          double maxDiameter, double peak);

//! The same profile curve with `count` values (kMinProfileCurveValues..kMaxProfileCurveValues),
//! each the curve's relative diameter at its new position, so that an editor can add or
//! remove a handle without changing the shape more than needed. Values are kept above 0.
std::vector<double> resampleProfileCurve(const std::vector<double>& values, std::size_t count);

} // namespace tuft
