#pragma once
//! \file keep_outside.h
//! Keeping a stroke outside the head (docs/method.md, "Keeping hair outside the head"): the
//! control points after the root that lie closer to the scalp than a margin, or inside the
//! head, are pushed out along the head's normal to the margin, and wherever the curve through
//! them still dips below the margin between two points, a point is added there, pushed out
//! the same way, until the sampled centre line clears the head by three quarters of the margin
//! at least (the curve between points sags a little towards a convex scalp). The root S_1 stays
//! where it is (it is planted on the scalp, and P_0 is buried on purpose, paper 3.1), and the
//! margin rises smoothly from 0 at the root to its full value 10 margins along the curve. Points
//! that were far enough out are left exactly as they were, so the stroke keeps its shape; a stroke
//! kept outside is kept outside as it is. Points pushed out to (nearly) the same place become
//! one, and a push that finds no way out leaves the point as it is: the points are always finite.
//! A spiral's reach (KeepOutsideOptions::curlReach) is added to the margin; where the curve
//! clears the margin but not that, no point is added (it would bend the stroke, and a bent
//! stroke takes a smaller curl, docs/styles.md): the control points on either side of the dip
//! are lifted further out along the normal by the deficit, until the curve clears it.

#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/types.h"

#include <cstddef>
#include <vector>

namespace tuft {

//! The largest margin a project may ask for (world units).
constexpr double kMaxOutsideMargin = 10.0;
//! The margin the modeler gives new tufts and fills (world units: 2 mm on the bundled heads).
constexpr double kDefaultOutsideMargin = 0.2;

//! How a stroke is kept outside.
struct KeepOutsideOptions {
  double margin = kDefaultOutsideMargin; //!< least distance of the centre line from the head
  double curlReach = 0.0; //!< how far a spiral moves the centre line off the stroke (world units)
  double curlStart = 0.0; //!< where the curl starts: arc fraction from S_1 to the tip, [0, 1)
  double curlTurns = 0.0; //!< |turns| of the spiral, which set how fast its reach grows in
  double rampMargins = 10.0;  //!< the margin grows from 0 at the root over this many margins
  int samplesPerSegment = 24; //!< checks of the curve per segment between two points
  int passes = 8; //!< rounds of added points at most (twice as many of lifts for a spiral)
  std::size_t maxAddedPoints = 32; //!< points added at most
};

//! The control points S_1..S_n of a stroke (buried towards H by f, paper 3.1) kept outside
//! the head as the file comment says. Throws InvalidInput for a margin outside
//! 0..kMaxOutsideMargin and what makeStroke refuses. Never returns more than
//! kMaxControlPoints points.
std::vector<Vec3> keepOutside(const std::vector<Vec3>& points, const HeadSurface& head, double f,
                              const KeepOutsideOptions& options = {});

//! The options for one tuft: its keepOutside margin, and its spiral curl's reach (A D) and
//! start (a wave moves the centre line across the scalp, not into the head).
KeepOutsideOptions keepOutsideOptions(const Tuft& tuft, const ProjectSettings& settings);

//! Replaces the points of every tuft of `tufts` from index `first` on whose keepOutside is
//! set by keepOutside's, in parallel; the other tufts stay as they are.
void keepTuftsOutside(std::vector<Tuft>& tufts, std::size_t first, const HeadSurface& head,
                      const ProjectSettings& settings);

} // namespace tuft
