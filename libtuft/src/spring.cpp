//! \file spring.cpp
//! The VRMC_springBone 1.0 simulation of the hair chains (spring.h; docs/rig.md, "Spring
//! bones"), step for step as @pixiv/three-vrm-springbone (VRMSpringBoneJoint.update,
//! VRMSpringBoneManager.update, VRMSpringBoneColliderShapeSphere/Capsule.calculateCollision)
//! computes it, so that an engine reading the exported .glb and this code agree to rounding.
//!
//! The engine's world is glTF's (metres, Y up); ours is the modelling frame in metres (project
//! units times metresPerUnit). The two differ by a rotation, and every step below commutes
//! with rotations (the one exception, the shortest turn between opposite directions, is a set
//! of measure zero), so the positions agree once mapped by that rotation.
//!
//! Each bone k of a chain is the pair (joint k, joint k + 1): the VRM spring's joint k holds
//! the settings and the hitRadius, joint k + 1 is its tail ("child"). The last joint of a
//! chain is a tail only. Every joint's rest rotation is the identity (docs/rig.md, "Joints"),
//! so a joint's initial local matrix is a translation and its initial local rotation the
//! identity.

#include "tuft/spring.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace tuft {

SpringSettings resolveSpringSettings(const SpringSettings& base,
                                     const std::optional<SpringOverrides>& fill,
                                     const std::optional<SpringOverrides>& tuft) {
  SpringSettings s = base;
  for (const std::optional<SpringOverrides>* o : {&fill, &tuft}) {
    if (!o->has_value()) continue;
    const SpringOverrides& v = **o;
    if (v.stiffness) s.stiffness = *v.stiffness;
    if (v.gravityPower) s.gravityPower = *v.gravityPower;
    if (v.gravityDir) s.gravityDir = *v.gravityDir;
    if (v.dragForce) s.dragForce = *v.dragForce;
    if (v.hitRadiusScale) s.hitRadiusScale = *v.hitRadiusScale;
  }
  return s;
}

namespace {

//! three.js Vector3.normalize(): divides by the length, or by 1 for the zero vector (which
//! stays zero) instead of making NaNs.
Vec3 normalizeOrZero(const Vec3& v) {
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return v / (length == 0 ? 1.0 : length);
}

//! three.js Quaternion.setFromUnitVectors(from, to) followed by its normalize(), as a
//! rotation matrix: the shortest turn taking the unit vector `from` to the unit vector `to`.
//! Opposite vectors get three.js's choice of axis (a half turn about an axis perpendicular to
//! `from`). Equal vectors give exactly the identity.
glm::dmat3 shortestTurn(const Vec3& from, const Vec3& to) {
  double x, y, z;
  double w = glm::dot(from, to) + 1;
  if (w < std::numeric_limits<double>::epsilon()) {
    w = 0;
    if (std::abs(from.x) > std::abs(from.z)) {
      x = -from.y;
      y = from.x;
      z = 0;
    } else {
      x = 0;
      y = -from.z;
      z = from.y;
    }
  } else {
    x = from.y * to.z - from.z * to.y;
    y = from.z * to.x - from.x * to.z;
    z = from.x * to.y - from.y * to.x;
  }
  double l = std::sqrt(x * x + y * y + z * z + w * w);
  if (l == 0) {
    x = y = z = 0;
    w = 1;
  } else {
    l = 1 / l;
    x *= l;
    y *= l;
    z *= l;
    w *= l;
  }
  // Matrix4.compose's rotation part (column-major, as glm).
  const double x2 = x + x, y2 = y + y, z2 = z + z;
  const double xx = x * x2, xy = x * y2, xz = x * z2;
  const double yy = y * y2, yz = y * z2, zz = z * z2;
  const double wx = w * x2, wy = w * y2, wz = w * z2;
  glm::dmat3 m;
  m[0] = Vec3(1 - (yy + zz), xy + wz, xz - wy);
  m[1] = Vec3(xy - wz, 1 - (xx + zz), yz + wx);
  m[2] = Vec3(xz + wy, yz - wx, 1 - (xx + yy));
  return m;
}

Vec3 transformPoint(const glm::dmat4& m, const Vec3& p) {
  return Vec3(m[0]) * p.x + Vec3(m[1]) * p.y + Vec3(m[2]) * p.z + Vec3(m[3]);
}

//! The head pose in metres: the same rotation, the translation scaled.
glm::dmat4 poseInMetres(const glm::dmat4& pose, double metresPerUnit) {
  glm::dmat4 m = pose;
  m[3] = glm::dvec4(Vec3(pose[3]) * metresPerUnit, 1.0);
  return m;
}

void checkPose(const glm::dmat4& pose, const char* what) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(pose[c][r]))
        throw InvalidInput(std::string("spring simulation: ") + what + " is not finite");
}

