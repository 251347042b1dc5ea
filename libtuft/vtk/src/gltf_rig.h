#pragma once
//! \file gltf_rig.h
//! The skins, joints and VRMC_springBone extension of a rigged glTF (docs/rig.md, "Export"),
//! added to what Assimp wrote for the unrigged scene. Assimp's own glTF skins put a skinned
//! mesh under its transformed node (the Khronos validator's NODE_SKINNED_MESH_NON_ROOT) and
//! write one skin over every bone of the file; here each tuft gets a skin of its own chain,
//! its mesh node becomes a root node without a transform, and the vertex data Assimp wrote
//! stays as it is: the skin data goes after it in the buffer.

#include "tuft/mesh.h"
#include "tuft/vtk/scene_rig.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace tuft::vtk::detail {

//! One mesh of the scene given to Assimp, in its order: a tuft or the head.
struct ScenePart {
  int tuft = -1;                     //!< index into HairMesh::tufts; -1: the head
  std::string name;                  //!< its node's name
  std::vector<std::uint32_t> source; //!< the mesh vertex of each vertex Assimp wrote
};

//! glTF space from the modelling frame: (x, y, z) -> (x, z, -y) times `unit` (0.01 in glTF,
//! where the metre is the unit; 1 in FBX, whose unit is the centimetre).
glm::dvec3 toSceneFrame(const Vec3& p, double unit);

//! Rewrites `document` (Assimp's glTF JSON of the unrigged scene, meshes in `parts` order)
//! and appends to `buffer` (its one buffer's bytes) the rig: the nodes (the root `rootName`
//! with the `head` joint and its chains, the head's mesh under `head` when there is one, each
//! tuft's mesh node a root node with its skin), one skin per tuft with its inverse bind
//! matrices, JOINTS_0 and WEIGHTS_0 on each tuft's primitive, and with rig.springBones the
//! VRMC_springBone extension. Throws InvalidInput when the rig does not fit the mesh, Error
//! when the document is not what Assimp writes.
void addGltfRig(nlohmann::json& document, std::string& buffer, const HairMesh& mesh,
                const std::vector<ScenePart>& parts, const SceneRig& rig,
                const std::string& rootName);

//! The chains of `rig` by tuft id.
std::unordered_map<std::int32_t, const TuftRig*> chainsById(const SceneRig& rig);

//! Throws InvalidInput unless `rig` fits `mesh`: a weight per vertex, a chain of two joints
//! or more for every tuft with triangles, each weight's joints in its chain, at most 256 joints
//! a chain, spring chains (when given) of the same joints.
void validateSceneRig(const HairMesh& mesh, const SceneRig& rig);

} // namespace tuft::vtk::detail
