// glTF and FBX through Assimp (scene_export.h), and the head written with the hair: the node
// layout, materials, seam copies and buffers in the written files, the FBX structure readers
// need, the head merged with TuftId -1 into the VTK formats, and nothing left behind on failure.
// That other programs read these files back is proved by tests/interop.

#include "tuft/error.h"
#include "tuft/sweep.h"
#include "tuft/vtk/scene_export.h"
#include "tuft/vtk/writers.h"

#include "files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using tuft::HairMesh;

namespace {

constexpr tuft::Color kRed{200, 30, 40};
constexpr tuft::Color kGreen{20, 180, 60};
// The .bin of "hair.gltf": named by 16 hex digits of its content's hash (scene_export.h).
const std::regex kBinName("hair\\.[0-9a-f]{16}\\.bin");

// Two swept tufts, 5 sides, 2 uniform samples per segment: tuft 7 (3 control points, so 5
// rings: 27 vertices) and tuft 9 (2 control points, 3 rings: 17 vertices); 80 triangles.
HairMesh sweptPair() {
  tuft::TuftGeometry a;
  a.id = 7;
  a.controlPoints = {{0, 0, 1}, {0, 0, 2}, {0.5, 0, 3}};
  a.maxDiameter = 0.4;
  a.color = kRed;
  tuft::TuftGeometry b;
  b.id = 9;
  b.controlPoints = {{1, 0, 1}, {1, 0, 2}};
  b.maxDiameter = 0.3;
  b.color = kGreen;
  tuft::SweepOptions options;
  options.sides = 5;
  options.minSamplesPerSegment = 2;
  options.maxDepth = 0;
  return tuft::sweepHairstyle({a, b}, {0, 0, 0}, 0.5, options);
}

// A tetrahedron, outward, and a fifth vertex no triangle uses.
tuft::HeadMesh tetrahedron() {
  tuft::HeadMesh head;
  head.name = "tetrahedron";
  head.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 5, 5}};
  head.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return head;
}

float linear(std::uint8_t c) {
  const float v = c / 255.0f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every FBX 7.5 record whose children follow its properties must end in a 25-byte null
// record; returns the number of such lists, or -1 at the first that does not.
long closedChildLists(const std::vector<std::uint8_t>& b, std::size_t at, std::size_t end) {
  long lists = 0;
  auto u64 = [&](std::size_t i) {
    std::uint64_t v = 0;
    for (int k = 7; k >= 0; --k) v = (v << 8) | b[i + k];
    return v;
  };
  while (at < end) {
    const std::uint64_t recordEnd = u64(at);
    if (recordEnd == 0) return lists; // the top-level null record
    if (recordEnd > end || recordEnd <= at) return -1;
    const std::size_t children = at + 25 + b[at + 24] + u64(at + 16);
    if (children < recordEnd) {
      if (recordEnd - children < 25) return -1;
      for (std::size_t i = recordEnd - 25; i < recordEnd; ++i)
        if (b[i] != 0) return -1;
      const long inner = closedChildLists(b, children, recordEnd - 25);
      if (inner < 0) return -1;
      lists += 1 + inner;
    }
    at = recordEnd;
  }
  return lists;
}

class SceneExport : public ::testing::Test {
protected:
  std::string path(const std::string& name) const { return temp_.file(name); }
  std::vector<std::string> entries() const { return tuft::test::listDir(dir_); }
  static nlohmann::json json(const std::string& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
  }
  // The file the .gltf's one buffer names.
  static std::string bufferOf(const std::string& gltf) {
    return json(gltf)["buffers"][0]["uri"].get<std::string>();
  }
  const tuft::test::TempDir temp_{"tuft-scene"};
  const fs::path dir_ = temp_.path();
};

} // namespace

TEST(SceneFormats, ByExtension) {
  EXPECT_EQ(tuft::vtk::sceneFormatFor("a/hair.GLTF"), tuft::vtk::SceneFormat::Gltf);
  EXPECT_EQ(tuft::vtk::sceneFormatFor("hair.glb"), tuft::vtk::SceneFormat::Glb);
  EXPECT_EQ(tuft::vtk::sceneFormatFor("hair.fbx"), tuft::vtk::SceneFormat::Fbx);
  EXPECT_EQ(tuft::vtk::sceneFormatFor("hair.vtp"), std::nullopt);
}

TEST(SceneFormats, OneSeamCopyPerRing) {
  const HairMesh mesh = sweptPair();
  ASSERT_EQ(mesh.vertexCount(), 44u);
  ASSERT_EQ(mesh.triangleCount(), 80u);
  EXPECT_EQ(tuft::vtk::sceneVertexCount(mesh), 44u + 5u + 3u);
}

