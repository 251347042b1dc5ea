// Spring-bone simulation (tuft/spring.h; docs/rig.md, "Spring bones"): the VRMC_springBone
// algorithm as @pixiv/three-vrm-springbone runs it, bone lengths, colliders, rest under
// gravity, skinning at rest, determinism, and the bundled head's colliders.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/spring.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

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

// The bundled mannequin (data/heads/mannequin.ply: binary little-endian, float x y z, faces as
// a uchar count and int indices), read without VTK.
HeadMesh readMannequin() {
  const std::string path = std::string(TUFT_TEST_DATA_DIR) + "/heads/mannequin.ply";
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::string line;
  std::size_t vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    std::size_t n = 0;
    words >> a >> b >> n;
    if (a == "element" && b == "vertex") vertices = n;
    if (a == "element" && b == "face") faces = n;
  }
  HeadMesh mesh;
  mesh.name = "mannequin";
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  auto take = [&](void* out, std::size_t size) {
    if (at + size > bytes.size()) throw InvalidInput(path + ": truncated");
    std::memcpy(out, bytes.data() + at, size);
    at += size;
  };
  for (std::size_t i = 0; i < vertices; ++i) {
    float xyz[3];
    take(xyz, sizeof xyz);
    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  for (std::size_t i = 0; i < faces; ++i) {
    std::uint8_t n = 0;
    take(&n, 1);
    EXPECT_EQ(n, 3);
    std::int32_t idx[3];
    take(idx, sizeof idx);
    mesh.triangles.push_back({std::uint32_t(idx[0]), std::uint32_t(idx[1]), std::uint32_t(idx[2])});
  }
  mesh.center = Vec3(0.0); // mannequin.json
  return mesh;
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
