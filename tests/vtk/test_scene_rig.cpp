// The rig in glTF (scene_rig.h, gltf_rig.h; docs/rig.md, "Export"): the vertex data stays
// today's bytes, each tuft's mesh node is a root without a transform, and at rest every
// joint's world matrix times its inverse bind matrix is exactly the frame the unrigged file
// puts on "hair", so the skinned rest pose is today's mesh; the VRMC_springBone extension's
// values; what the formats without skins refuse. Assimp reading the rigged .glb and .fbx back
// is proved by tests/interop (interop.rig.*).

#include "tuft/error.h"
#include "tuft/sweep.h"
#include "tuft/vtk/scene_export.h"
#include "tuft/vtk/scene_rig.h"
#include "tuft/vtk/writers.h"

#include "files.h"

#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using tuft::HairMesh;
using tuft::vtk::SceneRig;

namespace {

// Two swept tufts, 5 sides, 2 uniform samples per segment: tuft 7 (3 control points, 5
// rings) and tuft 9 (2 control points, 3 rings), as in test_scene_export.cpp.
HairMesh sweptPair() {
  tuft::TuftGeometry a;
  a.id = 7;
  a.controlPoints = {{0, 0, 1}, {0, 0, 2}, {0.5, 0, 3}};
  a.maxDiameter = 0.4;
  a.color = {200, 30, 40};
  tuft::TuftGeometry b;
  b.id = 9;
  b.controlPoints = {{1, 0, 1}, {1, 0, 2}};
  b.maxDiameter = 0.3;
  b.color = {20, 180, 60};
  tuft::SweepOptions options;
  options.sides = 5;
  options.minSamplesPerSegment = 2;
  options.maxDepth = 0;
  return tuft::sweepHairstyle({a, b}, {0, 0, 0}, 0.5, options);
}

tuft::HeadMesh tetrahedron() {
  tuft::HeadMesh head;
  head.name = "tetrahedron";
  head.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  head.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return head;
}

// A rig made by hand (not by rig.cpp): the rest pose must hold whatever the joints and
// weights. Tuft 7: joints at its control points and one past them; tuft 9: three joints.
// Each vertex between the two joints around its arc fraction.
SceneRig handRig(const HairMesh& mesh) {
  SceneRig rig;
  rig.headJoint = {0.25, -0.5, 0.75};
  tuft::TuftRig a;
  a.tuftId = 7;
  for (const tuft::Vec3& p : {tuft::Vec3{0, 0, 1}, {0, 0, 2}, {0.5, 0, 3}, {1, 0, 4}})
    a.joints.push_back({p, 0.0, 0.2});
  tuft::TuftRig b;
  b.tuftId = 9;
  for (const tuft::Vec3& p : {tuft::Vec3{1, 0, 1}, {1, 0, 2}, {1, 0, 3}})
    b.joints.push_back({p, 0.0, 0.15});
  rig.chains = {a, b};
  rig.weights.resize(mesh.vertexCount());
  for (std::size_t t = 0; t < mesh.tufts.size(); ++t) {
    const tuft::TuftRange& r = mesh.tufts[t];
    const int segments = static_cast<int>(rig.chains[t].joints.size()) - 2;
    for (std::uint32_t v = r.firstVertex; v < r.firstVertex + r.vertexCount; ++v) {
      const float x = mesh.arcFraction[v] * float(segments);
      const int i = std::min(static_cast<int>(x), segments - 1);
      tuft::VertexWeights& w = rig.weights[v];
      w.joints = {std::uint16_t(i), std::uint16_t(i + 1), 0, 0};
      w.weights[1] = x - float(i);
      w.weights[0] = 1.0f - w.weights[1];
    }
  }
  return rig;
}

// A glTF's JSON and its buffer, from a .gltf and its .bin or from a .glb.
struct Gltf {
  nlohmann::json json;
  std::string bin;
};

Gltf readGltf(const std::string& path) {
  Gltf out;
  const std::string text = tuft::test::readFile(path);
  if (path.size() > 4 && path.substr(path.size() - 4) == ".glb") {
    auto u32 = [&](std::size_t at) {
      std::uint32_t v;
      std::memcpy(&v, text.data() + at, 4);
      return v;
    };
    const std::uint32_t jsonLength = u32(12);
    out.json = nlohmann::json::parse(text.substr(20, jsonLength));
    const std::size_t binAt = 20 + jsonLength;
    out.bin = text.substr(binAt + 8, u32(binAt));
  } else {
    out.json = nlohmann::json::parse(text);
    out.bin = tuft::test::readFile(
        (fs::path(path).parent_path() / out.json["buffers"][0]["uri"].get<std::string>()).string());
  }
  return out;
}

// Element `i`, component `c` of an accessor of floats or unsigned bytes.
double element(const Gltf& g, int accessor, std::size_t i, int c) {
  const auto& a = g.json["accessors"][accessor];
  const auto& view = g.json["bufferViews"][a["bufferView"].get<int>()];
  const int type = a["componentType"];
  const int components = a["type"] == "MAT4" ? 16 : a["type"] == "VEC4" ? 4 : 3;
  const std::size_t size = type == 5126 ? 4 : 1;
  const std::size_t stride = view.value("byteStride", components * size);
  const std::size_t at = view.value("byteOffset", std::size_t(0)) +
                         a.value("byteOffset", std::size_t(0)) + i * stride + c * size;
  if (type == 5121) return static_cast<unsigned char>(g.bin[at]);
  float f;
  std::memcpy(&f, g.bin.data() + at, 4);
  return f;
}

glm::dmat4 matrixOf(const nlohmann::json& values) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = values[4 * c + r].get<double>();
  return m;
}

