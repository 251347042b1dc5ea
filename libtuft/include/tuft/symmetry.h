#pragma once
//! \file symmetry.h
//! Mirror twins (live symmetry): two user tufts linked by Tuft::mirrorOf, each the mirror image
//! of the other in the head's plane of symmetry x = H.x (the plane mirrorTuft uses). An editor
//! with symmetry on applies each edit of a tuft to its twin with these functions, in one undo
//! step; the file keeps the links (docs/project-format.md, "mirrorOf"). Like edits.h, each
//! function leaves its input untouched and throws InvalidInput, naming the tuft, when the edit
//! cannot be made.

#include "tuft/edits.h"
#include "tuft/head.h"
#include "tuft/project.h"

#include <cstdint>
#include <vector>

namespace tuft {

//! The id of the twin of the user tuft `id` (its mirrorOf), or 0 when it has none or there is
//! no such tuft.
std::int32_t twinOf(const Project& project, std::int32_t id);

//! `twin` made the mirror image of `source`: every control point of `source` with x replaced
//! by 2 H.x - x and the root snapped onto the scalp (snapRootToScalp), as mirrorTuft makes it;
//! every other property copied (d, p, profile and its curve, colour, style, keepOutside, rig,
//! spring). The twin keeps its own id, name, mirrorOf and fill.
void mirrorInto(const Tuft& source, Tuft& twin, const HeadSurface& head);

//! mirrorTuft of the user tuft `id` (the new tuft's id is EditResult::id) with both tufts
//! linked to each other. InvalidInput for an unknown tuft or one that already has a twin.
EditResult addTwin(const Project& project, std::int32_t id, const HeadSurface& head);

//! Links the user tufts `a` and `b` as twins without changing their geometry. InvalidInput
//! for an unknown tuft, a == b, or a tuft that already has another twin.
Project linkTwins(const Project& project, std::int32_t a, std::int32_t b);

//! The twin of the user tuft `id` made its mirror image again (mirrorInto), after an edit of
//! `id`. A tuft without a twin: the project unchanged. InvalidInput for an unknown tuft.
Project propagateToTwin(const Project& project, std::int32_t id, const HeadSurface& head);

//! deleteTuft of the user tuft `id` and of its twin, if it has one, with every fill that starts
//! or ends at either (removedFills, in project order). InvalidInput for an unknown tuft.
EditResult deleteWithTwin(const Project& project, std::int32_t id);

//! The mirror image of `fill` in the plane of symmetry: its start and end replaced by their
//! twins, its direction turned (a mirror makes counter-clockwise clockwise and the other way;
//! Shorter stays), every other value, its id and name included, kept. InvalidInput when an end
//! has no twin.
Fill mirroredFill(const Project& project, const Fill& fill);

//! Whether New Fill with symmetry makes a mirror image of `fill`: both its ends have twins, and
//! its mirror image is not itself again (ends that are each other's twins, the other way about).
bool hasMirrorFill(const Project& project, const Fill& fill);

//! `ids` without the tufts whose twin comes earlier in it: an edit of one twin reaches the other
//! through propagateToTwin, so each pair is edited once.
std::vector<std::int32_t> oneOfEachTwin(const Project& project,
                                        const std::vector<std::int32_t>& ids);

//! The fill between the twins of the ends of the fill `id`, as mirroredFill makes its ends
//! (start to start, end to end); 0 when an end has no twin or there is no such fill.
//! InvalidInput for an unknown fill.
std::int32_t mirrorFillOf(const Project& project, std::int32_t id);

//! The user tuft `id` and its twin no longer linked; both geometries unchanged. InvalidInput
//! for an unknown tuft or one without a twin.
Project unlinkTwin(const Project& project, std::int32_t id);

} // namespace tuft
