// The joint chains and skin weights of tuft/rig.h (docs/rig.md): joints on the swept centre line at
// equal arc steps from S_1, the tail past the tip, the joint count from the length and from the
// settings (tuft over fill over hairstyle), weights that sum to exactly 1; and the file format's
// "rig" and "spring" keys (docs/project-format.md).
#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/head_load.h"
#include "tuft/profile.h"
#include "tuft/project.h"
#include "tuft/rig.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"

#include "messages.h"
#include "projects.h"
#include "tufts.h"

#include "mannequin.h"
#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using tuft::test::invalidInputMessage;

// ---------------------------------------------------------------------------------------------
// Helpers

// The bundled heads' PLY files, read without VTK (tests/support/mannequin.h), so that the core's
// tests load the sample projects with their real head and H, as the programs do.
HeadMesh readBundledPly(const std::string& path) {
  return tuft::test::readBundledHeadPly(path);
}

const std::string kData = TUFT_TEST_DATA_DIR;

// The distance from p to the polyline through `samples`.
double distanceToPolyline(const Vec3& p, const std::vector<StrokeSample>& samples) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const Vec3 a = samples[i].point, b = samples[i + 1].point;
    const Vec3 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + t * ab)));
  }
  return best;
}

// A chain by hand: S_1 at fraction 0 (nothing buried), joints at arcs 0, 0.25, 0.5, 0.75, 1 of a
// tuft of length 1, then the tail: every fraction is exact in float.
TuftRig quarterRig(std::int32_t id = 1) {
  TuftRig rig;
  rig.tuftId = id;
  rig.length = 1.0;
  rig.buried = 0.0;
  for (int k = 0; k <= 5; ++k) rig.joints.push_back({Vec3(0, 0, 0.25 * k), 0.25 * k, 0.0});
  return rig;
}

// A mesh of one tuft whose vertices have the given arc fractions (nothing else is read).
HairMesh meshWithFractions(const std::vector<float>& fractions, std::int32_t id = 1) {
  HairMesh mesh;
  mesh.resize(fractions.size(), 0);
  for (std::size_t i = 0; i < fractions.size(); ++i) mesh.arcFraction[i] = fractions[i];
  mesh.tufts.push_back({id, 0, std::uint32_t(fractions.size()), 0, 0, {}});
  return mesh;
}

