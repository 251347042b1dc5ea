#pragma once
//! \file swing.h
//! The hair swung by its spring bones (tuft/spring.h) for the command line: `tuft swing`
//! prints the joints of the simulation, `tuft render --swing-time` draws a moment of it.
//! The motion is the head rocking (tuft::HeadRock) about the modelling frame's Z axis through
//! the `head` joint, as the oracle test swings an exported .glb in three-vrm (docs/rig.md).

#include "tuft/mesh.h"
#include "tuft/vtk/scene.h"

#include <array>

namespace tuft::cli {

//! The fixed time step of the simulation: VRMC_springBone engines step once per frame, at 60
//! frames a second.
constexpr double kSwingTimeStep = 1.0 / 60.0;

//! `scene` (swept) posed at time `t` (seconds, >= 0) of the default HeadRock, the simulation
//! run from rest in steps of kSwingTimeStep up to the step nearest `t`: `hair` the skinned
//! hair, `head` the head turned with the rock. `restBounds` gets the bounds of the rest
//! head and hair (x min, x max, y min, ...), so that every moment is framed alike.
void poseSwing(const vtk::Scene& scene, double t, HairMesh& hair, HeadMesh& head,
               std::array<double, 6>& restBounds);

} // namespace tuft::cli