TEST_F(SceneExport, GltfHasOneNodePerTuftAMaterialPerColourAndItsBin) {
  tuft::vtk::HairFileOptions options;
  options.projectName = "bob";
  options.tuftNames = {"", "fringe"};
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), options);
  const std::vector<std::string> names = entries();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_TRUE(std::regex_match(names[0], kBinName)) << names[0];
  EXPECT_EQ(names[1], "hair.gltf");

  const nlohmann::json gltf = json(path("hair.gltf"));
  std::vector<std::string> nodes;
  for (const auto& n : gltf["nodes"]) nodes.push_back(n["name"]);
  EXPECT_EQ(nodes, (std::vector<std::string>{"bob", "hair", "tuft 7", "tuft 9 fringe"}));
  // Z up, face -Y  ->  Y up, front +Z, and centimetres to metres, on "hair"; glTF matrices
  // are column-major.
  EXPECT_FALSE(gltf["nodes"][0].contains("matrix"));
  const std::vector<double> frame = {0.01, 0, 0, 0, 0, 0, -0.01, 0, 0, 0.01, 0, 0, 0, 0, 0, 1};
  ASSERT_EQ(gltf["nodes"][1]["matrix"].size(), 16u);
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(gltf["nodes"][1]["matrix"][i].get<double>(), frame[i], 1e-9) << i;
  ASSERT_EQ(gltf["materials"].size(), 2u);
  EXPECT_EQ(gltf["materials"][0]["name"], "hair #c81e28");
  EXPECT_EQ(gltf["materials"][1]["name"], "hair #14b43c");
  // White base colour (the default, so absent): COLOR_0 carries the tuft colour.
  EXPECT_FALSE(gltf["materials"][0]["pbrMetallicRoughness"].contains("baseColorFactor"));
  EXPECT_EQ(gltf["materials"][0]["pbrMetallicRoughness"]["metallicFactor"], 0.0);

  ASSERT_EQ(gltf["meshes"].size(), 2u);
  const auto& attributes = gltf["meshes"][0]["primitives"][0]["attributes"];
  for (const char* a : {"POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0"})
    EXPECT_TRUE(attributes.contains(a)) << a;
  const auto& accessors = gltf["accessors"];
  EXPECT_EQ(accessors[attributes["POSITION"].get<int>()]["count"], 27 + 5);
  const auto& uv = accessors[attributes["TEXCOORD_0"].get<int>()];
  EXPECT_EQ(uv["min"][0], 0.0);
  EXPECT_EQ(uv["max"][0], 1.0); // the seam copies
  const auto& color = accessors[attributes["COLOR_0"].get<int>()];
  EXPECT_NEAR(color["max"][0].get<double>(), linear(kRed.r), 1e-6);
  EXPECT_NEAR(color["max"][1].get<double>(), linear(kRed.g), 1e-6);
  const auto& indices = accessors[gltf["meshes"][1]["primitives"][0]["indices"].get<int>()];
  EXPECT_EQ(indices["count"], 3 * 2 * 5 * 3);

  ASSERT_EQ(gltf["buffers"].size(), 1u);
  EXPECT_EQ(gltf["buffers"][0]["uri"], names[0]);
  EXPECT_EQ(gltf["buffers"][0]["byteLength"].get<std::uintmax_t>(), fs::file_size(path(names[0])));
}

TEST_F(SceneExport, GltfAndBinAreReplacedAsAPair) {
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), "bob");
  const std::vector<std::string> first = entries();
  const std::string firstBin = bufferOf(path("hair.gltf"));
  EXPECT_EQ(first, (std::vector<std::string>{firstBin, "hair.gltf"}));
  // The same buffer again: the same name (it is named by its content), nothing more.
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), "bob");
  EXPECT_EQ(entries(), first);
  // Another buffer (the head added): a new .bin, and the old one is gone.
  const tuft::HeadMesh head = tetrahedron();
  tuft::vtk::HairFileOptions options;
  options.head = &head;
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), options);
  const std::string secondBin = bufferOf(path("hair.gltf"));
  EXPECT_NE(secondBin, firstBin);
  EXPECT_EQ(entries(), (std::vector<std::string>{secondBin, "hair.gltf"}));
  EXPECT_EQ(json(path("hair.gltf"))["buffers"][0]["byteLength"].get<std::uintmax_t>(),
            fs::file_size(path(secondBin)));
}

