#pragma once
//! \file edits.h
//! Every edit the modeler and the `tuft` CLI make to a project, as functions from a project
//! to the edited project. A front end keeps the project before and after (the modeler's undo
//! step) and never computes ids, names or geometry itself, so the same action gives the same
//! result everywhere. Each function leaves its input untouched and throws InvalidInput, naming
//! the tuft or fill, when the edit cannot be made; the edited project is not validated here
//! (validateProject and the sweep do that when it is built).

#include "tuft/head.h"
#include "tuft/project.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tuft {

//! A project after an edit, and what the edit made or removed.
struct EditResult {
  Project project;                        //!< the edited project
  std::int32_t id = 0;                    //!< the tuft or fill the edit made (0: none)
  std::vector<std::int32_t> removedFills; //!< fills removed with it (a deleted tuft's fills)
};

//! A turn of this many degrees about the vertical axis through H sets a duplicate apart from
//! its source, so that it shows.
constexpr double kDuplicateTurnDegrees = 10.0;

//! Adds `tuft` as a new user tuft with the next free id (Project::nextTuftId); an empty name
//! becomes "Tuft <id>". InvalidInput when it has fewer than 2 control points.
EditResult addTuft(const Project& project, Tuft tuft);

//! Removes the user tuft `id` and every fill that starts or ends at it (a fill cannot outlive
//! its tufts); their ids are in removedFills, in project order. Its mirror twin (symmetry.h), if
//! any, stays and is unlinked. It leaves its group (groups.h), which stays even when empty.
//! InvalidInput for an unknown id.
EditResult deleteTuft(const Project& project, std::int32_t id);

//! Replaces the user tuft whose id is `tuft.id` by `tuft` (a property edit). InvalidInput
//! for an unknown id.
Project updateTuft(const Project& project, const Tuft& tuft);

//! updateTuft with the tuft `id` changed by `edit` (which must not change the id).
Project editTuft(const Project& project, std::int32_t id, const std::function<void(Tuft&)>& edit);

//! The hairstyle's spring-bone settings (settings.spring, docs/rig.md) changed by `edit`,
//! starting from the ones in force (SpringSettings{} when the project sets none); the result
//! always sets them. The values are not checked here (validateProject does).
Project editSpringSettings(const Project& project,
                           const std::function<void(SpringSettings&)>& edit);

//! A copy of the user tuft `id` with the next free id, named "<name> copy", turned by
//! kDuplicateTurnDegrees about the vertical (Z) axis through H and moved rigidly so that its
//! root lies on the scalp (snapRootToScalp). It is no baked tuft and no twin: `fill` and
//! `mirrorOf` are cleared. It joins the source's group (groups.h), at its end, when the source
//! is in one.
EditResult duplicateTuft(const Project& project, std::int32_t id, const HeadSurface& head);

//! The mirror image of the user tuft `id` in the head's plane of symmetry x = H.x, with the
//! next free id, named "<name> mirrored", its root snapped onto the scalp (snapRootToScalp);
//! `fill` and `mirrorOf` are cleared (addTwin in symmetry.h links the two). It joins the
//! source's group as duplicateTuft's copy does.
EditResult mirrorTuft(const Project& project, std::int32_t id, const HeadSurface& head);

//! Moves control point `index` of the user tuft `tuftId` to `position`. The root (index 0)
//! stays on the scalp: it goes where the ray from H towards `position` leaves the head
//! (HeadSurface::scalpPoint); a position from which no such ray leaves the head is refused.
//! InvalidInput for an unknown tuft, an index out of range, or a refused root.
Project moveControlPoint(const Project& project, std::int32_t tuftId, std::size_t index,
                         const Vec3& position, const HeadSurface& head);

//! The stroke moved rigidly so that its root lies on the scalp along the ray from H (the rule
//! for generated roots, docs/generator.md); unchanged when there is no such point.
void snapRootToScalp(Tuft& tuft, const HeadSurface& head);

//! Sets the profile shape of `tuft`. The first time a tuft gets ProfileShape::Curve (its curve
//! is empty), the curve starts as the profile it had (startingProfileCurve), so that switching
//! changes its shape little.
void setProfileShape(Tuft& tuft, ProfileShape shape);

//! How many values startingProfileCurve gives.
constexpr std::size_t kStartingProfileCurveValues = 5;

//! The smallest profile curve value editors offer: the format wants values above 0 (a 0 inside
//! the tuft would cut it in two, docs/styles.md).
constexpr double kMinProfileCurveValue = 0.01;

//! The tuft's current profile (smooth or linear at its p; a curve counts as smooth) sampled at
//! kStartingProfileCurveValues evenly spaced arc fractions, each clamped to
//! kMinProfileCurveValue..1.
std::vector<double> startingProfileCurve(const Tuft& tuft);

//! Adds `fill` as a new fill with the next free id (Project::nextFillId); an empty name becomes
//! "Fill <id>". InvalidInput when its start or end tuft is not a user tuft of the project.
EditResult addFill(const Project& project, Fill fill);

//! Removes the fill `id`. InvalidInput for an unknown id.
Project deleteFill(const Project& project, std::int32_t id);

//! Replaces the fill whose id is `fill.id` by `fill`. InvalidInput for an unknown id, or when
//! its start or end tuft is not a user tuft of the project.
Project updateFill(const Project& project, const Fill& fill);

//! The project with the fill `id` replaced by the tufts it generates, appended to the user
//! tufts with the ids and names the generator gives them (expandHairstyle) and `fill` = id:
//! the same tufts as bakeAllFills makes of that fill; they join no group (groups.h). InvalidInput
//! for an unknown id or a fill that cannot be generated (the expandHairstyle message).
Project bakeFill(const Project& project, std::int32_t id, const HeadSurface& head);

//! The project with every fill replaced by its generated tufts (bakeFill of each, in one go:
//! every generated tuft keeps its id and name).
Project bakeAllFills(const Project& project, const HeadSurface& head);

//! The project with a relative head path made absolute against `projectDir` (the current
//! folder when empty), lexically normalised; other projects unchanged. Editors keep head paths
//! absolute in memory so that the project does not depend on where it will be saved.
//! Reference image paths are made absolute too (withAbsoluteReferencePaths, references.h).
Project withAbsoluteHeadPath(Project project, const std::string& projectDir);

//! The project with an absolute head path made relative to `folder` where that is possible
//! (lexically, "../" included); other projects unchanged. For files that are read back only
//! through editors that resolve the path again (the modeler's recovery files). Reference image
//! paths are made relative too (withReferencePathsRelativeTo, references.h).
Project withHeadPathRelativeTo(Project project, const std::string& folder);

//! The project as it is to be written to the file `targetFile`, when it was read from (or its
//! relative head path is relative to) `projectDir`: the head path made relative to the target's
//! folder. The format keeps head files inside the project's folder (docs/project-format.md), so
//! a target whose folder the head file is not inside is refused with InvalidInput naming
//! `targetFile`, the head file and a folder that would do. Reference image paths are made
//! relative to the target's folder as well, "../" allowed (references.h).
Project relocateProject(Project project, const std::string& projectDir,
                        const std::string& targetFile);

} // namespace tuft
