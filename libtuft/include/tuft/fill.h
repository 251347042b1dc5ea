#pragma once
//! \file fill.h
//! The tuft generator (paper section 4): fills the gap between a start tuft T_A and an end
//! tuft T_B with interpolated tufts around the head (4.1), towards the crown and towards the
//! neck (4.2), optionally with random jitter of the roots (4.3). Equation numbers are the
//! paper's; the decisions taken where it is ambiguous are in docs/generator.md.
//! All angles are in radians, all positions relative to H unless said otherwise.

#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/types.h"

#include <vector>

namespace tuft {

//! Most tufts one fill may make (around + crown + neck); more is an InvalidInput.
constexpr std::size_t kMaxTuftsPerFill = 20000;

//! Azimuth theta = atan2(y, x) in (-pi, pi] of a direction from H.
double azimuth(const Vec3& v);
//! Elevation phi = asin(z/|v|) in [-pi/2, pi/2] of a direction from H.
double elevation(const Vec3& v);

//! Eq. 1-3 for roots a and b (relative to H).
struct FillSpan {
  double alpha = 0; //!< azimuth turn from a to b, counter-clockwise seen from +Z positive:
                    //!< in [0, 2 pi] counter-clockwise, in [-2 pi, 0] clockwise
  double beta = 0;  //!< elevation of b minus elevation of a
  double gamma = 0; //!< angle between the roots (eq. 2)
  double e = 0;     //!< arc length between the roots, (|A_1| + |B_1|)/2 gamma (eq. 1)
  int count = 0;    //!< N = floor(mW/100 * k * e) (eq. 3)
};
//! Eq. 1-3. `sameTuft` gives the full circle (alpha = gamma = 2 pi; alpha = -2 pi clockwise).
//! `direction` says which way alpha is measured (docs/generator.md, "Direction"): the paper's
//! counter-clockwise, clockwise (alpha - 2 pi, 0 staying 0), or the shorter of the two.
FillSpan fillSpan(const Vec3& rootA, const Vec3& rootB, bool sameTuft, int mW, double k,
                  FillDirection direction = FillDirection::CounterClockwise);

//! Root fractions t_1..t_N (eq. 5, as docs/generator.md decides: taken literally it puts W_N
//! on T_B): gaps follow the mean diameter of each neighbouring pair; `diameters` holds d_A,
//! d_1..d_N, d_B (N + 2 values).
std::vector<double> rootFractions(const std::vector<double>& diameters);

//! Eq. 7: the elevation step towards the crown (delta_U) for density mU, and towards the
//! neck (delta_D) for mD: pi/2 - 9/20 pi m/100.
double elevationStep(int density);

//! Eq. 8: whether hair grows in the direction (theta, phi) from H: not on the face
//! (phi <= 0 with -5/6 pi < theta < -1/6 pi), not below the nape (phi <= -pi/3).
bool hairGrows(double theta, double phi);

//! `count` points (>= 2) spaced evenly by arc length along the polygon through `points`
//! (>= 2), its first and last points kept: how T_A and T_B are brought to one point count
//! when Fill::resample is set.
std::vector<Vec3> resampleByArcLength(const std::vector<Vec3>& points, std::size_t count);

//! What one fill makes. Generated tufts have ids 0 (numbered by the caller) and `fill` set.
struct FillResult {
  std::vector<Tuft> around; //!< W_1..W_N (4.1)
  std::vector<Tuft> crown;  //!< U_(o,y) (4.2)
  std::vector<Tuft> neck;   //!< D_(o,y) (4.2)
  FillSpan span;            //!< the eq. 1-3 figures
};

//! Runs the generator for `fill` between `start` and `end` (the same tuft for a full circle),
//! snapping roots onto `head`. Throws InvalidInput for densities outside 1..100, differing
//! point counts (unless fill.resample), or more than kMaxTuftsPerFill tufts.
FillResult generateFill(const Fill& fill, const Tuft& start, const Tuft& end,
                        const HeadSurface& head, const ProjectSettings& settings);

} // namespace tuft
