#pragma once
//! \file rig_settings.h
//! The project file's rig and spring-bone settings (docs/project-format.md, "rig" and
//! "spring"): plain values, kept apart from rig.h and spring.h so that project.h can hold them.

#include "tuft/types.h"

#include <optional>

namespace tuft {

constexpr int kMinRigJoints = 3;             //!< fewest joints on a tuft's line (root to tip)
constexpr int kMaxRigJoints = 64;            //!< most joints on a tuft's line
constexpr double kDefaultJointSpacing = 3.0; //!< world units (cm) per joint when not given

//! How many joints a tuft's chain has (docs/project-format.md, "rig").
//! In the file: settings.rig = {"joints": N} or {"jointSpacing": L}, per tuft and per fill
//! the same object overriding the hairstyle's (a fill's applies to the tufts it makes).
struct RigSettings {
  std::optional<int> joints;          //!< joints from root to tip, kMinRigJoints..kMaxRigJoints
  std::optional<double> jointSpacing; //!< else one joint per this length (world units), > 0
  bool operator==(const RigSettings& o) const {
    return joints == o.joints && jointSpacing == o.jointSpacing;
  }
};

//! The VRMC_springBone joint parameters of a chain. In the file: settings.spring (the
//! hairstyle's), and per tuft and per fill a "spring" object whose keys override it.
struct SpringSettings {
  double stiffness = 1.0;      //!< VRM stiffness: pull back to the rest direction, 0..4
  double gravityPower = 0.2;   //!< VRM gravityPower (metres per second squared scale), 0..2
  Vec3 gravityDir{0, 0, -1};   //!< unit, modelling frame (exported Y up: (0, -1, 0))
  double dragForce = 0.4;      //!< VRM dragForce, 0..1
  double hitRadiusScale = 1.0; //!< a joint's hitRadius = this times the tube radius there, 0..4
  bool operator==(const SpringSettings& o) const {
    return stiffness == o.stiffness && gravityPower == o.gravityPower &&
           gravityDir == o.gravityDir && dragForce == o.dragForce &&
           hitRadiusScale == o.hitRadiusScale;
  }
};

//! Per-tuft or per-fill overrides: each set field replaces the hairstyle's.
struct SpringOverrides {
  std::optional<double> stiffness;
  std::optional<double> gravityPower;
  std::optional<Vec3> gravityDir;
  std::optional<double> dragForce;
  std::optional<double> hitRadiusScale;
  bool operator==(const SpringOverrides& o) const {
    return stiffness == o.stiffness && gravityPower == o.gravityPower &&
           gravityDir == o.gravityDir && dragForce == o.dragForce &&
           hitRadiusScale == o.hitRadiusScale;
  }
};

} // namespace tuft
