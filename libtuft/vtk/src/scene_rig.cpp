#include "tuft/vtk/scene_rig.h"

#include "tuft/error.h"
#include "tuft/vtk/scene.h"

#include <unordered_map>

namespace tuft::vtk {

SceneRig buildSceneRig(const Scene& scene, bool springBones) {
  return buildSceneRig(scene.project, scene.hairstyle, scene.mesh, scene.head, scene.surface.get(),
                       springBones);
}

SceneRig buildSceneRig(const tuft::Project& project, const tuft::Hairstyle& hairstyle,
                       const tuft::HairMesh& mesh, const tuft::HeadMesh& head,
                       const tuft::HeadSurface* surface, bool springBones) {
  SceneRig rig;
  rig.chains = tuft::buildRigs(project, hairstyle, head.center);
  if (rig.chains.size() != mesh.tufts.size()) {
    throw InvalidInput("the rig has " + std::to_string(rig.chains.size()) + " chains for " +
                       std::to_string(mesh.tufts.size()) + " tufts");
  }
  rig.weights = tuft::skinWeights(mesh, rig.chains);
  rig.headJoint = head.center;
  if (springBones) {
    if (!surface) throw InvalidInput("spring bones need the head's surface");
    rig.springBones = tuft::buildSpringRig(project, hairstyle, *surface);
    // The springs move the chains the skins are made of (docs/rig.md): the same joints.
    std::unordered_map<std::int32_t, const TuftRig*> byId;
    for (const TuftRig& chain : rig.chains) byId.emplace(chain.tuftId, &chain);
    for (const SpringChain& spring : rig.springBones->chains) {
      const auto found = byId.find(spring.tuftId);
      if (found == byId.end() || found->second->joints.size() != spring.rest.size()) {
        throw InvalidInput("the spring chain of tuft " + std::to_string(spring.tuftId) +
                           " has other joints than its rig");
      }
    }
    rig.headJoint = rig.springBones->headJoint;
  }
  return rig;
}

} // namespace tuft::vtk