// A node's world matrix from its parents' (translations and matrices: what this file writes).
glm::dmat4 worldOf(const nlohmann::json& nodes, int node) {
  std::map<int, int> parent;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const auto& c : nodes[i].value("children", nlohmann::json::array()))
      parent[c.get<int>()] = static_cast<int>(i);
  glm::dmat4 world(1.0);
  for (int n = node;;) {
    glm::dmat4 local(1.0);
    if (nodes[n].contains("matrix")) local = matrixOf(nodes[n]["matrix"]);
    if (nodes[n].contains("translation")) {
      for (int k = 0; k < 3; ++k) local[3][k] = nodes[n]["translation"][k].get<double>();
    }
    world = local * world;
    const auto up = parent.find(n);
    if (up == parent.end()) break;
    n = up->second;
  }
  return world;
}

int nodeNamed(const nlohmann::json& nodes, const std::string& name) {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i]["name"] == name) return static_cast<int>(i);
  return -1;
}

class SceneRigExport : public ::testing::Test {
protected:
  std::string path(const std::string& name) const { return temp_.file(name); }
  const tuft::test::TempDir temp_{"tuft-scene-rig"};
};

// The rest pose of every skinned mesh of `rigged` against `plain`, the same hair unrigged.
void expectRestPoseIsTheUnriggedMesh(const Gltf& rigged, const Gltf& plain) {
  // Today's bytes first, the skin data after them.
  ASSERT_GT(rigged.bin.size(), plain.bin.size());
  EXPECT_EQ(rigged.bin.compare(0, plain.bin.size(), plain.bin), 0);
  EXPECT_EQ(rigged.json["meshes"].size(), plain.json["meshes"].size());
  for (std::size_t a = 0; a < plain.json["accessors"].size(); ++a)
    EXPECT_EQ(rigged.json["accessors"][a], plain.json["accessors"][a]) << a;
  const glm::dmat4 frame = worldOf(plain.json["nodes"], nodeNamed(plain.json["nodes"], "hair"));

  const auto& nodes = rigged.json["nodes"];
  const auto& roots = rigged.json["scenes"][0]["nodes"];
  int skinned = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (!nodes[n].contains("skin")) continue;
    ++skinned;
    // A root node without a transform (no NODE_SKINNED_MESH_NON_ROOT).
    EXPECT_NE(std::find(roots.begin(), roots.end(), n), roots.end()) << nodes[n]["name"];
    for (const char* key : {"matrix", "translation", "rotation", "scale"})
      EXPECT_FALSE(nodes[n].contains(key)) << nodes[n]["name"] << " " << key;
    const auto& skin = rigged.json["skins"][nodes[n]["skin"].get<int>()];
    EXPECT_EQ(skin["skeleton"], nodeNamed(nodes, "head"));
    // Joint world times inverse bind matrix: exactly the unrigged frame, for every joint.
    std::vector<glm::dmat4> skinning;
    for (std::size_t j = 0; j < skin["joints"].size(); ++j) {
      glm::dmat4 ibm;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          ibm[c][r] = element(rigged, skin["inverseBindMatrices"], j, 4 * c + r);
      skinning.push_back(worldOf(nodes, skin["joints"][j]) * ibm);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          EXPECT_EQ(skinning.back()[c][r], frame[c][r]) << nodes[n]["name"] << " joint " << j;
    }
    const auto& attributes =
        rigged.json["meshes"][nodes[n]["mesh"].get<int>()]["primitives"][0]["attributes"];
    const int position = attributes["POSITION"], joints = attributes["JOINTS_0"],
              weights = attributes["WEIGHTS_0"];
    const std::size_t count = rigged.json["accessors"][position]["count"];
    ASSERT_EQ(rigged.json["accessors"][joints]["count"], count);
    double worst = 0;
    for (std::size_t v = 0; v < count; ++v) {
      const glm::dvec4 p(element(rigged, position, v, 0), element(rigged, position, v, 1),
                         element(rigged, position, v, 2), 1.0);
      glm::dvec4 posed(0.0);
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        const double w = element(rigged, weights, v, k);
        const auto j = static_cast<std::size_t>(element(rigged, joints, v, k));
        ASSERT_LT(j, skinning.size());
        posed += w * (skinning[j] * p);
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-7);
      const glm::dvec4 today = frame * p;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(posed[k] - today[k]));
    }
    // Only the float weights' sum (1 within 6e-8) separates them: far below a micrometre.
    EXPECT_LT(worst, 1e-9) << nodes[n]["name"];
  }
  EXPECT_EQ(skinned, 2);
}

} // namespace

