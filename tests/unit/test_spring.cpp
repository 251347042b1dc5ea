// Spring-bone simulation (tuft/spring.h; docs/rig.md, "Spring bones"): the VRMC_springBone
// algorithm as @pixiv/three-vrm-springbone runs it, bone lengths, colliders, rest under
// gravity, skinning at rest, determinism, and the bundled head's colliders.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/spring.h"

#include "mannequin.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace tuft;

namespace {

constexpr double kDt = 1.0 / 60.0;

SpringChain chain(std::vector<Vec3> rest, std::vector<double> hit, double stiffness,
                  double gravityPower, double dragForce, Vec3 gravityDir = Vec3(0, 0, -1)) {
  SpringChain c;
  c.rest = std::move(rest);
  c.hitRadius = std::move(hit);
  c.settings.stiffness = stiffness;
  c.settings.gravityPower = gravityPower;
  c.settings.dragForce = dragForce;
  c.settings.gravityDir = gravityDir;
  return c;
}

// Three chains around a head of radius about 8 cm (project units, cm): one down the side, one
// lying over the forehead (gravity pulls it onto the sphere), one down the back of the neck
// with its joints inside the capsule's reach at rest. The same rig as the three-vrm reference
// below.
SpringRig handMadeRig() {
  SpringRig rig;
  rig.chains.push_back(chain(
      {{3, 7.5, 2}, {3.5, 9, -1}, {3.8, 10, -4}, {4, 10.5, -7}, {4.1, 10.8, -10}, {4.2, 11, -13}},
      {0.6, 0.5, 0.4, 0.3, 0.2, 0}, 1, 0.2, 0.4));
  rig.chains.push_back(chain({{0, 2, 8.5}, {0, -1, 8.7}, {0, -4, 8.6}, {0, -7, 8.2}, {0, -10, 7.5}},
                             {0.5, 0.5, 0.5, 0.5, 0}, 0.5, 2, 0.2));
  rig.chains.push_back(chain({{0, 4.6, -9}, {0, 4.6, -12}, {0, 4.4, -15}, {0, 4.2, -18}},
                             {0.5, 0.5, 0.5, 0}, 0.3, 1, 0.5, Vec3(0.6, 0, -0.8)));
  rig.colliders.spheres.push_back({Vec3(0, 0.5, 0), 8});
  rig.colliders.capsules.push_back({Vec3(0, 0, -8), Vec3(0, 1, -20), 4.3});
  return rig;
}

HeadRock tiltedRock() {
  HeadRock rock;
  rock.axis = glm::normalize(Vec3(0.3, 0, 1));
  return rock;
}

// The modelling frame (cm, Z up) to glTF's (m, Y up), as the export maps it.
Vec3 toGltf(const Vec3& p) {
  return Vec3(p.x, p.z, -p.y) * 0.01;
}

double capsuleDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + ab * t));
}

Vec3 apply(const glm::dmat4& m, const Vec3& p) {
  return Vec3(m * glm::dvec4(p, 1.0));
}

// The bundled mannequin, read without VTK (tests/support/mannequin.h).
HeadMesh readMannequin() {
  return tuft::test::readMannequinHead();
}

} // namespace

TEST(SpringSettings, FillThenTuftOverrideTheHairstyle) {
  SpringSettings base;
  base.stiffness = 2;
  SpringOverrides fill;
  fill.stiffness = 3;
  fill.dragForce = 0.7;
  SpringOverrides tuft;
  tuft.dragForce = 0.1;
  tuft.gravityDir = Vec3(1, 0, 0);
  const SpringSettings s = resolveSpringSettings(base, fill, tuft);
  EXPECT_EQ(s.stiffness, 3);
  EXPECT_EQ(s.dragForce, 0.1);
  EXPECT_EQ(s.gravityDir, Vec3(1, 0, 0));
  EXPECT_EQ(s.gravityPower, SpringSettings{}.gravityPower);
  EXPECT_EQ(s.hitRadiusScale, SpringSettings{}.hitRadiusScale);
  EXPECT_EQ(resolveSpringSettings(base, std::nullopt, std::nullopt), base);
}

