#pragma once
// Internal to libtuft: the steps of the tuft generator (paper section 4), one file per section
// of the paper, that generateFill (fill.cpp) runs in order:
// - fill_around.cpp, 4.1: the tufts W_1..W_N between T_A and T_B (eq. 4-6);
// - fill_crown_neck.cpp, 4.2: the parents M, the columns towards the crown and the neck
//   (eq. 7, 8) and the rotated strokes of their tufts;
// - fill_random.cpp, 4.3: the jitter of random placement and which jittered tufts are kept.
// The decisions taken where the paper is ambiguous are those of docs/generator.md, which
// follows the same order.

#include "tuft/fill.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/style.h"
#include "tuft/types.h"

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace tuft::detail {

//! A crown root this close to the pole (radians) counts as crossing it: exactly at the pole
//! its meridian plane is undefined, and whether y delta_U lands on pi/2 or one ulp below it
//! (from phi = 0 with delta_U = pi/20, say) must not decide whether a tuft is made.
constexpr double kPoleMargin = 1e-9;

//! An angle wrapped into (-pi, pi].
double wrapAngle(double a);

//! The unit vector with azimuth theta and elevation phi.
Vec3 direction(double theta, double phi);

// --- 4.1 around the head --------------------------------------------------------------------

//! One segment A_(i-1)A_i / B_(i-1)B_i of eq. 6, prepared for interpolation by t_l and l/(N+1).
struct SegmentBlend {
  double azimuth = 0;        //!< local azimuth of A's segment (relative to A's root azimuth)
  double azimuthDelta = 0;   //!< B's local azimuth minus A's, wrapped into (-pi, pi]
  double elevation = 0;      //!< elevation of A's segment
  double elevationDelta = 0; //!< B's minus A's
  double length = 0;         //!< |A_(i-1)A_i|
  double lengthDelta = 0;    //!< |B_(i-1)B_i| - |A_(i-1)A_i|
};

//! What 4.1 decides for a fill: the N tufts around the head at their places without jitter
//! (the lattice, which is also what 4.2 rotates), and what it takes to build W_l's stroke at
//! any other root direction (4.3).
struct AroundFill {
  std::size_t count = 0;           //!< N (eq. 3)
  std::size_t points = 0;          //!< n, the control points of every tuft
  double steps = 1;                //!< N + 1, the denominator of eq. 4 and 6
  std::vector<double> diameters;   //!< d_A, d_(W,1)..d_(W,N), d_B as real numbers (eq. 4)
  std::vector<double> fractions;   //!< t_1..t_N (eq. 5, rootFractions)
  double thetaA = 0, phiA = 0;     //!< azimuth and elevation of A_1
  double radiusA = 0, radiusB = 0; //!< |A_1|, |B_1|
  std::vector<SegmentBlend> blend; //!< eq. 6, one per segment
  std::vector<double> theta, phi;  //!< root direction of W_l (eq. 5), index l - 1
  std::vector<Vec3> strokes;       //!< W_l's control points at [(l - 1) n, l n), world positions
  std::vector<int> d, p;           //!< the integers W_l stores (eq. 4 rounded), index l - 1
};

//! 4.1 for A_1..A_n and B_1..B_n relative to H (the same count) and the span of eq. 1-3:
//! eq. 4's real diameters and their rounded d and p, eq. 5's root fractions and root
//! directions, the segment blends of eq. 6, and every W_l's stroke (aroundStroke).
AroundFill planAround(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const Tuft& start,
                      const Tuft& end, const FillSpan& span, const HeadSurface& head);

//! The stroke of W_l (l = 1..N) with its root in direction (theta, phi) from H, into
//! out[0..n): the root at the distance |A_1| + (|B_1| - |A_1|) l/(N+1) snapped onto the scalp
//! (kept where the ray misses the head), then each segment with eq. 6's length and its
//! direction interpolated by t_l relative to the root's azimuth ("in the same way").
void aroundStroke(const AroundFill& around, const HeadSurface& head, std::size_t l, double theta,
                  double phi, Vec3* out);

// --- 4.2 towards the crown and the neck -----------------------------------------------------

//! A tuft that crown and neck tufts are rotated from (M_o of 4.2).
struct Parent {
  const Vec3* points = nullptr; //!< world positions
  std::size_t count = 0;        //!< number of points
  double theta = 0;             //!< root azimuth from H
  double phi = 0;               //!< root elevation from H
  int d = 50, p = 50;           //!< parameters the children keep
  Color color;                  //!< colour the children keep
  TuftStyle style;              //!< style the children keep (docs/styles.md)
  double weight = 0;            //!< its eq. 4 weight: 0 for T_A, l/(N+1) for W_l, 1 for T_B
  std::vector<double> heights;  //!< followScalp: each point's height above the scalp along
                                //!< its ray from H (NaN where the ray misses the head)
};

//! The parents M = {T_A, W_1..W_N, T_B} of 4.2 (T_B left out for a full circle), o = 1..N+2
//! at index o - 1. T_A and T_B are the user's own strokes; the W are the lattice of `around`
//! (no jitter), with the colour of T_A and T_B interpolated by t_l and the style by eq. 4's
//! weight. With `followScalp` each point's height above the scalp is measured too.
std::vector<Parent> crownNeckParents(const Tuft& start, const Tuft& end, bool sameTuft,
                                     const AroundFill& around, const HeadSurface& head,
                                     bool followScalp);

//! 4.2: whether the crown tuft U_(o,y) exists for a parent whose root has elevation phi: its
//! root phi + y delta_U stays below the crown (pi/2, less kPoleMargin), so no tuft crosses it.
bool crownStepExists(double phi, std::uint32_t y, double deltaU);

//! 4.2 with eq. 8: whether the neck tuft D_(o,y) exists for a parent whose root direction is
//! (theta, phi): (theta, phi - y delta_D) stays above the south pole and where hair grows. A
//! column ends at its first step outside: nothing further down is tried.
bool neckStepExists(double theta, double phi, std::uint32_t y, double deltaD);

//! The stroke of a crown or neck tuft of parent `m`, into `points`: the parent rotated rigidly
//! about the horizontal axis through H perpendicular to its root's meridian plane by
//! `elevationTurn` (+y delta_U for U_(o,y), -y delta_D for D_(o,y), plus the elevation jitter of
//! 4.3), then about Z by `azimuthTurn` (the azimuth jitter of 4.3, else 0); the root snapped
//! onto the scalp along its ray from H with the stroke translated along. With `followScalp`
//! (docs/generator.md, "Following the scalp") each point keeps instead the parent point's
//! height above the scalp, and the stroke its polygon's length.
void crownNeckStroke(const Parent& m, const HeadSurface& head, double elevationTurn,
                     double azimuthTurn, bool followScalp, std::vector<Vec3>& points);

// --- 4.3 random placement -------------------------------------------------------------------

//! Uniform jitter in [-pi/20, pi/20] from std::mt19937. The mapping from the 32-bit output to
//! the interval is written out because std::uniform_real_distribution is not specified
//! exactly by the standard: the same seed must give the same hair with every library.
class Jitter {
public:
  explicit Jitter(std::uint32_t seed) : engine_(seed) {}
  double next();

private:
  std::mt19937 engine_;
};

//! Whether a jittered root is kept: its elevation must stay off the poles (no tuft crosses
//! the crown), and a root whose place without jitter grows hair (eq. 8) must still grow it.
bool keepJittered(double theta, double phi, double dTheta, double dPhi);

} // namespace tuft::detail