TEST_F(SceneRigExport, GltfRestPoseIsTheUnriggedMesh) {
  const HairMesh mesh = sweptPair();
  const SceneRig rig = handRig(mesh);
  tuft::vtk::HairFileOptions options;
  options.projectName = "bob";
  tuft::vtk::writeHair(mesh, path("plain.gltf"), options);
  options.rig = &rig;
  tuft::vtk::writeHair(mesh, path("rigged.gltf"), options);
  const Gltf rigged = readGltf(path("rigged.gltf"));
  expectRestPoseIsTheUnriggedMesh(rigged, readGltf(path("plain.gltf")));

  // The nodes: the root with the head joint, its chains, the skinned tufts at the root.
  std::vector<std::string> names;
  for (const auto& n : rigged.json["nodes"]) names.push_back(n["name"]);
  EXPECT_EQ(names,
            (std::vector<std::string>{"bob", "head", "tuft 7 joint 0", "tuft 7 joint 1",
                                      "tuft 7 joint 2", "tuft 7 joint 3", "tuft 9 joint 0",
                                      "tuft 9 joint 1", "tuft 9 joint 2", "tuft 7", "tuft 9"}));
  EXPECT_EQ(rigged.json["scenes"][0]["nodes"], nlohmann::json({0, 9, 10}));
  EXPECT_EQ(rigged.json["nodes"][1]["children"], nlohmann::json({2, 6}));
  // H = (0.25, -0.5, 0.75) cm -> (0.0025, 0.0075, 0.005) m, as floats; joint 0 of tuft 7 at
  // (0, 0, 1) cm -> (0, 0.01, 0) m, translated from the head.
  const auto& head = rigged.json["nodes"][1]["translation"];
  EXPECT_EQ(head, nlohmann::json({double(0.0025f), double(0.0075f), double(0.005f)}));
  EXPECT_EQ(rigged.json["nodes"][2]["translation"],
            nlohmann::json(
                {0.0 - double(0.0025f), double(0.01f) - double(0.0075f), 0.0 - double(0.005f)}));
  EXPECT_EQ(rigged.json["skins"].size(), 2u);
  EXPECT_EQ(rigged.json["skins"][0]["joints"], nlohmann::json({2, 3, 4, 5}));
  // A rig uses no extension: the ones used are those of the unrigged file (Assimp's).
  EXPECT_EQ(rigged.json.value("extensionsUsed", nlohmann::json()),
            readGltf(path("plain.gltf")).json.value("extensionsUsed", nlohmann::json()));
}