// Every weight set is valid: at most 4 influences (the blend uses 2), indices of the chain's joints
// up to the tip (the tail joint carries no vertex), weights in [0, 1] that sum to 1 exactly, added
// in float and in double; unused slots are joint 0 with weight 0.
void expectValid(const VertexWeights& w, std::size_t chainJoints, const std::string& what) {
  int used = 0;
  double sum = 0.0;
  float floatSum = 0.0f;
  for (int k = 0; k < 4; ++k) {
    EXPECT_GE(w.weights[k], 0.0f) << what;
    EXPECT_LE(w.weights[k], 1.0f) << what;
    EXPECT_LT(w.joints[k], chainJoints - 1) << what;
    if (w.weights[k] > 0.0f) ++used;
    if (k >= 2) {
      EXPECT_EQ(w.joints[k], 0) << what;
      EXPECT_EQ(w.weights[k], 0.0f) << what;
    }
    sum += w.weights[k];
    floatSum += w.weights[k];
  }
  EXPECT_GE(used, 1) << what;
  EXPECT_LE(used, 2) << what;
  EXPECT_EQ(sum, 1.0) << what;
  EXPECT_EQ(floatSum, 1.0f) << what;
  if (w.weights[1] > 0.0f) {
    EXPECT_EQ(w.joints[1], w.joints[0] + 1) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Joint counts and settings

TEST(Rig, JointCountFromTheLength) {
  // One joint per 3 cm, rounded half away from zero, at least 3, at most 64.
  EXPECT_EQ(rigJointCount(30.0, {}), 10);
  EXPECT_EQ(rigJointCount(10.5, {}), 4); // 3.5
  EXPECT_EQ(rigJointCount(10.4, {}), 3); // 3.47
  EXPECT_EQ(rigJointCount(4.0, {}), 3);  // 1.33, raised to 3
  EXPECT_EQ(rigJointCount(0.0, {}), 3);
  EXPECT_EQ(rigJointCount(190.5, {}), 64); // 63.5
  EXPECT_EQ(rigJointCount(189.0, {}), 63);
  EXPECT_EQ(rigJointCount(1e300, {}), 64);
  EXPECT_EQ(rigJointCount(std::nan(""), {}), 3);
}

TEST(Rig, JointCountFromTheSettings) {
  RigSettings joints;
  joints.joints = 5;
  EXPECT_EQ(rigJointCount(300.0, joints), 5);
  joints.joints = 64;
  EXPECT_EQ(rigJointCount(1.0, joints), 64);
  joints.joints = 100; // clamped (the file refuses it)
  EXPECT_EQ(rigJointCount(1.0, joints), 64);
  RigSettings spacing;
  spacing.jointSpacing = 2.0;
  EXPECT_EQ(rigJointCount(9.0, spacing), 5);   // 4.5
  EXPECT_EQ(rigJointCount(20.0, spacing), 10); // 10
  spacing.jointSpacing = 0.01;
  EXPECT_EQ(rigJointCount(20.0, spacing), 64);
  RigSettings both = joints;
  both.joints = 7;
  both.jointSpacing = 1.0;
  EXPECT_EQ(rigJointCount(30.0, both), 7); // joints wins within one object
  spacing.jointSpacing = 0.0;
  EXPECT_EQ(invalidInputMessage([&] { rigJointCount(20.0, spacing); }),
            "rig: jointSpacing must be positive and finite");
}

TEST(Rig, SettingsResolvedTuftOverFillOverHairstyle) {
  RigSettings joints4, joints5, spacing1;
  joints4.joints = 4;
  joints5.joints = 5;
  spacing1.jointSpacing = 1.0;
  const std::optional<RigSettings> none;
  EXPECT_TRUE(resolveRigSettings(none, none, none) == RigSettings{});
  EXPECT_TRUE(resolveRigSettings(none, none, joints4) == joints4);
  EXPECT_TRUE(resolveRigSettings(none, joints5, joints4) == joints5);
  EXPECT_TRUE(resolveRigSettings(spacing1, joints5, joints4) == spacing1);
  // One choice: a tuft's spacing replaces its fill's count, it does not sit beside it.
  EXPECT_FALSE(resolveRigSettings(spacing1, joints5, joints4).joints.has_value());
  // An object without either key says nothing and passes the choice on.
  EXPECT_TRUE(resolveRigSettings(RigSettings{}, none, joints4) == joints4);
  EXPECT_TRUE(resolveRigSettings(RigSettings{}, RigSettings{}, none) == RigSettings{});
}

// ---------------------------------------------------------------------------------------------
// Joints

// straightTuft: P_0 = (0, 0, 9), S_1 = (0, 0, 10), tip (0, 0, 18): buried 1, length 8, and the
// joints at equal steps of 8 / 4 = 2 lie at z = 10, 12, 14, 16, 18, the tail at 20. The radius is
// the profile's at s = (z - 9) / 9.
TEST(Rig, StraightTuftJointsByHand) {
  const TuftGeometry tuft = test::straightTuft(3);
  const TuftRig rig = buildTuftRig(tuft, Vec3(0.0), 1.0, 5);
  EXPECT_EQ(rig.tuftId, 3);
  EXPECT_NEAR(rig.buried, 1.0, 1e-12);
  EXPECT_NEAR(rig.length, 8.0, 1e-12);
  ASSERT_EQ(rig.joints.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const RigJoint& j = rig.joints[k];
    EXPECT_NEAR(j.arc, 2.0 * k, 1e-12) << k;
    EXPECT_EQ(j.position.x, 0.0) << k;
    EXPECT_EQ(j.position.y, 0.0) << k;
    EXPECT_NEAR(j.position.z, 10.0 + 2.0 * k, 1e-9) << k;
    const double s = (1.0 + 2.0 * k) / 9.0;
    const double radius = k < 5 ? 0.5 * profileDiameter(ProfileShape::Smooth, s, 2.0, 0.4) : 0.0;
    EXPECT_NEAR(j.radius, radius, 1e-12) << k;
  }
  EXPECT_EQ(rig.joints[0].position, Vec3(0, 0, 10)); // S_1 exactly
  EXPECT_EQ(rig.joints[4].position, Vec3(0, 0, 18)); // the tip exactly
  EXPECT_EQ(rig.joints[4].radius, 0.0);              // the profile closes at the tip
  EXPECT_NEAR(rig.joints[2].radius, 0.5 * profileDiameter(ProfileShape::Smooth, 5.0 / 9, 2.0, 0.4),
              1e-12);
}

// A bent lock (tufts.h lockAt) under H at the origin: the joints lie on the stroke sweepTuft
// sweeps, at equal arc steps from S_1 to the tip.
TEST(Rig, JointsLieOnTheSweptCentreLineAtEqualArcSteps) {
  const TuftGeometry tuft = test::lockAt(7, 0.5);
  const Vec3 h(0.0);
  const double f = 1.0;
  const int count = 6;
  const TuftRig rig = buildTuftRig(tuft, h, f, count);
  const Stroke stroke = makeStroke(tuft.controlPoints, h, f);
  ASSERT_EQ(rig.joints.size(), std::size_t(count) + 1);
  EXPECT_EQ(rig.joints.front().position,
            tuft.controlPoints.front()); // joint 0 == S_1, exactly
  EXPECT_EQ(rig.joints[count - 1].position, tuft.controlPoints.back());
  // P_0..S_1 is the stroke's first Bezier segment (a curve: S_1's tangent is not along it).
  EXPECT_EQ(rig.buried,
            strokeLength(stroke, stroke.knots[0],
                         stroke.knots[1])); // P_0 is S_1 moved f towards H along a straight segment
  EXPECT_NEAR(rig.length, strokeLength(stroke, stroke.knots[1], stroke.parameterEnd()), 1e-12);
  const double step = rig.length / (count - 1);
  // The arc from S_1 to each joint is k steps (the curve's own quadrature, 1e-9 of a step).
  for (int k = 0; k < count; ++k) {
    const RigJoint& j = rig.joints[k];
    EXPECT_NEAR(j.arc, k * step, 1e-12) << k;
    const double t = parameterAtLength(stroke, rig.buried + j.arc);
    EXPECT_NEAR(strokeLength(stroke, stroke.knots[1], t), k * step, 1e-9) << k;
    EXPECT_LT(glm::length(strokePoint(stroke, t) - j.position), 1e-12) << k;
  }
  // Against the sweep's own samples of that stroke, sampled finely (tangent turns of at most 0.05
  // degrees, so the polyline is within about 1e-7 of the curve): every joint is on it.
  SweepOptions fine;
  fine.maxAngleDegrees = 0.05;
  fine.maxDepth = 12;
  fine.minSamplesPerSegment = 64;
  const std::vector<StrokeSample> samples =
      sampleStroke(stroke, tuft.profile, tuft.maxDiameter, tuft.peak, fine);
  for (int k = 0; k < count; ++k)
    EXPECT_LT(distanceToPolyline(rig.joints[k].position, samples), 1e-6) << k;
  // And against the swept mesh: joint 0 is the centre of the ring swept at S_1 (a round ring of 12
  // vertices, in floats), the tip joint the tip apex.
  HairMesh mesh;
  sweepTuft(tuft, h, f, {}, mesh);
  const float rootFraction = float(rig.buried / (rig.buried + rig.length));
  Vec3 centre(0.0);
  int ring = 0;
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.arcFraction[v] == rootFraction) centre += Vec3(mesh.positions[v]), ++ring;
  ASSERT_EQ(ring, 12);
  EXPECT_LT(glm::length(centre / 12.0 - rig.joints[0].position), 1e-5);
  EXPECT_LT(glm::length(Vec3(mesh.positions.back()) - rig.joints[count - 1].position), 1e-5);
}

TEST(Rig, TheTailJointLiesOneStepPastTheTipAlongItsTangent) {
  const TuftGeometry tuft = test::lockAt(2, -3.0);
  const TuftRig rig = buildTuftRig(tuft, Vec3(0.0), 1.0, 4);
  const Stroke stroke = makeStroke(tuft.controlPoints, Vec3(0.0), 1.0);
  ASSERT_EQ(rig.joints.size(), 5u);
  const double step = rig.length / 3.0;
  const RigJoint& tip = rig.joints[3];
  const RigJoint& tail = rig.joints[4];
  EXPECT_NEAR(tail.arc, rig.length + step, 1e-12);
  EXPECT_EQ(tail.radius, 0.0);
  EXPECT_NEAR(glm::length(tail.position - tip.position), step, 1e-12);
  const Vec3 tangent = strokeTangent(stroke, stroke.parameterEnd());
  EXPECT_LT(glm::length((tail.position - tip.position) / step - tangent), 1e-12);
}

TEST(Rig, CurledTuftsKeepTheirJointsOnTheStroke) {
  // A curl moves the rings off the stroke (docs/styles.md); the chain is the stroke's.
  TuftGeometry curled = test::lockAt(1, 0.0);
  curled.style.curl = {CurlKind::Spiral, 0.5, 2.0, 0.2};
  const TuftRig a = buildTuftRig(curled, Vec3(0.0), 1.0, 5);
  const TuftRig b = buildTuftRig(test::lockAt(1, 0.0), Vec3(0.0), 1.0, 5);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t k = 0; k < a.joints.size(); ++k)
    EXPECT_EQ(a.joints[k].position, b.joints[k].position);
}

