#pragma once
//! \file spring.h
//! Spring-bone physics of the hair chains (rig.h): the algorithm of the VRMC_springBone 1.0
//! extension (verlet integration of each joint's tail, stiffness back to the rest direction,
//! gravity, drag, sphere and capsule colliders, the bone length kept), deterministic for a
//! fixed time step, so that the modeler's Swing preview, the tests and an engine reading the
//! exported .glb move the same way (docs/rig.md, "Spring bones").
//!
//! Units: the project's positions are centimetres, Z up (the modelling frame); VRM's
//! parameters are for metres. The simulation works in metres internally (positions times
//! SpringRig::metresPerUnit) so that the same stiffness, gravity and drag values behave here
//! as in an engine. Gravity's direction is given in the modelling frame.

#include "tuft/head.h"
#include "tuft/rig.h"
#include "tuft/rig_settings.h"
#include "tuft/types.h"

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tuft {

//! `base` with the fields of `fill`, then of `tuft`, that are set.
SpringSettings resolveSpringSettings(const SpringSettings& base,
                                     const std::optional<SpringOverrides>& fill,
                                     const std::optional<SpringOverrides>& tuft);

//! A sphere collider (modelling frame, project units), fixed to the head.
struct SphereCollider {
  Vec3 center{0.0};
  double radius = 0;
};
//! A capsule collider: the points within `radius` of the segment a-b.
struct CapsuleCollider {
  Vec3 a{0.0};
  Vec3 b{0.0};
  double radius = 0;
};
//! The colliders of a head.
struct HeadColliders {
  std::vector<SphereCollider> spheres;
  std::vector<CapsuleCollider> capsules;
};

//! One sphere fitted to the cranium (centred at the fitted cranium centre, its radius the
//! distance to the scalp below which fewer than a small fraction of the upper half's vertices
//! lie, so the sphere stays inside the scalp) and one capsule for the neck (down the neck's
//! axis from below the cranium to the mesh's bottom, radius fitted to the neck's vertices).
HeadColliders fitHeadColliders(const HeadSurface& head);

//! One tuft's chain as the simulation sees it.
struct SpringChain {
  std::int32_t tuftId = 0;
  std::vector<Vec3> rest;        //!< joint rest positions (rig.h), root first, tail last
  std::vector<double> hitRadius; //!< per joint, project units
  SpringSettings settings;       //!< resolved
};

//! Everything the simulation needs, all in the head's rest frame.
struct SpringRig {
  std::vector<SpringChain> chains;
  HeadColliders colliders;
  Vec3 headJoint{0.0};         //!< the `head` joint every chain hangs from (H)
  double metresPerUnit = 0.01; //!< project units to metres
};

//! The rig of a project: its chains (buildRigs, settings resolved per tuft) and the head's
//! colliders (fitHeadColliders).
SpringRig buildSpringRig(const Project& project, const Hairstyle& hairstyle,
                         const HeadSurface& head);

//! The VRMC_springBone simulation of a SpringRig. The root joint of each chain moves rigidly
//! with the head; every later joint is simulated. Colliders move with the head.
class SpringSimulation {
public:
  explicit SpringSimulation(SpringRig rig);

  //! Back to rest with the head at `headPose`, velocities zero.
  void reset(const glm::dmat4& headPose = glm::dmat4(1.0));
  //! Advances by `dt` seconds (> 0) with the head at `headPose`: a rigid transform of the
  //! modelling frame (project units) applied to the rest rig.
  void step(const glm::dmat4& headPose, double dt);
  //! World joint positions (project units), one vector per chain, rest order.
  const std::vector<std::vector<Vec3>>& joints() const { return joints_; }
  const SpringRig& rig() const { return rig_; }
  //! Takes every chain's parameters (settings and hit radii) from `fresh`, the rig of the
  //! same chains built again after a parameter edit, keeping the motion (joints and previous
  //! tails): the modeler's Swing preview shows an edit at once. False, and nothing changed,
  //! when `fresh` has other chains (count, ids or rest joints).
  bool updateParameters(const SpringRig& fresh) {
    if (fresh.chains.size() != rig_.chains.size()) return false;
    for (std::size_t c = 0; c < fresh.chains.size(); ++c)
      if (fresh.chains[c].tuftId != rig_.chains[c].tuftId ||
          fresh.chains[c].rest != rig_.chains[c].rest ||
          fresh.chains[c].hitRadius.size() != rig_.chains[c].hitRadius.size())
        return false;
    for (std::size_t c = 0; c < fresh.chains.size(); ++c) {
      rig_.chains[c].settings = fresh.chains[c].settings;
      rig_.chains[c].hitRadius = fresh.chains[c].hitRadius;
    }
    return true;
  }

private:
  SpringRig rig_;
  std::vector<std::vector<Vec3>> joints_;
  std::vector<std::vector<Vec3>> positions_;    //!< joints_ in metres
  std::vector<std::vector<Vec3>> currentTails_; //!< per bone, metres (the verlet state)
  std::vector<std::vector<Vec3>> previousTails_;
  glm::dmat4 headPose_{1.0};
};

//! The skinning transform of every joint (world from rest, modelling frame) for simulated
//! `joints` (SpringSimulation::joints()) with the head at `headPose`: each joint's rotation
//! as VRMC_springBone makes it (its parent's, then the shortest turn from its rest bone
//! direction to the simulated one), about its simulated position. One vector per chain.
std::vector<std::vector<glm::dmat4>> jointTransforms(const SpringRig& rig,
                                                     const std::vector<std::vector<Vec3>>& joints,
                                                     const glm::dmat4& headPose);

//! Linear blend skinning: `posed` gets `rest`'s arrays with every position and normal moved
//! by its weighted joint transforms (`weights` from skinWeights, `transforms` from
//! jointTransforms, chains in the order of rest.tufts). With every transform the identity,
//! `posed` equals `rest` exactly.
void poseMesh(const HairMesh& rest, const std::vector<VertexWeights>& weights,
              const std::vector<std::vector<glm::dmat4>>& transforms, HairMesh& posed);

//! A head that rocks: rotation about `axis` (modelling frame, through `pivot`) by
//! amplitudeDegrees * sin(2 pi t / period). The Swing preview's and the tests' motion.
struct HeadRock {
  double amplitudeDegrees = 20;
  double period = 1.2; //!< seconds
  Vec3 axis{0, 0, 1};  //!< unit
  Vec3 pivot{0.0};     //!< e.g. the base of the neck
};
//! The head's pose at time `t` (seconds).
glm::dmat4 headPoseAt(const HeadRock& rock, double t);

} // namespace tuft
