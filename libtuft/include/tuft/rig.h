#pragma once
//! \file rig.h
//! A joint chain per tuft and skin weights for its vertices (docs/rig.md): what makes the
//! exported hair movable by an engine's skeleton and by spring bones (spring.h).
//!
//! Each tuft gets a chain along its centre line: joint 0 at the root S_1, the later ones at
//! equal arc-length steps up to the tip, and one more past the tip (by the last step, along
//! the tip's tangent) so that the last segment has a tail that swings. Vertices are weighted
//! from their arc position along the centre line: a smooth blend of the two joints around it.

#include "tuft/hairstyle.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/rig_settings.h"
#include "tuft/types.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace tuft {

//! One joint of a chain, in the modelling frame (Z up, project units).
struct RigJoint {
  Vec3 position{0.0}; //!< rest position
  double arc = 0;     //!< arc length from S_1 along the centre line (past the tip: beyond it)
  double radius = 0;  //!< the tube's radius at that arc position (0 past the tip)
};

//! The chain of one tuft: `joints.size() - 1` joints from S_1 to the tip, then the one past it.
struct TuftRig {
  std::int32_t tuftId = 0;      //!< the tuft
  std::vector<RigJoint> joints; //!< root first
  double length = 0;            //!< centre-line length from S_1 to the tip
  double buried = 0;            //!< centre-line length from P_0 to S_1 (mesh arcFraction 0 is P_0)
};

//! The joints of a tuft from root to tip (the extra tail joint not counted) for a centre
//! line of `length`: the tuft's own setting, else its fill's, else the hairstyle's, else one
//! per kDefaultJointSpacing; clamped to kMinRigJoints..kMaxRigJoints.
int rigJointCount(double length, const RigSettings& resolved);

//! The settings in force for a tuft: those of the first of `tuft`, `fill`, `hairstyle` that
//! sets either field (joints and jointSpacing are one choice: a tuft's jointSpacing replaces
//! its fill's joints); none set: one joint per kDefaultJointSpacing.
RigSettings resolveRigSettings(const std::optional<RigSettings>& tuft,
                               const std::optional<RigSettings>& fill,
                               const std::optional<RigSettings>& hairstyle);

//! The chain of one tuft as it is swept (same stroke, P_0 and sampling as sweepTuft):
//! `jointCount` (2..kMaxRigJoints) joints on the stroke's centre line, then the tail. A
//! style's curl moves the rings off that line; the joints stay on it (docs/rig.md). Throws
//! InvalidInput ("tuft <id>: ...") for a stroke sweepTuft refuses or a count outside 2..64.
TuftRig buildTuftRig(const TuftGeometry& tuft, const Vec3& headCenter, double f, int jointCount);

//! The chains of every tuft of a hairstyle, in hairstyle order (generated tufts included),
//! each with the settings resolved from the tuft, its fill (Tuft::fill: the fill that made
//! it, or that a baked tuft came from while it exists) and the project. `headCenter` is H of
//! the loaded head, the one the hair is swept with.
std::vector<TuftRig> buildRigs(const Project& project, const Hairstyle& hairstyle,
                               const Vec3& headCenter);

//! buildRigs with H = project.head.center, or the origin (the bundled mannequin's H) when it
//! is unset: right for the bundled head untransformed; a caller that loaded the head passes
//! its H to the overload above.
std::vector<TuftRig> buildRigs(const Project& project, const Hairstyle& hairstyle);

//! Up to four influences of one vertex: joint indices into its tuft's chain and weights
//! summing to 1 (unused slots: joint 0, weight 0).
struct VertexWeights {
  std::array<std::uint16_t, 4> joints{0, 0, 0, 0};
  std::array<float, 4> weights{0, 0, 0, 0};
};

//! Weights for every vertex of `mesh` (in its order) from its arc position along the tuft
//! whose range it is in: between joints i and i+1, smoothstep of its position between them;
//! at a joint's arc position, that joint alone; before S_1 (the buried part), joint 0; past
//! the tip, the tip joint. `rigs` are in the order of mesh.tufts.
std::vector<VertexWeights> skinWeights(const HairMesh& mesh, const std::vector<TuftRig>& rigs);

} // namespace tuft
