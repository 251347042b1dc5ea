#pragma once
//! \file projection_plane.h
//! The projection plane of paper section 3.1: the control points after the root are picked
//! on a plane through the root that the user turns freely, each where the view ray through
//! the pointer meets that plane.

#include "tuft/types.h"

#include <optional>

namespace tuft {

//! Where the ray origin + t direction, t > 0, meets the plane through `planePoint` with normal
//! `planeNormal` (neither direction nor normal need be unit). nullopt when the ray runs
//! parallel to the plane (|direction . normal| < 1e-9), meets it behind its origin, or the
//! point is not finite.
std::optional<Vec3> rayOnPlane(const Vec3& origin, const Vec3& direction, const Vec3& planePoint,
                               const Vec3& planeNormal);

} // namespace tuft
