#pragma once
//! \file fill_span.h
//! What a fill will cover, found before it is made: the arc of its span over the scalp, the
//! roots of the tufts it will make, and whether the span runs over the face (the face side of
//! the paper's eq. 8). For editors that show a fill while its ends and its direction are being
//! chosen (docs/generator.md, "Direction"). All positions are world positions.

#include "tuft/fill.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/types.h"

#include <cstddef>
#include <string>
#include <vector>

namespace tuft {

//! How a span meets the face side of eq. 8, the azimuths -5/6 pi < theta < -1/6 pi.
struct FaceCrossing {
  //! Part of the span lies on the face side at phi <= 0, where eq. 8 grows no hair: the
  //! tufts around the head (4.1) would have their roots on the face.
  bool belowHairline = false;
  //! The span runs over the whole face side, in at one side and out at the other (never for
  //! a fill once around the head, which the user asks for with the same tuft twice).
  bool acrossFace = false;
  bool any() const { return belowHairline || acrossFace; }
};

//! How the span of 4.1 from a root in direction (thetaA, phiA) meets the face side. The span
//! is the path of eq. 5's roots, (thetaA + t alpha, phiA + t beta) for t in [0, 1], so the
//! answer is exact: both angles are linear in t.
FaceCrossing spanFaceCrossing(double thetaA, double phiA, const FillSpan& span, bool sameTuft);

//! The reason for a face crossing in words ("" when there is none).
std::string describeFaceCrossing(const FaceCrossing& face);

//! What previewFillSpan finds.
struct FillSpanPreview {
  FillSpan span;           //!< eq. 1-3, measured in the fill's direction
  std::vector<Vec3> arc;   //!< points along the span from A_1 to B_1, on the scalp
  std::vector<Vec3> roots; //!< the root of every tuft the fill makes (around, crown, neck)
  FaceCrossing face;       //!< how the span meets the face side of eq. 8
  std::string refused;     //!< generateFill's reason when it refuses the fill ("" otherwise)
};

//! The span of `fill` between `start` and `end` (the same tuft for once around) on `head`:
//! `arcPoints` (>= 2) points at t = i/(arcPoints - 1) along the path of eq. 5's roots, each
//! where the ray from H in that direction leaves the head (at eq. 5's interpolated distance
//! from H where the ray misses it); the roots generateFill makes; the face check. A fill that
//! generateFill refuses still has its arc and face check, with `refused` set and no roots;
//! a tuft without points or with its root at H gives no arc either. Never throws InvalidInput.
FillSpanPreview previewFillSpan(const Fill& fill, const Tuft& start, const Tuft& end,
                                const HeadSurface& head, const ProjectSettings& settings,
                                std::size_t arcPoints = 65);

} // namespace tuft
