#pragma once
//! \file sweep_cache.h
//! Sweeping a hairstyle again after an edit without sweeping what did not change: every tuft
//! is swept on its own and kept, keyed by what its sweep depends on (its geometry and the
//! sweep context), not by its id, so that the generated tufts whose ids shift when a user tuft
//! is added or removed are not swept again. A rebuild sweeps only the tufts the previous
//! cache does not have and says whether the merged mesh keeps its layout (then only the
//! changed tufts' ranges need writing, patchSweepCache) or not (mergeSweepCache). Either
//! way the merged mesh is the one sweepHairstyle makes of the same tufts, to the bit.

#include "tuft/hairstyle.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/types.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace tuft {

//! What the sweep of a tuft depends on besides the tuft itself.
struct SweepContext {
  Vec3 headCenter{0.0}; //!< H: the root is buried towards it, the first frame faces away
  double f = 1.0;       //!< burying distance of P_0 (world units)
  SweepOptions options; //!< sides and sampling; `threads` sweeps and merges, it changes no mesh
};

//! The context of a project's settings on a head whose reference point is `headCenter`.
SweepContext sweepContext(const ProjectSettings& settings, const Vec3& headCenter);

//! Whether every tuft sweeps to the same mesh in both contexts: H, f and every option but
//! `threads` equal, to the bit.
bool sameSweepContext(const SweepContext& a, const SweepContext& b);

//! A hash of what of a tuft its sweep depends on: control points, D, p', profile, profile
//! curve and style (not the id, not the colour). Equal for tufts that sameSweepInput says
//! sweep alike.
std::size_t sweepKey(const TuftGeometry& tuft);

//! Whether two tufts sweep to the same mesh in the same context, ids and colours aside: the
//! fields of sweepKey equal to the bit (a profile curve counts even when the profile is not
//! ProfileShape::Curve, which only costs a sweep when such a curve is edited).
bool sameSweepInput(const TuftGeometry& a, const TuftGeometry& b);

//! One tuft swept on its own.
struct SweptTuft {
  TuftGeometry geometry; //!< what was swept (its id and colour: those it had then)
  std::size_t key = 0;   //!< sweepKey(geometry)
  HairMesh mesh;         //!< sweepTuft of geometry into an empty mesh: one tuft, indices from 0
};

//! One tuft of a hairstyle in a SweepCache: its sweep, shared with every cache that has a
//! tuft of the same sweep input, and the id and colour it has in this hairstyle.
struct CachedTuft {
  std::shared_ptr<const SweptTuft> sweep; //!< never null in a cache made by rebuildSweepCache
  std::int32_t id = 0;                    //!< written to the TuftId arrays and the range
  Color color;                            //!< written to the range
};

//! Every tuft of a hairstyle swept on its own, in the hairstyle's order: what its merged mesh
//! is made of.
struct SweepCache {
  SweepContext context;          //!< the tufts were swept in this context
  std::vector<CachedTuft> tufts; //!< one per tuft, in order
  //! Vertices and triangles of the merged mesh.
  std::size_t vertexCount() const;
  std::size_t triangleCount() const;
};

//! What rebuildSweepCache made, and how the merged mesh changes from the previous cache's.
struct SweepRebuild {
  SweepCache cache;               //!< the new hairstyle's tufts
  std::vector<std::size_t> swept; //!< indices of the tufts swept anew, increasing
  std::size_t reused = 0;         //!< tufts taken from the previous cache
  //! The previous cache had as many tufts, each with the vertex and triangle counts of the
  //! new tuft at its index: the merged mesh keeps every range, and patchSweepCache writes
  //! the `changed` ones into the previous merged mesh. Otherwise it is a new layout, for
  //! mergeSweepCache.
  bool sameLayout = false;
  //! With sameLayout: the indices whose sweep, id or colour differ from the previous cache's
  //! at the same index, increasing; empty otherwise.
  std::vector<std::size_t> changed;
};

//! Sweeps `tufts` in `context`, taking from `previous` (null for none) the sweep of every tuft
//! whose sweep input (sameSweepInput) is that of one of its tufts, at any index, when the two
//! contexts are the same (sameSweepContext); the others are swept in parallel on
//! context.options.threads. `previous` is only read, so it may be merged or shown meanwhile.
//! Throws what sweepTuft throws for a tuft that cannot be swept (InvalidInput naming it), and
//! LimitExceeded when the merged mesh would have more than kMaxHairTriangles (sweep.h), so
//! that neither merge nor patch of what it returns throws for its size.
SweepRebuild rebuildSweepCache(const SweepCache* previous, const std::vector<TuftGeometry>& tufts,
                               const SweepContext& context);

//! rebuildSweepCache for the tufts of a hairstyle (tuftGeometry under `settings`), swept on
//! the head whose reference point is `headCenter`. The message of a generated tuft that cannot
//! be swept begins "generated tuft <id>" instead of "tuft <id>".
SweepRebuild rebuildSweepCache(const SweepCache* previous, const Hairstyle& hairstyle,
                               const ProjectSettings& settings, const Vec3& headCenter);

//! Merges the tufts of `cache` into `out` (its content replaced, its allocations reused; an
//! array that must grow gets an eighth more room, so that a merge after a few tufts were added
//! fits into it again): the mesh sweepHairstyle makes of the same tufts in the same context,
//! to the bit, tuft ranges, ids and colours included. Copies in parallel on
//! cache.context.options.threads. Throws LimitExceeded, `out` then empty, beyond
//! kMaxHairTriangles, like sweepHairstyle.
void mergeSweepCache(const SweepCache& cache, HairMesh& out);

//! Convenience: mergeSweepCache into a new mesh.
HairMesh mergeSweepCache(const SweepCache& cache);

//! Writes tufts `changed` of `cache` (indices, as SweepRebuild::changed) into `mesh`, the
//! merged mesh of a cache of the same layout (SweepRebuild::sameLayout) that differs from
//! `cache` in those tufts only: `mesh` is then mergeSweepCache(cache), and only those tufts'
//! ranges were written. Throws InvalidInput, `mesh` unchanged, when `mesh` does not have the
//! layout of `cache` (tuft count, or any range's start and counts) or an index is outside it.
void patchSweepCache(const SweepCache& cache, const std::vector<std::size_t>& changed,
                     HairMesh& mesh);

} // namespace tuft