// The joint positions three-vrm-springbone 3.5.5 (with three 0.187) computes for handMadeRig()
// under tiltedRock(), head pose of frame f at t = f / 60 s, then springBoneManager.update(1/60);
// glTF frame, metres. The script: a scene with a `head` node at the origin, one node per joint
// (translation-only, child of the previous, the first a child of `head`), a VRMSpringBoneJoint
// per (joint k, joint k + 1) with joint k's settings, the sphere and capsule colliders on
// `head`, scene.updateMatrixWorld(true) and setInitState() once before the first frame.
TEST(SpringSimulation, AgreesWithThreeVrm) {
  const std::vector<std::vector<Vec3>> frame1 = {
      {{0.027804645310993557, 0.020658606406701932, -0.075664547051197087},
       {0.033707865702641344, -0.0097933597699884009, -0.089369646284013393},
       {0.037579219462940933, -0.039929933693056530, -0.098632449976312195},
       {0.039987261731323928, -0.069861848565034856, -0.10385564866392917},
       {0.041066867326214111, -0.099799909917423740, -0.10739781385207052},
       {0.041986920689500697, -0.12977327551400936, -0.10979590822513483}},
      {{-0.00057188514918075494, 0.085171565544754232, -0.019247788704985856},
       {0.000041202869812044388, 0.084215768384299755, 0.010797353579067890},
       {0.00015412959758704303, 0.073128236259039039, 0.038690970750841533},
       {0.000073708687623917976, 0.055269620433257241, 0.063125851009692341},
       {0.0000081113457502329323, 0.042762108088487662, 0.091278254671443418}},
      {{-0.0013516975380867533, -0.089594490738573979, -0.046765373333922104},
       {0.0061851361292606568, -0.11816895778653880, -0.051932187748579460},
       {0.010831902247769481, -0.14781345224100700, -0.053832585911828858},
       {0.013613246234974499, -0.17768491301770040, -0.055822549904293660}}};
  const std::vector<std::vector<Vec3>> frame60 = {
      {{0.050388621101602485, 0.013883413669519253, -0.064755213599834133},
       {0.058438916421131512, -0.018074413866525019, -0.072748335921231422},
       {0.062941360016776901, -0.049410542186063833, -0.075351231157200299},
       {0.065084102252159964, -0.079751762205723081, -0.073396998972598229},
       {0.065801596142970431, -0.10973472863012046, -0.070155559954182350},
       {0.066133737362008921, -0.13960445487421677, -0.066593378556027677}},
      {{0.0067640554399099693, 0.082970783368027004, -0.026364685875271809},
       {-0.022982488121505357, 0.078664413609408845, -0.027138201001742950},
       {-0.046444609518847907, 0.062586435686308228, -0.036731296719010174},
       {-0.062632510685997095, 0.038479239538313989, -0.045263292363918947},
       {-0.070456624466583254, 0.0089690745773359538, -0.049378314541782105}},
      {{0.011994153766724342, -0.093598246130017299, -0.036214756616673172},
       {0.026522984065085228, -0.11982480705165661, -0.035175241159850899},
       {0.043834933624434344, -0.14438492669817871, -0.034127899093918418},
       {0.061817517659465929, -0.16847491270862655, -0.033580865786473173}}};
  const std::vector<std::vector<Vec3>> frame300 = {
      {{0.0076145039449439893, 0.026715648816516800, -0.078442931089964862},
       {0.0086576701513873429, -0.0034547252611356744, -0.093891566378567229},
       {0.010147632104557701, -0.034090822586189992, -0.10215047393755493},
       {0.012919398103200764, -0.064350887474443494, -0.10452656025910424},
       {0.016304551617900623, -0.094325774186104994, -0.10430999085920267},
       {0.020995083157093176, -0.12400320845034407, -0.10281038778785058}},
      {{-0.0046423758018656284, 0.086392712740559693, -0.011821486042007921},
       {0.0036588349863125192, 0.083091794171811048, 0.016887290247703999},
       {0.012574030654398299, 0.070050239371374903, 0.042410556782122466},
       {0.021627827646580760, 0.048334523237846427, 0.061448845382528733},
       {0.029989901500815409, 0.020345825731124451, 0.071231919170124322}},
      {{-0.014240638089359539, -0.085727808573192135, -0.051613438793070225},
       {0.00094679079063965735, -0.11011174937953591, -0.060260139595554915},
       {0.018916587813502330, -0.13419154383460755, -0.061378126160150578},
       {0.037305236979456702, -0.15797810442897592, -0.061139134650077906}}};

  SpringSimulation sim(handMadeRig());
  const HeadRock rock = tiltedRock();
  double worst = 0;
  auto compare = [&](const std::vector<std::vector<Vec3>>& expected, int frame) {
    for (std::size_t c = 0; c < expected.size(); ++c)
      for (std::size_t k = 0; k < expected[c].size(); ++k) {
        const double d = glm::length(toGltf(sim.joints()[c][k]) - expected[c][k]);
        worst = std::max(worst, d);
        EXPECT_LT(d, 1e-9) << "frame " << frame << " chain " << c << " joint " << k;
      }
  };
  for (int f = 1; f <= 300; ++f) {
    sim.step(headPoseAt(rock, f * kDt), kDt);
    if (f == 1) compare(frame1, f);
    if (f == 60) compare(frame60, f);
    if (f == 300) compare(frame300, f);
  }
  RecordProperty("worstMetres", std::to_string(worst));
}