TEST(Rig, BadChainsAreRefused) {
  const TuftGeometry tuft = test::lockAt(4, 0.0);
  EXPECT_EQ(invalidInputMessage([&] { buildTuftRig(tuft, Vec3(0.0), 1.0, 1); }),
            "tuft 4: a chain has 2 to 64 joints from root to tip, not 1");
  EXPECT_EQ(invalidInputMessage([&] { buildTuftRig(tuft, Vec3(0.0), 1.0, 65); }),
            "tuft 4: a chain has 2 to 64 joints from root to tip, not 65");
  EXPECT_EQ(invalidInputMessage([&] { buildTuftRig(tuft, tuft.controlPoints[0], 1.0, 3); }),
            "tuft 4: the root coincides with the head reference point H");
}

// buildRigs: hairstyle order, each tuft's count from its own rig, else its fill's (the fill that
// generated it, or that a baked tuft names while it exists), else the project's.
TEST(Rig, BuildRigsResolvesTuftFillAndProject) {
  Project project;
  project.head.center = Vec3(0.0);
  project.settings.rig = RigSettings{};
  project.settings.rig->joints = 4;
  Fill fill;
  fill.id = 8;
  fill.start = fill.end = 1;
  fill.rig = RigSettings{};
  fill.rig->joints = 5;
  project.fills.push_back(fill);
  const auto tuftAt = [](std::int32_t id, double x) {
    Tuft t;
    t.id = id;
    t.points = test::lockAt(id, x).controlPoints;
    return t;
  };
  Hairstyle style;
  style.tufts = {tuftAt(1, 0), tuftAt(2, 5), tuftAt(3, 10), tuftAt(4, 15), tuftAt(5, 20)};
  style.tufts[1].rig = RigSettings{};
  style.tufts[1].rig->jointSpacing = 1.0; // its own: one per cm
  style.tufts[2].fill = 8;                // baked from fill 8
  style.tufts[3].fill = 9;                // baked from a fill that is gone: the project's
  style.tufts[4].fill = 8;                // generated by fill 8
  style.userTufts = 4;
  const std::vector<TuftRig> rigs = buildRigs(project, style, Vec3(0.0));
  ASSERT_EQ(rigs.size(), 5u);
  const std::vector<std::int32_t> ids{1, 2, 3, 4, 5};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(rigs[i].tuftId, ids[i]);
  EXPECT_EQ(rigs[0].joints.size(), 5u); // 4 + tail
  EXPECT_EQ(rigs[1].joints.size(), std::size_t(std::lround(rigs[1].length)) + 1);
  EXPECT_EQ(rigs[2].joints.size(), 6u);
  EXPECT_EQ(rigs[3].joints.size(), 5u);
  EXPECT_EQ(rigs[4].joints.size(), 6u);
  // With no rig settings anywhere: one joint per 3 cm of the length.
  project.settings.rig.reset();
  project.fills[0].rig.reset();
  style.tufts[1].rig.reset();
  for (const TuftRig& rig : buildRigs(project, style, Vec3(0.0)))
    EXPECT_EQ(rig.joints.size(), std::size_t(std::max(3L, std::lround(rig.length / 3.0))) + 1);
  // The same chains as buildTuftRig of the tuft's sweep input; H from head.center.
  const std::vector<TuftRig> byCenter = buildRigs(project, style);
  const TuftRig one = buildTuftRig(tuftGeometry(style.tufts[0], project.settings), Vec3(0.0),
                                   project.settings.f, int(byCenter[0].joints.size()) - 1);
  ASSERT_EQ(one.joints.size(), byCenter[0].joints.size());
  for (std::size_t k = 0; k < one.joints.size(); ++k)
    EXPECT_EQ(one.joints[k].position, byCenter[0].joints[k].position);
}