TEST_F(SceneRigExport, GlbWithTheHeadRestPoseIsTheUnriggedMesh) {
  const HairMesh mesh = sweptPair();
  const SceneRig rig = handRig(mesh);
  const tuft::HeadMesh headMesh = tetrahedron();
  tuft::vtk::HairFileOptions options;
  options.head = &headMesh;
  tuft::vtk::writeHair(mesh, path("plain.glb"), options);
  options.rig = &rig;
  tuft::vtk::writeHair(mesh, path("rigged.glb"), options);
  const Gltf plain = readGltf(path("plain.glb"));
  const Gltf rigged = readGltf(path("rigged.glb"));
  expectRestPoseIsTheUnriggedMesh(rigged, plain);
  // The header's length is the file's.
  const std::string bytes = tuft::test::readFile(path("rigged.glb"));
  std::uint32_t length;
  std::memcpy(&length, bytes.data() + 8, 4);
  EXPECT_EQ(length, bytes.size());
  // The head's mesh hangs under the head joint, where the unrigged file has it.
  const auto& nodes = rigged.json["nodes"];
  const int headMeshNode = nodeNamed(nodes, "head mesh");
  ASSERT_GE(headMeshNode, 0);
  EXPECT_NE(std::find(nodes[1]["children"].begin(), nodes[1]["children"].end(), headMeshNode),
            nodes[1]["children"].end());
  const glm::dmat4 world = worldOf(nodes, headMeshNode);
  const glm::dmat4 today = worldOf(plain.json["nodes"], nodeNamed(plain.json["nodes"], "head"));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(world[c][r], today[c][r], 1e-12) << c << r;
}

