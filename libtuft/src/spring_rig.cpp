//! \file spring_rig.cpp
//! A project's spring rig (spring.h, buildSpringRig): its chains from rig.h with the spring
//! settings resolved per tuft, and the head's colliders.

#include "tuft/spring.h"

namespace tuft {

SpringRig buildSpringRig(const Project& project, const Hairstyle& hairstyle,
                         const HeadSurface& head) {
  SpringRig rig;
  rig.headJoint = head.center();
  rig.colliders = fitHeadColliders(head);
  const SpringSettings base = project.settings.spring.value_or(SpringSettings{});
  const std::vector<TuftRig> rigs = buildRigs(project, hairstyle, head.center());
  for (std::size_t i = 0; i < rigs.size() && i < hairstyle.tufts.size(); ++i) {
    const Tuft& tuft = hairstyle.tufts[i];
    // The fill as buildRigs takes it (rig.h): the one Tuft::fill names, while it exists.
    const Fill* fill = tuft.fill ? project.findFill(*tuft.fill) : nullptr;
    SpringChain chain;
    chain.tuftId = rigs[i].tuftId;
    chain.settings = resolveSpringSettings(base, fill ? fill->spring : std::nullopt, tuft.spring);
    for (const RigJoint& joint : rigs[i].joints) {
      chain.rest.push_back(joint.position);
      // VRMC_springBone's hitRadius of a joint: the tube's radius there, scaled (docs/rig.md).
      chain.hitRadius.push_back(chain.settings.hitRadiusScale * joint.radius);
    }
    rig.chains.push_back(std::move(chain));
  }
  return rig;
}

} // namespace tuft
