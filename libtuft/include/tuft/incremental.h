#pragma once
//! \file incremental.h
//! Re-sweeping one edited tuft of a swept hairstyle without sweeping the others: the path the
//! modeler takes while a control point is dragged. The result is the mesh sweepHairstyle
//! would make with the edited tuft, to the bit.

#include "tuft/mesh.h"
#include "tuft/sweep.h"

#include <cstddef>

namespace tuft {

//! What resweepTuft had to change.
enum class ResweepChange {
  InPlace, //!< same vertex and triangle counts: only the tuft's own ranges were rewritten
  Resized  //!< other counts: the arrays after the tuft moved, and so did the later tufts'
           //!< ranges and triangle indices
};

//! Replaces tuft number `index` of `mesh` (as made by sweepHairstyle, or kept up to date by
//! this function) with the sweep of `tuft`, which gives its id and colour too. headCenter, f
//! and options must be those the mesh was swept with. `scratch` receives the new tuft first;
//! pass the same one every time to reuse its allocations. Throws InvalidInput, leaving `mesh`
//! as it was, when index is not that of a tuft of `mesh`, when the mesh's tuft ranges do not
//! follow each other without gaps, or when `tuft` cannot be swept (the sweepTuft message).
ResweepChange resweepTuft(const TuftGeometry& tuft, std::size_t index, const Vec3& headCenter,
                          double f, const SweepOptions& options, HairMesh& mesh, HairMesh& scratch);

} // namespace tuft