TEST_F(SceneRigExport, SpringBonesAreVrmcSpringBone10) {
  const HairMesh mesh = sweptPair();
  SceneRig rig = handRig(mesh);
  tuft::SpringRig springs;
  springs.headJoint = rig.headJoint;
  for (const tuft::TuftRig& chain : rig.chains) {
    tuft::SpringChain c;
    c.tuftId = chain.tuftId;
    for (const tuft::RigJoint& j : chain.joints) {
      c.rest.push_back(j.position);
      c.hitRadius.push_back(2 * j.radius);
    }
    c.settings.stiffness = chain.tuftId == 7 ? 1.5 : 0.5;
    c.settings.gravityPower = 0.25;
    c.settings.dragForce = 0.375;
    springs.chains.push_back(c);
  }
  springs.colliders.spheres.push_back({{0.25, -0.5, 2.75}, 8});
  springs.colliders.capsules.push_back({{0.25, -0.5, 0.75}, {0.25, 1.5, -9.25}, 3});
  rig.springBones = springs;
  tuft::vtk::HairFileOptions options;
  options.rig = &rig;
  tuft::vtk::writeHair(mesh, path("springs.glb"), options);
  const nlohmann::json gltf = readGltf(path("springs.glb")).json;

  // VRMC_springBone added to the extensions Assimp's writer uses, once.
  const auto& used = gltf["extensionsUsed"];
  EXPECT_EQ(std::count(used.begin(), used.end(), "VRMC_springBone"), 1);
  EXPECT_FALSE(gltf.contains("extensionsRequired") &&
               std::count(gltf["extensionsRequired"].begin(), gltf["extensionsRequired"].end(),
                          "VRMC_springBone") > 0);
  const auto& ext = gltf["extensions"]["VRMC_springBone"];
  EXPECT_EQ(ext["specVersion"], "1.0");
  // In the head node's space (node 1), metres, Y up: (0, 2, 0) cm from H is (0, 0.02, 0) m.
  ASSERT_EQ(ext["colliders"].size(), 2u);
  EXPECT_EQ(ext["colliders"][0]["node"], 1);
  const auto& sphere = ext["colliders"][0]["shape"]["sphere"];
  EXPECT_NEAR(sphere["offset"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(sphere["offset"][1].get<double>(), 0.02, 1e-9);
  EXPECT_NEAR(sphere["offset"][2].get<double>(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(sphere["radius"].get<double>(), 0.08);
  // Capsule from H to 2 cm back (+Y in the model: -Z in glTF) and 10 cm down.
  const auto& capsule = ext["colliders"][1]["shape"]["capsule"];
  EXPECT_EQ(ext["colliders"][1]["node"], 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(capsule["offset"][k].get<double>(), 0.0, 1e-9) << k;
  EXPECT_NEAR(capsule["tail"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(capsule["tail"][1].get<double>(), -0.1, 1e-9);
  EXPECT_NEAR(capsule["tail"][2].get<double>(), -0.02, 1e-9);
  EXPECT_DOUBLE_EQ(capsule["radius"].get<double>(), 0.03);
  EXPECT_EQ(ext["colliderGroups"], nlohmann::json::parse(R"([{"name":"head","colliders":[0,1]}])"));

  ASSERT_EQ(ext["springs"].size(), 2u);
  const auto& spring = ext["springs"][0];
  EXPECT_EQ(spring["name"], "tuft 7");
  EXPECT_EQ(spring["colliderGroups"], nlohmann::json::array({0}));
  ASSERT_EQ(spring["joints"].size(), 4u); // the chain with its tail joint
  const auto& joints = gltf["skins"][0]["joints"];
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& j = spring["joints"][k];
    EXPECT_EQ(j["node"], joints[k]);
    EXPECT_DOUBLE_EQ(j["hitRadius"].get<double>(), 0.004); // 2 * 0.2 cm
    EXPECT_EQ(j["stiffness"], 1.5);
    EXPECT_EQ(j["gravityPower"], 0.25);
    EXPECT_EQ(j["dragForce"], 0.375);
    EXPECT_EQ(j["gravityDir"], nlohmann::json({0.0, -1.0, 0.0})); // (0, 0, -1) Z up
  }
  EXPECT_EQ(ext["springs"][1]["joints"][0]["stiffness"], 0.5);
}

TEST_F(SceneRigExport, FormatsWithoutSkinsRefuseARig) {
  const HairMesh mesh = sweptPair();
  SceneRig rig = handRig(mesh);
  tuft::vtk::HairFileOptions options;
  options.rig = &rig;
  EXPECT_THROW(tuft::vtk::writeHair(mesh, path("hair.obj"), options), tuft::InvalidInput);
  tuft::vtk::writeHair(mesh, path("hair.fbx"), options); // skins, through Assimp's bones
  rig.springBones = tuft::SpringRig{};
  EXPECT_THROW(tuft::vtk::writeHair(mesh, path("springs.fbx"), options), tuft::InvalidInput);
  EXPECT_EQ(tuft::test::listDir(temp_.path()), (std::vector<std::string>{"hair.fbx"}));
}

TEST_F(SceneRigExport, WeightsOutsideTheChainAreRefused) {
  const HairMesh mesh = sweptPair();
  SceneRig rig = handRig(mesh);
  rig.weights[3].joints[1] = 4; // tuft 7 has joints 0..3
  tuft::vtk::HairFileOptions options;
  options.rig = &rig;
  EXPECT_THROW(tuft::vtk::writeHair(mesh, path("hair.glb"), options), tuft::InvalidInput);
  rig = handRig(mesh);
  rig.weights.pop_back();
  EXPECT_THROW(tuft::vtk::writeHair(mesh, path("hair.glb"), options), tuft::InvalidInput);
  EXPECT_TRUE(tuft::test::listDir(temp_.path()).empty());
}
