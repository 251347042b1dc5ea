#pragma once
//! \file scene_rig.h
//! The joint chains, skin weights and spring bones written with the hair into the scene
//! formats (scene_export.h; docs/rig.md, "Export"): glTF and FBX get one skin per tuft over
//! its chain, every chain hanging from one `head` joint; glTF can also carry the spring-bone
//! parameters as the VRMC_springBone 1.0 extension.

#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/rig.h"
#include "tuft/spring.h"
#include "tuft/types.h"

#include <optional>
#include <vector>

namespace tuft::vtk {

struct Scene;

//! What a scene file needs to write a rig, all in the modelling frame (Z up, project units).
struct SceneRig {
  std::vector<tuft::TuftRig> chains;          //!< one per tuft of the mesh, found by tuftId
  std::vector<tuft::VertexWeights> weights;   //!< per mesh vertex, into its tuft's chain
  tuft::Vec3 headJoint{0.0};                  //!< the `head` joint H, parent of every chain
  std::optional<tuft::SpringRig> springBones; //!< .gltf/.glb only: VRMC_springBone 1.0
};

//! The rig of a swept scene: tuft::buildRigs (with the loaded head's H) and tuft::skinWeights over
//! scene.mesh, the `head` joint at the head's centre H, and with `springBones` also
//! tuft::buildSpringRig (whose chains must be those of buildRigs). Throws InvalidInput when the
//! chains do not match the mesh's tufts.
SceneRig buildSceneRig(const Scene& scene, bool springBones);

//! buildSceneRig of a hairstyle held outside a Scene (the modeler's document): `mesh` is
//! `hairstyle` swept, `head` the loaded head (its H the head joint) and `surface` its ray
//! queries, needed for `springBones` only. The same rig as buildSceneRig of a Scene holding
//! the same values.
SceneRig buildSceneRig(const tuft::Project& project, const tuft::Hairstyle& hairstyle,
                       const tuft::HairMesh& mesh, const tuft::HeadMesh& head,
                       const tuft::HeadSurface* surface, bool springBones);

} // namespace tuft::vtk