//! A collider of the rig in metres, fixed to the head (its pose applied in step()).
struct MetreSphere {
  Vec3 center;
  double radius;
};
struct MetreCapsule {
  Vec3 a;    //!< the offset's world position
  Vec3 axis; //!< tail - offset in world space
  double radius;
};

//! VRMSpringBoneColliderShapeSphere.calculateCollision: the signed distance of the tail's
//! sphere (radius `hitRadius`) from the collider, and in `direction` the unit push-out
//! direction when it is negative.
double sphereCollision(const Vec3& center, double radius, const Vec3& tail, double hitRadius,
                       Vec3& direction) {
  direction = tail - center;
  const double length = glm::length(direction);
  const double distance = length - hitRadius - radius;
  if (distance < 0) direction *= 1 / length;
  return distance;
}

//! VRMSpringBoneColliderShapeCapsule.calculateCollision: the same from the segment a-b
//! (`axis` = b - a), the nearest point of the segment by the projection's three cases.
double capsuleCollision(const Vec3& a, const Vec3& axis, double radius, const Vec3& tail,
                        double hitRadius, Vec3& direction) {
  const double lengthSqCapsule = glm::dot(axis, axis);
  direction = tail - a;
  const double dot = glm::dot(axis, direction);
  if (dot <= 0) {
    // nearest to a
  } else if (lengthSqCapsule <= dot) {
    direction -= axis;
  } else {
    direction -= axis * (dot / lengthSqCapsule);
  }
  const double length = glm::length(direction);
  const double distance = length - hitRadius - radius;
  if (distance < 0) direction *= 1 / length;
  return distance;
}

} // namespace

SpringSimulation::SpringSimulation(SpringRig rig) : rig_(std::move(rig)) {
  if (!(rig_.metresPerUnit > 0) || !std::isfinite(rig_.metresPerUnit))
    throw InvalidInput("spring simulation: metresPerUnit must be positive and finite");
  for (std::size_t c = 0; c < rig_.chains.size(); ++c) {
    const SpringChain& chain = rig_.chains[c];
    const std::string name = "spring simulation: chain " + std::to_string(c) + " (tuft " +
                             std::to_string(chain.tuftId) + ")";
    if (chain.rest.size() < 2) throw InvalidInput(name + ": fewer than 2 joints");
    if (chain.hitRadius.size() != chain.rest.size())
      throw InvalidInput(name + ": " + std::to_string(chain.hitRadius.size()) + " hit radii for " +
                         std::to_string(chain.rest.size()) + " joints");
    for (std::size_t k = 0; k < chain.rest.size(); ++k) {
      const Vec3& p = chain.rest[k];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InvalidInput(name + ": joint " + std::to_string(k) + " is not finite");
      if (!(chain.hitRadius[k] >= 0) || !std::isfinite(chain.hitRadius[k]))
        throw InvalidInput(name + ": hit radius " + std::to_string(k) + " must be finite and >= 0");
      if (k > 0 && p == chain.rest[k - 1])
        throw InvalidInput(name + ": joints " + std::to_string(k - 1) + " and " +
                           std::to_string(k) + " coincide");
    }
    const SpringSettings& s = chain.settings;
    const double g = glm::length(s.gravityDir);
    if (!std::isfinite(s.stiffness) || !std::isfinite(s.gravityPower) ||
        !std::isfinite(s.dragForce) || !std::isfinite(g))
      throw InvalidInput(name + ": a spring setting is not finite");
  }
  reset();
}