TEST(SpringSimulation, IsDeterministicAndResetsToRest) {
  const HeadRock rock = tiltedRock();
  SpringSimulation a(handMadeRig());
  SpringSimulation b(handMadeRig());
  const std::vector<std::vector<Vec3>> rest = a.joints();
  for (std::size_t c = 0; c < rest.size(); ++c) EXPECT_EQ(rest[c], handMadeRig().chains[c].rest);
  for (int f = 1; f <= 120; ++f) {
    a.step(headPoseAt(rock, f * kDt), kDt);
    b.step(headPoseAt(rock, f * kDt), kDt);
  }
  // The same steps give the same joints to the bit, and they moved.
  EXPECT_EQ(a.joints(), b.joints());
  EXPECT_NE(a.joints(), rest);
  // Back to rest: exactly the rest joints, and the next steps repeat the first run.
  a.reset();
  EXPECT_EQ(a.joints(), rest);
  SpringSimulation fresh(handMadeRig());
  for (int f = 1; f <= 30; ++f) {
    a.step(headPoseAt(rock, f * kDt), kDt);
    fresh.step(headPoseAt(rock, f * kDt), kDt);
  }
  EXPECT_EQ(a.joints(), fresh.joints());
}

TEST(SpringSimulation, RootsFollowTheHeadAndBonesKeepTheirLengths) {
  const HeadRock rock = tiltedRock();
  const SpringRig rig = handMadeRig();
  SpringSimulation sim(rig);
  double worstLength = 0, worstRoot = 0;
  for (int f = 1; f <= 300; ++f) {
    const glm::dmat4 pose = headPoseAt(rock, f * kDt);
    sim.step(pose, kDt);
    for (std::size_t c = 0; c < rig.chains.size(); ++c) {
      const std::vector<Vec3>& rest = rig.chains[c].rest;
      const std::vector<Vec3>& now = sim.joints()[c];
      ASSERT_EQ(now.size(), rest.size());
      // The root joint moves rigidly with the head.
      worstRoot = std::max(worstRoot, glm::length(now[0] - apply(pose, rest[0])));
      // VRMC_springBone's length constraint: every bone keeps its rest length.
      for (std::size_t k = 0; k + 1 < rest.size(); ++k) {
        const double restLength = glm::length(rest[k + 1] - rest[k]);
        worstLength =
            std::max(worstLength, std::abs(glm::length(now[k + 1] - now[k]) - restLength));
      }
    }
  }
  EXPECT_LT(worstRoot, 1e-12);
  EXPECT_LT(worstLength, 1e-9);
}

TEST(SpringSimulation, AStillHeadLetsTheHairSettle) {
  // The head held still: gravity and stiffness find a balance and drag stops the motion.
  SpringSimulation sim(handMadeRig());
  const glm::dmat4 still(1.0);
  for (int f = 0; f < 1200; ++f) sim.step(still, kDt);
  const std::vector<std::vector<Vec3>> settled = sim.joints();
  sim.step(still, kDt);
  double moved = 0;
  for (std::size_t c = 0; c < settled.size(); ++c)
    for (std::size_t k = 0; k < settled[c].size(); ++k)
      moved = std::max(moved, glm::length(sim.joints()[c][k] - settled[c][k]));
  EXPECT_LT(moved, 1e-9);
  // The side chain hangs lower than at rest (gravity pulls its tip down).
  EXPECT_LT(settled[0].back().z, handMadeRig().chains[0].rest.back().z);
}

TEST(SpringSimulation, CollidersPushTheHairOut) {
  // A chain hanging straight down through the cranium sphere (radius 4) from a root near its
  // surface, a little off the axis: with the collider its simulated joints end up outside the
  // sphere (their rest distances from its centre are 2.26 and 0.54); without it, they stay
  // where they are (gravity power 0, the chain at rest).
  SpringRig rig;
  rig.chains.push_back(
      chain({{0.5, 0, 4.2}, {0.5, 0, 2.2}, {0.5, 0, 0.2}}, {0.5, 0.5, 0}, 1, 0, 0.4));
  SpringSimulation free(rig);
  rig.colliders.spheres.push_back({Vec3(0, 0, 0), 4});
  SpringSimulation blocked(rig);
  for (int f = 0; f < 120; ++f) {
    free.step(glm::dmat4(1.0), kDt);
    blocked.step(glm::dmat4(1.0), kDt);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT(glm::length(free.joints()[0][k] - rig.chains[0].rest[k]), 1e-12) << "joint " << k;
    if (k > 0) EXPECT_GT(glm::length(blocked.joints()[0][k]), 4.0) << "joint " << k;
  }
}