// ---------------------------------------------------------------------------------------------
// Skin weights

// quarterRig: joints at fractions 0, 1/4, 1/2, 3/4, 1; between two of them w_{i+1} = smoothstep(u)
// = u^2 (3 - 2u), w_i = 1 - w_{i+1}.
TEST(RigWeights, HandWorkedValues) {
  const std::vector<float> s{0.0f,
                             0.125f,
                             0.0625f,
                             0.25f,
                             0.3125f,
                             0.5f,
                             0.9375f,
                             1.0f,
                             0.75f,
                             0.25f + 1.0f / (1 << 24),
                             0.5f - 1.0f / (1 << 22)};
  const std::vector<VertexWeights> w = skinWeights(meshWithFractions(s), {quarterRig()});
  ASSERT_EQ(w.size(), s.size());
  const auto expect = [&](std::size_t v, std::uint16_t j0, float w0, std::uint16_t j1, float w1) {
    EXPECT_EQ(w[v].joints[0], j0) << v;
    EXPECT_EQ(w[v].weights[0], w0) << v;
    EXPECT_EQ(w[v].joints[1], j1) << v;
    EXPECT_EQ(w[v].weights[1], w1) << v;
    expectValid(w[v], 6, std::to_string(v));
  };
  expect(0, 0, 1.0f, 0, 0.0f);         // S_1
  expect(1, 0, 0.5f, 1, 0.5f);         // u = 1/2
  expect(2, 0, 0.84375f, 1, 0.15625f); // u = 1/4: 3/16 - 2/64 = 5/32
  expect(3, 1, 1.0f, 0, 0.0f);         // at joint 1: it alone
  expect(4, 1, 0.84375f, 2, 0.15625f); // u = 1/4 past joint 1
  expect(5, 2, 1.0f, 0, 0.0f);         // at joint 2
  expect(6, 3, 0.15625f, 4, 0.84375f); // u = 3/4
  expect(7, 4, 1.0f, 0, 0.0f);         // the tip: the tip joint, never the tail
  expect(8, 3, 1.0f, 0, 0.0f);         // at joint 3
  expect(9, 1, 1.0f, 0, 0.0f);         // one float step past joint 1 is still at it
  // 2^-22 before joint 2: u = 1 - 2^-20, the other side's weight 3 2^-40 rounds to 0.
  expect(10, 2, 1.0f, 0, 0.0f);
}