void SpringSimulation::reset(const glm::dmat4& headPose) {
  checkPose(headPose, "the head pose");
  headPose_ = headPose;
  const double mpu = rig_.metresPerUnit;
  const glm::dmat4 pose = poseInMetres(headPose, mpu);
  joints_.assign(rig_.chains.size(), {});
  positions_.assign(rig_.chains.size(), {});
  currentTails_.assign(rig_.chains.size(), {});
  previousTails_.assign(rig_.chains.size(), {});
  for (std::size_t c = 0; c < rig_.chains.size(); ++c) {
    const std::vector<Vec3>& rest = rig_.chains[c].rest;
    for (const Vec3& r : rest) {
      joints_[c].push_back(transformPoint(headPose, r));
      positions_[c].push_back(transformPoint(pose, r * mpu));
    }
    // VRMSpringBoneJoint.setInitState / reset: the tail where the rest pose puts the child,
    // and the previous tail the same (no velocity at the first step).
    currentTails_[c].assign(positions_[c].begin() + 1, positions_[c].end());
    previousTails_[c] = currentTails_[c];
  }
}

void SpringSimulation::step(const glm::dmat4& headPose, double dt) {
  checkPose(headPose, "the head pose");
  if (!(dt > 0) || !std::isfinite(dt))
    throw InvalidInput("spring simulation: the time step must be positive and finite, not " +
                       std::to_string(dt));
  headPose_ = headPose;
  const double mpu = rig_.metresPerUnit;
  const glm::dmat4 pose = poseInMetres(headPose, mpu);
  const glm::dmat3 headRotation(pose);

  // Colliders move with the head (their node is the `head` joint): updateColliderMatrix, the
  // shape's offset and tail through the collider's world matrix, radii unscaled.
  std::vector<MetreSphere> spheres;
  for (const SphereCollider& s : rig_.colliders.spheres)
    spheres.push_back({transformPoint(pose, s.center * mpu), s.radius * mpu});
  std::vector<MetreCapsule> capsules;
  for (const CapsuleCollider& s : rig_.colliders.capsules) {
    const Vec3 a = transformPoint(pose, s.a * mpu);
    capsules.push_back({a, headRotation * (s.b * mpu - s.a * mpu), s.radius * mpu});
  }

  for (std::size_t c = 0; c < rig_.chains.size(); ++c) {
    const SpringChain& chain = rig_.chains[c];
    const SpringSettings& settings = chain.settings;
    const std::vector<Vec3>& rest = chain.rest;
    std::vector<Vec3>& position = positions_[c];
    std::vector<Vec3>& current = currentTails_[c];
    std::vector<Vec3>& previous = previousTails_[c];
    const std::size_t bones = rest.size() - 1;

    // VRMSpringBoneManager.update: joints root to tail, each after its parent, each bone's
    // world matrix made from its parent's current one. The root joint's parent is the head.
    glm::dmat3 parentRotation = headRotation;
    Vec3 bonePosition = transformPoint(pose, rest[0] * mpu);
    for (std::size_t k = 0; k < bones; ++k) {
      // Local translation of the child (initialLocalChildPosition) and the bone axis.
      const Vec3 childLocal = rest[k + 1] * mpu - rest[k] * mpu;
      const Vec3 boneAxis = normalizeOrZero(childLocal);

      // _calcWorldSpaceBoneLength: from the bone's current world position to its child's
      // world position as the engine holds it at this moment, which is where the previous
      // step left the child (the child's world matrix is recomputed only at its own turn,
      // after this one). Equal to the rest length while the parent does not move.
      const double boneLength = glm::length(bonePosition - position[k + 1]);

      // VRMC_springBone 1.0, "stiffness": the rest direction of the bone in world space
      // (boneAxis through the initial local matrix, then the parent's world matrix;
      // transformDirection normalises).
      const Vec3 worldBoneAxis = normalizeOrZero(parentRotation * boneAxis);

      // VRMC_springBone 1.0, "verlet integration": inertia (currentTail - prevTail) times
      // (1 - dragForce), plus stiffness * dt along the rest direction, plus the external
      // force gravityPower * dt along gravityDir. (No center node: world space throughout.)
      Vec3 nextTail = current[k] + (current[k] - previous[k]) * (1 - settings.dragForce);
      nextTail += worldBoneAxis * (settings.stiffness * dt);
      nextTail += settings.gravityDir * (settings.gravityPower * dt);

      // "normalize bone length": the tail back onto the sphere of the bone's length.
      nextTail = normalizeOrZero(nextTail - bonePosition) * boneLength + bonePosition;

      // "collision": every collider of the spring's collider groups in order (the spheres,
      // then the capsules); a tail within hitRadius of a collider is pushed out along the
      // collider's normal and put back at the bone's length (VRMSpringBoneJoint._collision).
      const double hitRadius = chain.hitRadius[k] * mpu;
      auto pushOut = [&](double distance, const Vec3& direction) {
        if (distance < 0) {
          nextTail += direction * -distance;
          const Vec3 offset = nextTail - bonePosition;
          nextTail = offset * (boneLength / glm::length(offset)) + bonePosition;
        }
      };
      Vec3 direction;
      for (const MetreSphere& s : spheres)
        pushOut(sphereCollision(s.center, s.radius, nextTail, hitRadius, direction), direction);
      for (const MetreCapsule& s : capsules)
        pushOut(capsuleCollision(s.a, s.axis, s.radius, nextTail, hitRadius, direction), direction);

      // "update the state": the previous tail becomes the current, the current the new.
      previous[k] = current[k];
      current[k] = nextTail;

      // "apply rotation": the bone turns by the shortest rotation from its rest axis to the
      // new tail's direction, seen from its initial world matrix (parent world times the
      // initial local translation, whose inverse is the parent's rotation transposed after
      // removing the bone's position), after the initial local rotation (the identity).
      const Vec3 localTail =
          normalizeOrZero(glm::transpose(parentRotation) * (nextTail - bonePosition));
      const glm::dmat3 boneRotation = parentRotation * shortestTurn(boneAxis, localTail);

      // The child's world position from the bone's new world matrix.
      position[k] = bonePosition;
      bonePosition = bonePosition + boneRotation * childLocal;
      parentRotation = boneRotation;
    }
    // The last joint (a tail only) follows its parent bone.
    position[bones] = bonePosition;

    for (std::size_t k = 0; k < position.size(); ++k) joints_[c][k] = position[k] / mpu;
  }
}

