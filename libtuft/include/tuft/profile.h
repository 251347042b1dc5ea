#pragma once
//! \file profile.h
//! The diameter profile of a tuft (paper section 3.2, spec 1.2): 0 at the root, the maximum
//! diameter D at the arc-length fraction p', 0 again at the tip.

namespace tuft {

//! How the diameter rises to D and falls back to 0.
enum class ProfileShape {
  Smooth, //!< D sin(pi/2 s/p') then D cos(pi/2 (s-p')/(1-p')): the leaf shapes of Fig. 3
  Linear  //!< straight lines 0 -> D -> 0
};

//! p' = p/100 clamped into [0.01, 0.99], for the integer parameter p (1..100).
double peakFraction(int p);

//! Diameter at arc-length fraction s in [0, 1] (0 outside), for maximum D at fraction peak.
double profileDiameter(ProfileShape shape, double s, double maxDiameter, double peak);

//! d(diameter)/ds at s, the one-sided value at the kinks of the linear profile (the left
//! one at s = peak).
double profileSlope(ProfileShape shape, double s, double maxDiameter, double peak);

} // namespace tuft
