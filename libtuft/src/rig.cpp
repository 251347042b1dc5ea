//! \file rig.cpp
//! The joint chain of each tuft and the skin weights of its vertices (tuft/rig.h, docs/rig.md):
//! joints at equal arc-length steps along the swept centre line, the stroke of paper section 3.1
//! from S_1 to the tip, and each vertex blended between the two joints around its arc position.

#include "tuft/rig.h"

#include "tuft/error.h"
#include "tuft/profile.h"
#include "tuft/stroke.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>

namespace tuft {

namespace {

// How close (in arc fraction of the whole stroke, P_0 to the tip) a vertex's arc position must be
// to a joint's to count as at it: the mesh stores the fraction as a float, so the ring swept at S_1
// (or at the tip) holds its double fraction rounded to within 2^-25, and the joint's fraction, from
// the same stroke's arc lengths, agrees with the sampler's to about 1e-12 (docs/architecture.md,
// "The sweep", step 2). 2^-23 is a few such roundings; the blend there would give the other joint
// at most 3 (2^-23 / step)^2 of the weight.
constexpr double kAtJoint = 1.0 / (1 << 23);

// Weights are multiples of 2^-24: the smaller of the two is at most 1/2, so 1 minus it is a float
// exactly (within [1/2, 1] floats are the multiples of 2^-24) and the two sum to exactly 1 in any
// arithmetic, not only after a float addition's rounding.
constexpr double kWeightQuantum = 1.0 / (1 << 24);

std::string tuftName(std::int32_t id) {
  return "tuft " + std::to_string(id);
}

// The stroke sweepTuft sweeps (sweep.cpp): P_0, S_1..S_n, with its messages.
Stroke tuftStroke(const TuftGeometry& tuft, const Vec3& headCenter, double f) {
  try {
    return makeStroke(tuft.controlPoints, headCenter, f);
  } catch (const InvalidInput& e) {
    throw InvalidInput(tuftName(tuft.id) + ": " + e.what());
  }
}

// The centre-line length from S_1 (knot 1) to the tip.
double lengthFromRoot(const Stroke& stroke) {
  return strokeLength(stroke, stroke.knots[1], stroke.parameterEnd());
}

TuftRig chainOf(const TuftGeometry& tuft, const Stroke& stroke, int jointCount) {
  const std::string who = tuftName(tuft.id);
  if (jointCount < 2 || jointCount > kMaxRigJoints)
    throw InvalidInput(who + ": a chain has 2 to " + std::to_string(kMaxRigJoints) +
                       " joints from root to tip, not " + std::to_string(jointCount));
  TuftRig rig;
  rig.tuftId = tuft.id;
  rig.buried = strokeLength(stroke, stroke.parameterBegin(), stroke.knots[1]);
  rig.length = lengthFromRoot(stroke);
  if (!(rig.length > 0.0) || !std::isfinite(rig.length) || !std::isfinite(rig.buried))
    throw InvalidInput(who + ": the stroke has no length");
  const double total = rig.buried + rig.length;
  const double step = rig.length / (jointCount - 1);
  const std::size_t tip = static_cast<std::size_t>(jointCount - 1);
  rig.joints.resize(tip + 2);
  for (std::size_t k = 0; k <= tip; ++k) {
    RigJoint& joint = rig.joints[k];
    // The ends are the control points themselves (the curve passes through them), so that joint 0
    // is S_1 and the tip joint S_n to the bit.
    if (k == 0) {
      joint.arc = 0.0;
      joint.position = stroke.points[1];
    } else if (k == tip) {
      joint.arc = rig.length;
      joint.position = stroke.points.back();
    } else {
      joint.arc = static_cast<double>(k) * step;
      joint.position = strokePoint(stroke, parameterAtLength(stroke, rig.buried + joint.arc));
    }
    // The profile runs over the whole stroke from P_0 (paper section 3.2), as the sweep's samples
    // have it; it is 0 at the tip.
    const double s = k == tip ? 1.0 : (rig.buried + joint.arc) / total;
    joint.radius =
        0.5 *
        profileValue(tuft.profile, tuft.profileCurve, s, tuft.maxDiameter, tuft.peak).diameter;
  }
  // The tail: one more step along the tip's tangent, so that the tip joint's bone has a direction
  // and a tail a spring bone can swing (docs/rig.md, "Joints").
  RigJoint& tail = rig.joints[tip + 1];
  tail.arc = rig.length + step;
  tail.position = stroke.points.back() + step * strokeTangent(stroke, stroke.parameterEnd());
  tail.radius = 0.0;
  return rig;
}

// The first of the three that says how many joints (either key), whole: a tuft's jointSpacing
// replaces a fill's or the hairstyle's joints, the two keys being one choice.
const RigSettings* countSetting(const std::optional<RigSettings>& settings) {
  return settings && (settings->joints || settings->jointSpacing) ? &*settings : nullptr;
}

VertexWeights onlyJoint(std::size_t joint) {
  VertexWeights w;
  w.joints[0] = static_cast<std::uint16_t>(joint);
  w.weights[0] = 1.0f;
  return w;
}

double smoothstep(double u) {
  return u * u * (3.0 - 2.0 * u);
}

float quantised(double weight) {
  return static_cast<float>(std::round(weight / kWeightQuantum) * kWeightQuantum);
}

// The weights of a vertex at arc fraction s for joints at fractions f (root to tip, increasing;
// f.back() == 1): docs/rig.md, "Skin weights".
VertexWeights weightsAt(double s, const std::vector<double>& f) {
  const std::size_t tip = f.size() - 1;
  if (s <= f[0] + kAtJoint) return onlyJoint(0);     // the buried part, and S_1's ring
  if (s >= f[tip] - kAtJoint) return onlyJoint(tip); // the tip (and anything past it)
  std::size_t i = static_cast<std::size_t>(std::upper_bound(f.begin(), f.end(), s) - f.begin());
  i = std::min(std::max<std::size_t>(i, 1), tip) - 1; // f[i] <= s < f[i + 1]
  if (s - f[i] <= kAtJoint) return onlyJoint(i);
  if (f[i + 1] - s <= kAtJoint) return onlyJoint(i + 1);
  const double u = (s - f[i]) / (f[i + 1] - f[i]);
  // The smaller weight from its own side of the smoothstep (it is symmetric), rounded to the
  // quantum; the larger is 1 minus it, exactly.
  const bool nearer = u <= 0.5; // joint i weighs more
  const float small = quantised(smoothstep(nearer ? u : 1.0 - u));
  if (small == 0.0f) return onlyJoint(nearer ? i : i + 1);
  VertexWeights w;
  w.joints[0] = static_cast<std::uint16_t>(i);
  w.joints[1] = static_cast<std::uint16_t>(i + 1);
  w.weights[0] = nearer ? 1.0f - small : small;
  w.weights[1] = nearer ? small : 1.0f - small;
  return w;
}

} // namespace

int rigJointCount(double length, const RigSettings& resolved) {
  double count = 0.0;
  if (resolved.joints) {
    count = *resolved.joints;
  } else {
    const double spacing = resolved.jointSpacing ? *resolved.jointSpacing : kDefaultJointSpacing;
    if (!(spacing > 0.0) || !std::isfinite(spacing))
      throw InvalidInput("rig: jointSpacing must be positive and finite");
    count = std::round(length / spacing);
  }
  // In double until clamped: a huge length or count never reaches an int conversion.
  if (!(count >= kMinRigJoints)) return kMinRigJoints; // NaN too
  if (count > kMaxRigJoints) return kMaxRigJoints;
  return static_cast<int>(count);
}

RigSettings resolveRigSettings(const std::optional<RigSettings>& tuft,
                               const std::optional<RigSettings>& fill,
                               const std::optional<RigSettings>& hairstyle) {
  for (const std::optional<RigSettings>* level : {&tuft, &fill, &hairstyle})
    if (const RigSettings* set = countSetting(*level)) return *set;
  return RigSettings{};
}

TuftRig buildTuftRig(const TuftGeometry& tuft, const Vec3& headCenter, double f, int jointCount) {
  return chainOf(tuft, tuftStroke(tuft, headCenter, f), jointCount);
}

std::vector<TuftRig> buildRigs(const Project& project, const Hairstyle& hairstyle,
                               const Vec3& headCenter) {
  std::unordered_map<std::int32_t, const Fill*> fills;
  fills.reserve(project.fills.size());
  for (const Fill& fill : project.fills) fills.emplace(fill.id, &fill);
  std::vector<TuftRig> rigs;
  rigs.reserve(hairstyle.tufts.size());
  for (std::size_t i = 0; i < hairstyle.tufts.size(); ++i) {
    const Tuft& tuft = hairstyle.tufts[i];
    // The fill that made it: generatingFill for a generated tuft, and for a user tuft the one it
    // was baked from, while that fill is still in the project.
    const std::optional<std::int32_t> fillId =
        i < hairstyle.userTufts ? tuft.fill : hairstyle.generatingFill(i);
    const Fill* fill = nullptr;
    if (fillId) {
      const auto it = fills.find(*fillId);
      if (it != fills.end()) fill = it->second;
    }
    const RigSettings settings = resolveRigSettings(
        tuft.rig, fill ? fill->rig : std::optional<RigSettings>(), project.settings.rig);
    const TuftGeometry geometry = tuftGeometry(tuft, project.settings);
    const Stroke stroke = tuftStroke(geometry, headCenter, project.settings.f);
    const int joints = rigJointCount(lengthFromRoot(stroke), settings);
    rigs.push_back(chainOf(geometry, stroke, joints));
  }
  return rigs;
}

std::vector<TuftRig> buildRigs(const Project& project, const Hairstyle& hairstyle) {
  return buildRigs(project, hairstyle, project.head.center.value_or(Vec3(0.0)));
}

std::vector<VertexWeights> skinWeights(const HairMesh& mesh, const std::vector<TuftRig>& rigs) {
  if (rigs.size() != mesh.tufts.size())
    throw InvalidInput("skin weights: " + std::to_string(rigs.size()) + " chains for " +
                       std::to_string(mesh.tufts.size()) + " tufts");
  // A vertex of no tuft's range (there is none in a swept mesh) stays on joint 0.
  std::vector<VertexWeights> out(mesh.vertexCount(), onlyJoint(0));
  std::vector<double> fractions;
  for (std::size_t r = 0; r < rigs.size(); ++r) {
    const TuftRange& range = mesh.tufts[r];
    const TuftRig& rig = rigs[r];
    const std::string who = "skin weights: " + tuftName(range.tuftId);
    if (rig.tuftId != range.tuftId)
      throw InvalidInput(who + ": its chain is that of " + tuftName(rig.tuftId));
    if (rig.joints.size() < 3 || rig.joints.size() > kMaxRigJoints + 1u)
      throw InvalidInput(who + ": a chain has 3 to " + std::to_string(kMaxRigJoints + 1) +
                         " joints with its tail, not " + std::to_string(rig.joints.size()));
    if (std::size_t(range.firstVertex) + range.vertexCount > mesh.arcFraction.size())
      throw InvalidInput(who + ": its vertices lie outside the mesh");
    // Joint fractions of the whole stroke (the mesh's arcFraction), root to tip; the tail joint
    // gets no vertex.
    const double total = rig.buried + rig.length;
    fractions.resize(rig.joints.size() - 1);
    for (std::size_t k = 0; k < fractions.size(); ++k)
      fractions[k] = (rig.buried + rig.joints[k].arc) / total;
    fractions.back() = 1.0;
    for (std::size_t k = 1; k < fractions.size(); ++k)
      if (!(fractions[k] > fractions[k - 1]))
        throw InvalidInput(who + ": its joints are not in order along the tuft");
    for (std::uint32_t v = range.firstVertex; v < range.firstVertex + range.vertexCount; ++v)
      out[v] = weightsAt(static_cast<double>(mesh.arcFraction[v]), fractions);
  }
  return out;
}

} // namespace tuft