TEST(RigWeights, BuriedPartOnJointZeroAndRangesFollowTheMesh) {
  // A third of a unit buried before a tuft of length 1: the joints' fractions of the whole stroke
  // are (1/3 + arc) / (4/3) = 0.25, 0.4375, 0.625, 0.8125, 1.
  TuftRig rig = quarterRig(5);
  rig.buried = 1.0 / 3.0;
  HairMesh mesh = meshWithFractions({0.0f, 0.1f, 0.25f, 1.0f}, 5);
  // A second tuft in front of it, its own range.
  HairMesh both = meshWithFractions({0.5f, 0.125f}, 9);
  both.resize(6, 0);
  for (int i = 0; i < 4; ++i) both.arcFraction[2 + i] = mesh.arcFraction[i];
  both.tufts.push_back({5, 2, 4, 0, 0, {}});
  const std::vector<VertexWeights> w = skinWeights(both, {quarterRig(9), rig});
  ASSERT_EQ(w.size(), 6u);
  EXPECT_EQ(w[0].joints[0], 2); // tuft 9 at 1/2: joint 2
  EXPECT_EQ(w[1].weights[1], 0.5f);
  for (int v : {2, 3, 4}) { // the apex at P_0, the buried ring, the ring at S_1
    EXPECT_EQ(w[v].joints[0], 0) << v;
    EXPECT_EQ(w[v].weights[0], 1.0f) << v;
  }
  EXPECT_EQ(w[5].joints[0], 4); // the tip
  EXPECT_EQ(w[5].weights[0], 1.0f);
}

