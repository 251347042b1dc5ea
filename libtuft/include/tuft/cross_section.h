#pragma once
//! \file cross_section.h
//! The cross-section of a tuft (docs/styles.md): round, as in the paper, or one of the presets
//! artists use for anime hair (a flat ribbon, a ridge, a crescent hugging the scalp).
//!
//! A cross-section is given for unit radius in the sweep's frame at a sample: x along the
//! frame normal, y along the binormal. The first frame's normal at the root points away from
//! H, so -x faces the scalp: an ellipse's minor axis lies along x (its flat side against the
//! head), a triangle has a corner at +x and a flat side at -x, a crescent is concave towards
//! -x. Every shape spans y in [-1, 1], so the tuft is D wide across the scalp whatever its
//! shape. Rings are sampled at the angle parameter theta_j = 2 pi j / M from +x towards +y,
//! the same as the round ring, so texture coordinates and vertex order do not change.

#include "tuft/types.h"

#include <optional>
#include <string>
#include <vector>

namespace tuft {

//! The cross-section presets.
enum class CrossSectionShape {
  Round,    //!< a circle (the paper's tube); flatness is not used
  Ellipse,  //!< a circle squashed along the normal: a ribbon lying on the scalp
  Triangle, //!< an equilateral triangle, a corner away from the scalp, squashed by flatness
  Diamond,  //!< a square on its corner (|x| + |y| = 1), squashed by flatness: a ridged ribbon
  Crescent  //!< a bent ellipse, concave towards the scalp, half as thick as the ellipse
};

//! Largest squash: at flatness 1 the thickness along the normal is this fraction of the width,
//! so that a ribbon keeps a volume, a front and a back that do not touch.
constexpr double kMinThicknessRatio = 0.1;

//! The name of a shape in project files: "round", "ellipse", "triangle", "diamond", "crescent".
const char* crossSectionName(CrossSectionShape shape);

//! The shape with that name (as crossSectionName writes it), or nullopt.
std::optional<CrossSectionShape> crossSectionFromName(const std::string& name);

//! Thickness along the normal relative to the width for flatness f in [0, 1]:
//! 1 - (1 - kMinThicknessRatio) f, so 1 at f = 0 and 0.1 at f = 1 (f is clamped into [0, 1]).
double thicknessRatio(double flatness);

//! The point of the unit cross-section at angle parameter theta (radians, from +x towards +y),
//! with a = thicknessRatio(flatness):
//! - Round:    (cos t, sin t)
//! - Ellipse:  (a cos t, sin t)
//! - Triangle: rho (a cos t, sin t), rho = (1/2) / cos(t - m), m the nearest of pi/3, pi, 5pi/3
//!             (the circumradius is 1, corners at t = 0, 2pi/3, 4pi/3)
//! - Diamond:  rho (a cos t, sin t), rho = 1 / (|cos t| + |sin t|)
//! - Crescent: (a/2 cos t + 1/4 cos 2t, sin t): horns at (-1/4, +-1), the middle 1/4 away from
//!             the scalp; the two arcs are a cos t apart at height sin t, so the ring never
//!             crosses itself for any flatness.
Vec2 crossSectionPoint(CrossSectionShape shape, double flatness, double theta);

//! One ring of a cross-section with `sides` vertices, for unit radius.
struct CrossSectionRing {
  std::vector<Vec2> points;  //!< vertex j at crossSectionPoint(theta_j), theta_j = 2 pi j / M
                             //!< (for a crescent of odd M, plus pi / (2M), see the .cpp)
  std::vector<Vec2> normals; //!< unit outward normals in the same plane
  double reach = 1.0;        //!< the largest |point|: how far the ring reaches from its centre
};

//! The ring of `sides` (3..64) vertices. Normals: the exact circle's for Round; for the other
//! shapes the bisector of the outward normals of the two sides that meet at the vertex (a
//! side's own normal in the middle of a straight side; close to the smooth curve's normal for
//! many sides).
CrossSectionRing crossSectionRing(CrossSectionShape shape, double flatness, int sides);

} // namespace tuft