std::vector<std::vector<glm::dmat4>> jointTransforms(const SpringRig& rig,
                                                     const std::vector<std::vector<Vec3>>& joints,
                                                     const glm::dmat4& headPose) {
  if (joints.size() != rig.chains.size())
    throw InvalidInput("joint transforms: " + std::to_string(joints.size()) +
                       " chains of joints for a rig of " + std::to_string(rig.chains.size()));
  const glm::dmat3 headRotation(headPose);
  std::vector<std::vector<glm::dmat4>> out(rig.chains.size());
  for (std::size_t c = 0; c < rig.chains.size(); ++c) {
    const std::vector<Vec3>& rest = rig.chains[c].rest;
    const std::vector<Vec3>& posed = joints[c];
    if (posed.size() != rest.size())
      throw InvalidInput("joint transforms: chain " + std::to_string(c) + " has " +
                         std::to_string(posed.size()) + " joints, its rest " +
                         std::to_string(rest.size()));
    // The rotations as step() makes them (the rotation of a bone depends only on the
    // direction of its child, which is what the positions keep): the parent's, then the
    // shortest turn from the rest axis to the simulated direction in the parent's frame. The
    // tail joint has its parent's rotation (its local rotation is the identity).
    glm::dmat3 rotation = headRotation;
    auto transform = [](const glm::dmat3& r, const Vec3& at, const Vec3& restAt) {
      glm::dmat4 m(r);
      m[3] = glm::dvec4(at - r * restAt, 1.0);
      return m;
    };
    for (std::size_t k = 0; k + 1 < rest.size(); ++k) {
      const Vec3 axis = normalizeOrZero(rest[k + 1] - rest[k]);
      const Vec3 local = normalizeOrZero(glm::transpose(rotation) * (posed[k + 1] - posed[k]));
      rotation = rotation * shortestTurn(axis, local);
      out[c].push_back(transform(rotation, posed[k], rest[k]));
    }
    out[c].push_back(transform(rotation, posed.back(), rest.back()));
  }
  return out;
}