TEST(RigWeights, EveryFractionSumsToExactlyOne) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> any(0.0f, 1.0f);
  std::vector<float> s(20000);
  for (float& v : s) v = any(random);
  // And at every joint of a real chain, from the chain's own fractions.
  const TuftRig rig = buildTuftRig(test::lockAt(1, 0.0), Vec3(0.0), 1.0, 11);
  for (const RigJoint& j : rig.joints)
    s.push_back(float((rig.buried + j.arc) / (rig.buried + rig.length)));
  s.pop_back(); // the tail's fraction lies past 1
  const std::vector<VertexWeights> w = skinWeights(meshWithFractions(s), {rig});
  for (std::size_t v = 0; v < s.size(); ++v)
    expectValid(w[v], rig.joints.size(), std::to_string(v));
  for (std::size_t k = 0; k + 1 < rig.joints.size(); ++k) { // a vertex at each joint's arc
    const VertexWeights& at = w[20000 + k];
    EXPECT_EQ(at.joints[0], k);
    EXPECT_EQ(at.weights[0], 1.0f);
  }
}

TEST(RigWeights, SweptTuftVerticesBlendTheJointsAroundThem) {
  const TuftGeometry tuft = test::lockAt(3, 1.0);
  HairMesh mesh;
  sweepTuft(tuft, Vec3(0.0), 1.0, {}, mesh);
  const TuftRig rig = buildTuftRig(tuft, Vec3(0.0), 1.0, 7);
  const std::vector<VertexWeights> w = skinWeights(mesh, {rig});
  ASSERT_EQ(w.size(), mesh.vertexCount());
  const double total = rig.buried + rig.length;
  for (std::size_t v = 0; v < w.size(); ++v) {
    expectValid(w[v], rig.joints.size(), std::to_string(v));
    // The arc from S_1, and the smoothstep between the joints around it, to the quantum.
    const double arc = mesh.arcFraction[v] * total - rig.buried;
    if (arc <= 0.0) {
      EXPECT_EQ(w[v].weights[0], 1.0f) << v;
      EXPECT_EQ(w[v].joints[0], 0) << v;
      continue;
    }
    const double u = std::min(arc / (rig.length / 6.0), 6.0);
    const std::size_t i = std::min<std::size_t>(std::size_t(u), 5);
    const double x = u - double(i), expected = x * x * (3 - 2 * x);
    double got = 0.0; // the weight of joint i + 1
    for (int k = 0; k < 4; ++k)
      if (w[v].weights[k] > 0.0f && w[v].joints[k] == i + 1) got += w[v].weights[k];
    EXPECT_NEAR(got, expected, 1e-6) << v;
  }
  // Both apexes and the ring at S_1 are single-joint.
  EXPECT_EQ(w.front().weights[0], 1.0f);
  EXPECT_EQ(w.back().joints[0], 6);
  EXPECT_EQ(w.back().weights[0], 1.0f);
  const float rootFraction = float(rig.buried / total);
  int ring = 0;
  for (std::size_t v = 0; v < w.size(); ++v)
    if (mesh.arcFraction[v] == rootFraction) {
      ++ring;
      EXPECT_EQ(w[v].joints[0], 0);
      EXPECT_EQ(w[v].weights[0], 1.0f);
    }
  EXPECT_EQ(ring, 12);
}