TEST_F(SceneExport, GltfRemovesOnlyTheBinsItWrote) {
  // A .gltf of an earlier version named its buffer "<stem>.bin": replaced, it goes.
  std::ofstream(path("hair.gltf")) << R"({"buffers": [{"byteLength": 3, "uri": "hair.bin"}]})";
  std::ofstream(path("hair.bin")) << "old";
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), "bob");
  EXPECT_EQ(entries(), (std::vector<std::string>{bufferOf(path("hair.gltf")), "hair.gltf"}));
  // A buffer of another name may belong to something else: it stays.
  std::ofstream(path("hair.gltf")) << R"({"buffers": [{"byteLength": 3, "uri": "textures.bin"}]})";
  std::ofstream(path("textures.bin")) << "old";
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), "bob");
  EXPECT_EQ(entries(),
            (std::vector<std::string>{bufferOf(path("hair.gltf")), "hair.gltf", "textures.bin"}));
}

TEST_F(SceneExport, GltfBinNamesAreSafeInAUri) {
  tuft::vtk::writeHair(sweptPair(), path("my hair #2.gltf"), "bob");
  const std::string bin = bufferOf(path("my hair #2.gltf"));
  EXPECT_TRUE(std::regex_match(bin, std::regex("my_hair__2\\.[0-9a-f]{16}\\.bin"))) << bin;
  EXPECT_EQ(entries(), (std::vector<std::string>{"my hair #2.gltf", bin}));
}

TEST_F(SceneExport, GltfThroughASymbolicLinkGoesBesideItsTarget) {
  fs::create_directory(dir_ / "real");
  std::ofstream(path("real/hair.gltf")) << "{}";
  fs::create_symlink("real/hair.gltf", dir_ / "link.gltf");
  tuft::vtk::writeHair(sweptPair(), path("link.gltf"), "bob");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(path("link.gltf"))));
  const std::string bin = bufferOf(path("real/hair.gltf"));
  EXPECT_TRUE(std::regex_match(bin, kBinName)) << bin;
  EXPECT_EQ(entries(), (std::vector<std::string>{"link.gltf", "real"}));
  std::vector<std::string> inReal;
  for (const auto& e : fs::directory_iterator(dir_ / "real")) inReal.push_back(e.path().filename());
  std::sort(inReal.begin(), inReal.end());
  EXPECT_EQ(inReal, (std::vector<std::string>{bin, "hair.gltf"}));
}

TEST_F(SceneExport, GltfWithTheHeadAsItsOwnNode) {
  const tuft::HeadMesh head = tetrahedron();
  tuft::vtk::HairFileOptions options;
  options.head = &head;
  tuft::vtk::writeHair(sweptPair(), path("with-head.gltf"), options);
  const nlohmann::json gltf = json(path("with-head.gltf"));
  ASSERT_EQ(gltf["nodes"].size(), 5u);
  EXPECT_EQ(gltf["nodes"][0]["name"], "hairstyle");
  EXPECT_EQ(gltf["nodes"][4]["name"], "head");
  EXPECT_EQ(gltf["nodes"][0]["children"], nlohmann::json({1, 4}));
  const auto& skin = gltf["materials"].back();
  EXPECT_EQ(skin["name"], "skin");
  EXPECT_NEAR(skin["pbrMetallicRoughness"]["baseColorFactor"][1].get<double>(),
              linear(tuft::vtk::kHeadColor.g), 1e-6);
  const auto& primitive = gltf["meshes"][gltf["nodes"][4]["mesh"].get<int>()]["primitives"][0];
  EXPECT_EQ(primitive["attributes"].size(), 2u); // POSITION and NORMAL
  // The vertex no triangle uses is left out: Assimp's glTF writer joins the faces' vertices.
  EXPECT_EQ(gltf["accessors"][primitive["attributes"]["POSITION"].get<int>()]["count"], 4);
  EXPECT_EQ(gltf["accessors"][primitive["indices"].get<int>()]["count"], 12);
}

TEST_F(SceneExport, GlbIsOneBinaryFile) {
  tuft::vtk::writeHair(sweptPair(), path("hair.glb"), "bob");
  EXPECT_EQ(entries(), (std::vector<std::string>{"hair.glb"}));
  const std::vector<std::uint8_t> b = bytesOf(path("hair.glb"));
  ASSERT_GE(b.size(), 12u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "glTF");
  EXPECT_EQ(b[4], 2); // version 2
  const std::uint32_t length = b[8] | b[9] << 8 | b[10] << 16 | std::uint32_t(b[11]) << 24;
  EXPECT_EQ(length, b.size());
}

