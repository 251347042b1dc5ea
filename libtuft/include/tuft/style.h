#pragma once
//! \file style.h
//! The style of a tuft beyond the paper's d and p (docs/styles.md): its cross-section, a twist
//! of the cross-section from root to tip, and a curl of the centre line. The default style is
//! the paper's round, straight tube, and gives exactly the mesh the sweep made before styles.

#include "tuft/cross_section.h"
#include "tuft/curl.h"

#include <string>

namespace tuft {

//! Largest |twist| a project may ask for, in degrees (ten full turns).
constexpr double kMaxTwistDegrees = 3600.0;

//! Cross-section, twist and curl of one tuft.
struct TuftStyle {
  CrossSectionShape shape = CrossSectionShape::Round; //!< cross-section preset
  double flatness = 0.0; //!< squash along the normal, 0..1 (not used by Round)
  double twist = 0.0;    //!< turn of the cross-section from the root S_1 to the tip, degrees
  Curl curl;             //!< wave or spiral of the centre line
  bool operator==(const TuftStyle& o) const {
    return shape == o.shape && flatness == o.flatness && twist == o.twist && curl == o.curl;
  }
  bool operator!=(const TuftStyle& o) const { return !(*this == o); }
  //! Whether the sweep can take the round, untwisted, uncurled path (today's exact mesh).
  bool plain() const { return shape == CrossSectionShape::Round && twist == 0.0 && !curl.active(); }
};

//! Throws InvalidInput "<who>: <field> <value> is outside <range>" for a value the sweep does
//! not accept: flatness outside 0..1, |twist| above kMaxTwistDegrees, a curl amplitude outside
//! 0..kMaxCurlAmplitude, |turns| above kMaxCurlTurns, a start outside [0, 1), anything not
//! finite, or an unknown shape or kind.
void checkStyle(const TuftStyle& style, const std::string& who);

//! The style of the generated tuft a fraction w of the way from T_A's style `a` to T_B's `b`
//! (the generator's eq. 4 for styles, w = l/(N+1)): flatness, twist and the curl's amplitude,
//! turns and start are interpolated linearly. The shape is a's, except that Round and Ellipse
//! are one family (a round tuft is an ellipse of flatness 0): between them the result is an
//! Ellipse whose flatness grows from 0 on the round side. The curl kind is a's, or b's when a
//! has none (whose amplitude then counts as 0, so that the curl grows in across the fill).
TuftStyle interpolateStyle(const TuftStyle& a, const TuftStyle& b, double w);

//! The turn of the cross-section (radians) at arc fraction s of a stroke whose root S_1 lies at
//! fraction `rootFraction`: 0 up to the root, then linear, reaching the style's twist at s = 1.
double twistAngle(const TuftStyle& style, double s, double rootFraction);

} // namespace tuft