TEST(SpringSkinning, RestTransformsAreTheIdentityAndPoseMovesByWeight) {
  const SpringRig rig = handMadeRig();
  std::vector<std::vector<Vec3>> rest;
  for (const SpringChain& c : rig.chains) rest.push_back(c.rest);
  const std::vector<std::vector<glm::dmat4>> identity = jointTransforms(rig, rest, glm::dmat4(1.0));
  ASSERT_EQ(identity.size(), rig.chains.size());
  for (std::size_t c = 0; c < identity.size(); ++c) {
    ASSERT_EQ(identity[c].size(), rest[c].size());
    for (const glm::dmat4& m : identity[c]) EXPECT_EQ(m, glm::dmat4(1.0));
  }
  // The head moved without the hair swinging yet (the joints carried rigidly): every joint's
  // transform is the head's pose.
  const glm::dmat4 pose = headPoseAt(tiltedRock(), 0.3);
  std::vector<std::vector<Vec3>> carried = rest;
  for (auto& chainJoints : carried)
    for (Vec3& p : chainJoints) p = apply(pose, p);
  for (const auto& chainTransforms : jointTransforms(rig, carried, pose))
    for (const glm::dmat4& m : chainTransforms)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(m[i][j], pose[i][j], 1e-12);

  // Linear blend skinning by hand: one tuft of three vertices, weighted 1 to joint 0, 1 to
  // joint 1, and half and half.
  HairMesh mesh;
  mesh.resize(3, 1);
  const glm::vec3 positions[3] = {{1, 0, 0}, {0, 2, 0}, {0, 0, 4}};
  for (std::size_t i = 0; i < 3; ++i) {
    mesh.positions[i] = positions[i];
    mesh.normals[i] = glm::vec3(0, 0, 1);
    mesh.texCoords[i] = glm::vec2(0);
    mesh.radius[i] = 1;
    mesh.arcFraction[i] = 0;
    mesh.vertexTuft[i] = 7;
    mesh.triangles[i] = static_cast<std::uint32_t>(i);
  }
  mesh.triangleTuft[0] = 7;
  mesh.tufts.push_back({7, 0, 3, 0, 1, {}});
  std::vector<VertexWeights> weights(3);
  weights[0].weights = {1, 0, 0, 0};
  weights[1].joints = {1, 0, 0, 0};
  weights[1].weights = {1, 0, 0, 0};
  weights[2].joints = {0, 1, 0, 0};
  weights[2].weights = {0.5f, 0.5f, 0, 0};
  const glm::dmat4 shift0 = glm::translate(glm::dmat4(1.0), Vec3(2, 0, 0));
  const glm::dmat4 shift1 = glm::translate(glm::dmat4(1.0), Vec3(0, 4, 0));
  HairMesh posed;
  poseMesh(mesh, weights, {{glm::dmat4(1.0), glm::dmat4(1.0)}}, posed);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(posed.positions[i], mesh.positions[i]);
  poseMesh(mesh, weights, {{shift0, shift1}}, posed);
  EXPECT_EQ(posed.positions[0], glm::vec3(3, 0, 0));
  EXPECT_EQ(posed.positions[1], glm::vec3(0, 6, 0));
  EXPECT_EQ(posed.positions[2], glm::vec3(1, 2, 4));
  // Translations leave normals as they are.
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(posed.normals[i], glm::vec3(0, 0, 1));
}

TEST(SpringColliders, TheMannequinsSphereAndCapsuleLieInsideItsSurface) {
  const HeadMesh mesh = readMannequin();
  const HeadSurface head(mesh);
  const HeadColliders colliders = fitHeadColliders(head);
  ASSERT_EQ(colliders.spheres.size(), 1u);
  ASSERT_EQ(colliders.capsules.size(), 1u);
  const SphereCollider& sphere = colliders.spheres[0];
  const CapsuleCollider& neck = colliders.capsules[0];
  // The sphere: inside the head (its centre at least its radius below the surface), and a
  // cranium's size (the mannequin's head is about 20 cm across).
  const NearestSurfacePoint centre = head.nearest(sphere.center);
  EXPECT_LT(centre.signedDistance, 0);
  EXPECT_GE(-centre.signedDistance, sphere.radius);
  EXPECT_GT(sphere.radius, 5.0);
  EXPECT_LT(sphere.radius, 11.0);
  // The capsule runs down the neck, below the sphere, inside the surface along its length.
  EXPECT_LT(std::max(neck.a.z, neck.b.z), sphere.center.z);
  for (int i = 0; i <= 20; ++i) {
    const Vec3 p = neck.a + (neck.b - neck.a) * (i / 20.0);
    const NearestSurfacePoint n = head.nearest(p);
    EXPECT_LT(n.signedDistance, 0) << "sample " << i;
    EXPECT_GE(-n.signedDistance, neck.radius * 0.999) << "sample " << i;
  }
  EXPECT_GT(neck.radius, 2.0);
  RecordProperty("sphereRadius", std::to_string(sphere.radius));
  RecordProperty("neckRadius", std::to_string(neck.radius));
}
