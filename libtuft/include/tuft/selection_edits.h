#pragma once
//! \file selection_edits.h
//! Edits of several user tufts at once (an editor's multiple selection): one rigid or scaling
//! transform about H applied to all of them with their roots kept on the scalp, and one property
//! edit applied to each. Like edits.h, each function leaves its input untouched and throws
//! InvalidInput, naming the tuft, when the edit cannot be made; the result is not validated.

#include "tuft/edits.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/types.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace tuft {

//! A transform of control points about the head's centre H, in this order: scaled by `scale`
//! about H, turned by `turnDegrees` about the axis through H along `axis` (right-handed:
//! counter-clockwise seen from the axis' tip; the vertical Z axis by default, the way Duplicate
//! turns), then moved by `offset` (world units).
struct SelectionTransform {
  Vec3 offset{0.0};         //!< translation, world units
  double turnDegrees = 0.0; //!< rotation about the axis through H
  Vec3 axis{0.0, 0.0, 1.0}; //!< rotation axis (any length > 0)
  double scale = 1.0;       //!< uniform scale about H, > 0
  //! Whether it changes nothing (zero offset and turn, scale 1).
  bool isIdentity() const;
};

//! The point `p` under `transform` about `center` (no scalp snapping). The transform is not
//! checked here (transformTufts does): a turn about a zero axis gives NaN.
Vec3 transformPoint(const SelectionTransform& transform, const Vec3& center, const Vec3& p);

//! Every control point of the user tufts `ids` transformed about H (transformPoint), then each
//! tuft moved rigidly so that its root lies on the scalp (snapRootToScalp). A scale about H
//! followed by the snap scales each tuft about its own root; a turn about H slides the roots
//! round the head. Duplicated ids count once; other tufts, their twins included, are untouched
//! (symmetry is the editor's: propagateToTwin). InvalidInput for an unknown tuft, an empty
//! list, a scale that is not finite and above 0, a zero axis with a turn, or any non-finite
//! value.
Project transformTufts(const Project& project, const std::vector<std::int32_t>& ids,
                       const SelectionTransform& transform, const HeadSurface& head);

//! editTuft of each of the user tufts `ids` with the same `edit` (which must not change the
//! id), in project order; duplicated ids count once. InvalidInput for an unknown tuft or an
//! empty list.
Project editTufts(const Project& project, const std::vector<std::int32_t>& ids,
                  const std::function<void(Tuft&)>& edit);

//! deleteTuft of each of the user tufts `ids` (with the fills that start or end at any:
//! removedFills, in project order). InvalidInput for an unknown tuft or an empty list.
EditResult deleteTufts(const Project& project, const std::vector<std::int32_t>& ids);

} // namespace tuft