void poseMesh(const HairMesh& rest, const std::vector<VertexWeights>& weights,
              const std::vector<std::vector<glm::dmat4>>& transforms, HairMesh& posed) {
  const std::size_t n = rest.vertexCount();
  if (weights.size() != n)
    throw InvalidInput("pose mesh: " + std::to_string(weights.size()) + " weights for " +
                       std::to_string(n) + " vertices");
  if (transforms.size() != rest.tufts.size())
    throw InvalidInput("pose mesh: " + std::to_string(transforms.size()) +
                       " chains of transforms for " + std::to_string(rest.tufts.size()) + " tufts");
  if (rest.normals.size() != n)
    throw InvalidInput("pose mesh: the mesh has " + std::to_string(rest.normals.size()) +
                       " normals for " + std::to_string(n) + " vertices");
  if (&posed != &rest) posed = rest;
  for (std::size_t t = 0; t < rest.tufts.size(); ++t) {
    const TuftRange& range = rest.tufts[t];
    const std::vector<glm::dmat4>& chain = transforms[t];
    if (std::size_t(range.firstVertex) + range.vertexCount > n)
      throw InvalidInput("pose mesh: tuft " + std::to_string(range.tuftId) +
                         "'s vertices lie outside the mesh");
    for (std::uint32_t i = range.firstVertex; i < range.firstVertex + range.vertexCount; ++i) {
      const VertexWeights& w = weights[i];
      const Vec3 v(rest.positions[i]);
      const Vec3 nrm(rest.normals[i]);
      // Linear blend skinning written as the rest value plus the weighted displacements, so
      // that identity transforms (displacement exactly 0) give the rest value to the bit.
      Vec3 dv(0.0), dn(0.0);
      for (int s = 0; s < 4; ++s) {
        if (w.weights[s] == 0) continue;
        if (w.joints[s] >= chain.size())
          throw InvalidInput("pose mesh: vertex " + std::to_string(i) + " names joint " +
                             std::to_string(w.joints[s]) + " of a chain of " +
                             std::to_string(chain.size()));
        const glm::dmat4& m = chain[w.joints[s]];
        const double ws = w.weights[s];
        dv += ws * (transformPoint(m, v) - v);
        dn += ws * (glm::dmat3(m) * nrm - nrm);
      }
      if (dv != Vec3(0.0)) posed.positions[i] = glm::vec3(v + dv);
      if (dn != Vec3(0.0)) {
        const Vec3 blended = nrm + dn;
        const double length = glm::length(blended);
        if (length > 0) posed.normals[i] = glm::vec3(blended / length);
      }
    }
  }
}

glm::dmat4 headPoseAt(const HeadRock& rock, double t) {
  const double pi = 3.14159265358979323846;
  const double angle = rock.amplitudeDegrees * (pi / 180) * std::sin(2 * pi * t / rock.period);
  const Vec3 a = normalizeOrZero(rock.axis);
  const double c = std::cos(angle), s = std::sin(angle), C = 1 - c;
  // Rodrigues' rotation about `a` (column-major), about the pivot.
  glm::dmat3 r;
  r[0] = Vec3(c + a.x * a.x * C, a.y * a.x * C + a.z * s, a.z * a.x * C - a.y * s);
  r[1] = Vec3(a.x * a.y * C - a.z * s, c + a.y * a.y * C, a.z * a.y * C + a.x * s);
  r[2] = Vec3(a.x * a.z * C + a.y * s, a.y * a.z * C - a.x * s, c + a.z * a.z * C);
  glm::dmat4 m(r);
  m[3] = glm::dvec4(rock.pivot - r * rock.pivot, 1.0);
  return m;
}

} // namespace tuft
