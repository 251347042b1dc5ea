#pragma once
//! \file budget.h
//! Fitting a hairstyle into a triangle budget. Game artists work to budgets (a character's
//! hair is typically a few thousand triangles), so `tuft export --max-triangles N` chooses the
//! ring sides and the sampling along the strokes (SweepOptions) that fit N. A tuft of R rings
//! of M sides has 2 R M triangles, and the rings are counted by the sweep itself (with 3
//! sides, the cheapest), styles and all, so the counts are exact; the final choice is swept
//! once more with its own sides. Plain geometry, no VTK: it lives beside the scene because
//! the front ends call it between loadSceneUnswept and sweepScene.

#include "tuft/sweep.h"
#include "tuft/types.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tuft::vtk {

//! What the sweep must fit.
struct TriangleBudget {
  std::size_t maxTriangles = 0; //!< N, the most triangles allowed; 0 = no budget
  std::optional<int> sides;     //!< ring sides fixed by the user (--sides), else chosen
  //! uniform sampling fixed by the user (--samples), else chosen
  std::optional<int> samplesPerSegment;
};

//! The sweep options chosen for a budget and what they make.
struct BudgetChoice {
  tuft::SweepOptions sweep;  //!< options to sweep with (threads as in the base options)
  std::size_t rings = 0;     //!< rings of all tufts together
  std::size_t triangles = 0; //!< triangles the sweep makes: 2 * rings * sides
};

//! `base` with uniform sampling: `samplesPerSegment` (K, 1..64) samples per Bezier segment and
//! no adaptive refinement, so a tuft of n control points (n segments from P_0 to S_n) gets
//! exactly K n - 1 rings. Throws InvalidInput for K outside 1..64.
tuft::SweepOptions uniformSampling(const tuft::SweepOptions& base, int samplesPerSegment);

//! Rings of all tufts together when swept with `options` (counted by sweeping them with 3
//! sides). Throws what sweepHairstyle throws for a bad tuft or bad options.
std::size_t countRings(const std::vector<tuft::TuftGeometry>& tufts, const tuft::Vec3& headCenter,
                       double f, const tuft::SweepOptions& options);

//! The sweep options for `budget`, starting from the project's `base` options:
//! - sides and samples both fixed: those, checked against N;
//! - samples fixed: the most sides (up to 64) that fit;
//! - sides fixed: the finest sampling that fits (adaptive, the angle and radius tolerances
//!   scaled together, or uniform);
//! - neither: both chosen. Every pair of sides (3..64) and sampling candidate that fits is
//!   considered; among the pairs that reach at least 90% of N (else 75%, else the most
//!   triangles that fit) the one whose sides are closest to base.sides * sqrt(N / T_base) wins,
//!   T_base being the triangles of `base`: sides and rings grow or shrink together, keeping
//!   the proportions of the project's own sweep.
//! Without a budget (maxTriangles 0) the fixed sides and samples are applied to `base`.
//! Throws InvalidInput when even the coarsest choice (3 sides, or the fixed ones; one sample
//! per segment) exceeds N, naming both numbers.
BudgetChoice fitTriangleBudget(const std::vector<tuft::TuftGeometry>& tufts,
                               const tuft::Vec3& headCenter, double f,
                               const tuft::SweepOptions& base, const TriangleBudget& budget);

//! The options in words, e.g. "6 sides, adaptive sampling (max angle 14.2 degrees, radius
//! tolerance 0.0473, 1 sample per segment, up to 6 refinements)" or "6 sides, uniform
//! sampling (2 samples per segment, no refinement)".
std::string describeSweep(const tuft::SweepOptions& options);

} // namespace tuft::vtk