TEST(RigWeights, ChainsThatDoNotFitTheMeshAreRefused) {
  const HairMesh mesh = meshWithFractions({0.5f}, 3);
  EXPECT_EQ(invalidInputMessage([&] { skinWeights(mesh, {}); }),
            "skin weights: 0 chains for 1 tufts");
  EXPECT_EQ(invalidInputMessage([&] { skinWeights(mesh, {quarterRig(4)}); }),
            "skin weights: tuft 3: its chain is that of tuft 4");
  TuftRig shortRig = quarterRig(3);
  shortRig.joints.resize(2);
  EXPECT_EQ(invalidInputMessage([&] { skinWeights(mesh, {shortRig}); }),
            "skin weights: tuft 3: a chain has 3 to 65 joints with its tail, not 2");
}

// Every sample project (data/samples), through the core as the programs load it: its head (the
// bundled mannequin), fills expanded, swept with its own settings: every vertex of every tuft gets
// valid weights from its chain.
TEST(RigWeights, EverySampleProjectGetsValidWeights) {
  const HeadMesh mannequin = loadBuiltinHead("mannequin", kData, readBundledPly);
  const HeadSurface head(mannequin);
  std::size_t projects = 0, vertices = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData + "/samples")) {
    const std::string path = entry.path().string();
    if (path.size() < 10 || path.substr(path.size() - 10) != ".tuft.json") continue;
    const Project project = loadProject(path);
    ASSERT_EQ(project.head.builtin, "mannequin") << path;
    const Hairstyle style = expandHairstyle(project, head);
    const HairMesh mesh = sweepHairstyle(hairGeometry(style.tufts, project.settings), head.center(),
                                         project.settings.f, project.settings.sweep);
    const std::vector<TuftRig> rigs = buildRigs(project, style, head.center());
    ASSERT_EQ(rigs.size(), mesh.tufts.size()) << path;
    const std::vector<VertexWeights> w = skinWeights(mesh, rigs);
    ASSERT_EQ(w.size(), mesh.vertexCount()) << path;
    for (std::size_t r = 0; r < rigs.size(); ++r) {
      const TuftRange& range = mesh.tufts[r];
      // The count its settings give (the samples set none but anime-bob-rig, every 2.5 cm).
      const Tuft& tuft = style.tufts[r];
      const Fill* fill = tuft.fill ? project.findFill(*tuft.fill) : nullptr;
      const RigSettings resolved =
          resolveRigSettings(tuft.rig, fill ? fill->rig : std::nullopt, project.settings.rig);
      EXPECT_EQ(rigs[r].joints.size(), std::size_t(rigJointCount(rigs[r].length, resolved)) + 1)
          << path;
      EXPECT_EQ(rigs[r].joints[0].position, style.tufts[r].points.front()) << path;
      EXPECT_EQ(w[range.firstVertex].weights[0], 1.0f) << path; // the apex at P_0
      EXPECT_EQ(w[range.firstVertex + range.vertexCount - 1].joints[0],
                rigs[r].joints.size() - 2)
          << path; // the tip apex
      for (std::uint32_t v = range.firstVertex; v < range.firstVertex + range.vertexCount; ++v)
        expectValid(w[v], rigs[r].joints.size(), path + " vertex " + std::to_string(v));
    }
    ++projects;
    vertices += mesh.vertexCount();
  }
  EXPECT_EQ(projects, 17u);
  EXPECT_GT(vertices, 100000u);
}

} // namespace