TEST_F(SceneExport, FbxClosesEveryChildListWithANullRecord) {
  const tuft::HeadMesh head = tetrahedron();
  tuft::vtk::HairFileOptions options;
  options.head = &head;
  tuft::vtk::writeHair(sweptPair(), path("hair.fbx"), options);
  EXPECT_EQ(entries(), (std::vector<std::string>{"hair.fbx"}));
  const std::vector<std::uint8_t> b = bytesOf(path("hair.fbx"));
  ASSERT_GE(b.size(), 27u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 20), "Kaydara FBX Binary  ");
  EXPECT_EQ(b[23] | b[24] << 8, 7500);
  // The header extension, settings, documents, definitions, objects (geometry, materials,
  // models with their properties) and connections all have children.
  EXPECT_GT(closedChildLists(b, 27, b.size()), 20);
  EXPECT_EQ(b.size() % 16, 0u); // the footer keeps the file 16-byte aligned
}

TEST_F(SceneExport, VtpWithTheHeadMergedAsTuftMinusOne) {
  const tuft::HeadMesh head = tetrahedron();
  tuft::vtk::HairFileOptions options;
  options.head = &head;
  tuft::vtk::writeHair(sweptPair(), path("with-head.vtp"), options);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path("with-head.vtp").c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPoints(), 44 + 5);
  EXPECT_EQ(pd->GetNumberOfPolys(), 80 + 4);
  vtkDataArray* cellIds = pd->GetCellData()->GetArray("TuftId");
  ASSERT_NE(cellIds, nullptr);
  EXPECT_EQ(cellIds->GetComponent(79, 0), 9);
  for (vtkIdType c = 80; c < 84; ++c) EXPECT_EQ(cellIds->GetComponent(c, 0), -1);
  vtkDataArray* colors = pd->GetPointData()->GetArray("Colors");
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetComponent(44, 0), tuft::vtk::kHeadColor.r);
  EXPECT_EQ(colors->GetComponent(44, 1), tuft::vtk::kHeadColor.g);
  EXPECT_EQ(colors->GetComponent(44, 2), tuft::vtk::kHeadColor.b);
  EXPECT_EQ(pd->GetPointData()->GetArray("Radius")->GetComponent(45, 0), 0.0);
  EXPECT_EQ(pd->GetPointData()->GetArray("TuftId")->GetComponent(48, 0), -1);
}

TEST(HeadAsHairMesh, AreaWeightedUnitNormals) {
  const HairMesh m = tuft::vtk::headAsHairMesh(tetrahedron());
  ASSERT_EQ(m.vertexCount(), 5u);
  ASSERT_EQ(m.triangleCount(), 4u);
  ASSERT_EQ(m.tufts.size(), 1u);
  EXPECT_EQ(m.tufts[0].tuftId, tuft::vtk::kHeadTuftId);
  EXPECT_EQ(m.tufts[0].color, tuft::vtk::kHeadColor);
  // Vertex 0 touches the three axis faces (area 1/2 each): the normal is -(1, 1, 1)/sqrt(3).
  const float k = -1.0f / std::sqrt(3.0f);
  EXPECT_NEAR(m.normals[0].x, k, 1e-6f);
  EXPECT_NEAR(m.normals[0].y, k, 1e-6f);
  EXPECT_NEAR(m.normals[0].z, k, 1e-6f);
  EXPECT_EQ(m.normals[4], glm::vec3(0, 0, 1)); // touches no triangle
  EXPECT_EQ(m.vertexTuft[3], -1);
  EXPECT_EQ(m.triangleTuft[3], -1);
}

TEST_F(SceneExport, ATriangleOutsideEveryTuftIsRejected) {
  HairMesh mesh = sweptPair();
  mesh.tufts.pop_back(); // tuft 9's triangles now lie in no range
  try {
    tuft::vtk::writeHair(mesh, path("hair.glb"), "bob");
    FAIL() << "no error";
  } catch (const tuft::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "triangle 50 lies in no tuft range");
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(SceneExport, FailuresLeaveTheFolderAsItWas) {
  tuft::vtk::writeHair(sweptPair(), path("hair.gltf"), "bob");
  const std::vector<std::uint8_t> before = bytesOf(path("hair.gltf"));
  HairMesh broken = sweptPair();
  broken.triangles[0] = 1000;
  EXPECT_THROW(tuft::vtk::writeHair(broken, path("hair.gltf"), "bob"), tuft::InvalidInput);
  EXPECT_EQ(bytesOf(path("hair.gltf")), before);
  EXPECT_THROW(tuft::vtk::writeHair(sweptPair(), path("missing/hair.fbx"), "bob"), tuft::IoError);
  EXPECT_EQ(entries(), (std::vector<std::string>{bufferOf(path("hair.gltf")), "hair.gltf"}));
}
