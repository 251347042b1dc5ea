// Heads by name and by reference (tuft/vtk/head_io.h, data/heads/README.md): the data folder,
// the builtin heads and their metadata, the bundled mannequin's shape, loadHead with its
// transform and references, and headToPolyData.
#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include "files.h"
#include "head_files.h"
#include "mesh_checks.h"
#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using tuft::HeadMesh;
using tuft::InvalidInput;
using tuft::Vec3;

using tuft::test::contains;
using tuft::test::invalidInputMessage;
using tuft::test::ScopedEnv;
using tuft::test::signedVolume6;
using tuft::test::TempDir;
using tuft::test::writeMesh;

namespace {

// The shared plain-file writer, by the name these tests use.
const auto writeText = tuft::test::writeFile;

} // namespace

// --- data directory and builtin heads -------------------------------------------------------

TEST(DataDirectory, EnvironmentOverridesTheDefault) {
  {
    ScopedEnv env("TUFT_DATA_DIR", "/somewhere/else");
    EXPECT_EQ(tuft::vtk::dataDirectory(), "/somewhere/else");
  }
  {
    ScopedEnv env("TUFT_DATA_DIR", "");
    EXPECT_EQ(fs::weakly_canonical(tuft::vtk::dataDirectory()),
              fs::weakly_canonical(TUFT_TEST_DATA_DIR));
  }
}

TEST(BuiltinHeads, ListsPlyFilesWithMetadata) {
  TempDir dir;
  fs::create_directories(dir.path() / "heads");
  writeMesh(tuft::test::icosphere(1, 9.0), dir.file("heads/ball.ply"));
  writeText(dir.file("heads/ball.json"), R"({"name": "ball", "center": [0, 0, 1.5]})");
  writeMesh(tuft::test::icosphere(1, 9.0), dir.file("heads/orphan.ply")); // no .json
  writeMesh(tuft::test::box(), dir.file("heads/a_box.ply"));
  writeText(dir.file("heads/a_box.json"), R"({"center": [0, 0, 0], "up": "+y", "front": "+z"})");
  ScopedEnv env("TUFT_DATA_DIR", dir.path().string());
  EXPECT_EQ(tuft::vtk::builtinHeads(), (std::vector<std::string>{"a_box", "ball"}));
  const HeadMesh ball = tuft::vtk::loadBuiltinHead("ball");
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.center, Vec3(0, 0, 1.5));
  EXPECT_EQ(ball.triangles.size(), 80u);
  // The metadata's axes rotate the mesh and its H alike.
  const HeadMesh box = tuft::vtk::loadBuiltinHead("a_box");
  EXPECT_EQ(box.vertices[7], Vec3(1, -1, 1));
  EXPECT_EQ(invalidInputMessage([] { tuft::vtk::loadBuiltinHead("orphan"); }),
            "head \"orphan\": no such builtin head (available: a_box, ball)");
  writeText(dir.file("heads/ball.json"), R"({"name": "ball"})");
  EXPECT_EQ(invalidInputMessage([] { tuft::vtk::loadBuiltinHead("ball"); }),
            dir.file("heads/ball.json") + ": center: expected an array of 3 numbers");
  writeText(dir.file("heads/ball.json"), R"({"center": [0, 0, )");
  EXPECT_TRUE(contains(invalidInputMessage([] { tuft::vtk::loadBuiltinHead("ball"); }),
                       dir.file("heads/ball.json") + ": not valid JSON"));
}

TEST(BuiltinHeads, UnknownNameListsTheAvailableOnes) {
  ScopedEnv env("TUFT_DATA_DIR", TUFT_TEST_DATA_DIR);
  EXPECT_EQ(invalidInputMessage([] { tuft::vtk::loadBuiltinHead("robot"); }),
            "head \"robot\": no such builtin head (available: mannequin)");
}

namespace {

const HeadMesh& mannequin() {
  static const HeadMesh head = [] {
    ScopedEnv env("TUFT_DATA_DIR", TUFT_TEST_DATA_DIR);
    return tuft::vtk::loadBuiltinHead("mannequin");
  }();
  return head;
}

} // namespace

TEST(Mannequin, LoadsWithItsMetadata) {
  const HeadMesh& head = mannequin();
  std::ifstream in(std::string(TUFT_TEST_DATA_DIR) + "/heads/mannequin.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  EXPECT_GE(head.triangles.size(), 20000u);
  EXPECT_EQ(head.triangles.size(), meta.at("triangles").get<std::size_t>());
  EXPECT_EQ(head.vertices.size(), meta.at("vertices").get<std::size_t>());
  EXPECT_EQ(meta.at("units"), "cm");
  EXPECT_EQ(meta.at("up"), "+z");
  EXPECT_EQ(meta.at("front"), "-y");
  EXPECT_EQ(head.center, Vec3(0.0));
  EXPECT_NO_THROW(tuft::validateHead(head, "mannequin"));
  // Closed and genus 0: V - E + F = 2 with E = 3F / 2.
  EXPECT_EQ(2 * head.vertices.size(), head.triangles.size() + 4);
}

TEST(Mannequin, HasTheDocumentedShape) {
  const tuft::Bounds b = tuft::headBounds(mannequin());
  // Cranium radius about 9-10 cm above H; neck cut flat at z = -22; face towards -Y.
  EXPECT_NEAR(b.max.z, 9.2, 0.3);
  EXPECT_NEAR(b.min.z, -22.0, 1e-3);
  EXPECT_LT(b.min.y, -11.0); // the nose
  EXPECT_GT(b.max.y, 9.0);   // the back of the head
  EXPECT_NEAR(b.min.x, -b.max.x, 0.01);
  // The flat cut: a disc of vertices exactly on z = -22 (float precision), none below it.
  int onCut = 0;
  for (const Vec3& v : mannequin().vertices) {
    EXPECT_GE(v.z, -22.0 - 1e-6);
    if (std::abs(v.z + 22.0) < 1e-6) ++onCut;
  }
  EXPECT_GT(onCut, 100);
}

TEST(Mannequin, HIsInsideTheCranium) {
  const tuft::HeadSurface surface(mannequin());
  const auto top = surface.scalpPoint(Vec3(0, 0, 1));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->point.z, tuft::headBounds(mannequin()).max.z, 0.01);
  EXPECT_GT(top->normal.z, 0.99);
  // Every direction of the upper hemisphere leaves the cranium 7 to 10.5 cm from H, through
  // an outward-facing triangle; and the surface is crossed an odd number of times (H inside).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 300; ++i) {
    Vec3 dir(g(rng), g(rng), std::abs(g(rng)));
    dir = glm::normalize(dir);
    const auto hit = surface.scalpPoint(dir);
    ASSERT_TRUE(hit) << i;
    EXPECT_GT(hit->distance, 7.0);
    EXPECT_LT(hit->distance, 10.5);
    EXPECT_GT(glm::dot(hit->normal, dir), 0.0);
    int crossings = 0;
    Vec3 origin(0.0);
    while (auto next = surface.firstHit(origin, dir)) {
      ++crossings;
      origin = next->point + 1e-7 * dir;
      ASSERT_LT(crossings, 20);
    }
    EXPECT_EQ(crossings % 2, 1) << i;
  }
}

TEST(Mannequin, FittedCraniumAgreesWithTheStoredH) {
  // What an imported copy of the mannequin would get as H lies within 1 cm of the real one.
  const Vec3 fitted = tuft::fitCraniumCenter(mannequin());
  EXPECT_LT(glm::length(fitted - mannequin().center), 1.0);
}

TEST(Mannequin, IsClosedAnd2Manifold) {
  const HeadMesh& head = mannequin();
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  Mesh mesh;
  std::vector<Mesh::VertexHandle> handles;
  for (const Vec3& v : head.vertices)
    handles.push_back(mesh.add_vertex(
        Mesh::Point(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z))));
  std::size_t rejected = 0;
  for (const auto& t : head.triangles) {
    // add_face refuses a face that would make an edge or vertex non-manifold (or flip it).
    if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) ++rejected;
  }
  EXPECT_EQ(rejected, 0u);
  EXPECT_EQ(mesh.n_faces(), head.triangles.size());
  std::size_t boundaryEdges = 0, nonManifoldVertices = 0, isolated = 0;
  for (const auto e : mesh.edges())
    if (mesh.is_boundary(e)) ++boundaryEdges;
  for (const auto v : mesh.vertices()) {
    if (!mesh.is_manifold(v)) ++nonManifoldVertices;
    if (mesh.is_isolated(v)) ++isolated;
  }
  EXPECT_EQ(boundaryEdges, 0u);
  EXPECT_EQ(nonManifoldVertices, 0u);
  EXPECT_EQ(isolated, 0u);
  EXPECT_EQ(mesh.n_edges() * 2, mesh.n_faces() * 3);
}

TEST(Mannequin, IsOutwardOriented) {
  EXPECT_GT(signedVolume6(mannequin()), 0.0);
  // Volume of a head and neck: a few litres (cm^3).
  const double litres = signedVolume6(mannequin()) / 6.0 / 1000.0;
  EXPECT_GT(litres, 3.0);
  EXPECT_LT(litres, 6.0);
}

// --- loadHead -------------------------------------------------------------------------------

TEST(LoadHead, DefaultIsTheBuiltinMannequin) {
  ScopedEnv env("TUFT_DATA_DIR", TUFT_TEST_DATA_DIR);
  const HeadMesh head = tuft::vtk::loadHead(tuft::HeadReference{}, "");
  EXPECT_EQ(head.name, "mannequin");
  EXPECT_EQ(head.vertices, mannequin().vertices);
  EXPECT_EQ(head.triangles, mannequin().triangles);
  EXPECT_EQ(head.center, Vec3(0.0));
}

TEST(LoadHead, TransformMovesVerticesAndTheStoredCentre) {
  ScopedEnv env("TUFT_DATA_DIR", TUFT_TEST_DATA_DIR);
  tuft::HeadReference ref;
  ref.transform = {2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3, 0, 0, 0, 1}; // scale 2, then move
  const HeadMesh head = tuft::vtk::loadHead(ref, "");
  EXPECT_EQ(head.center, Vec3(1, 2, 3));
  EXPECT_EQ(head.vertices[10], 2.0 * mannequin().vertices[10] + Vec3(1, 2, 3));
  ref.center = Vec3(0.5, 0.25, 4);
  EXPECT_EQ(tuft::vtk::loadHead(ref, "").center, Vec3(0.5, 0.25, 4));
}

TEST(LoadHead, FileRelativeToTheProjectIsOrientedAndFitted) {
  TempDir dir;
  // An icosphere "cranium" in a Y-up file, the face looking along +Z, centred at (1, 5, -2).
  HeadMesh ball = tuft::test::icosphere(3, 9.0, Vec3(1, 5, -2));
  fs::create_directories(dir.path() / "meshes");
  writeMesh(ball, dir.file("meshes/ball.vtp")); // VTP keeps doubles: an exact fit
  tuft::HeadReference ref;
  ref.builtin.clear();
  ref.path = "meshes/ball.vtp";
  ref.up = "+y";
  ref.front = "+z";
  const HeadMesh head = tuft::vtk::loadHead(ref, dir.path().string());
  EXPECT_EQ(head.name, dir.file("meshes/ball.vtp"));
  EXPECT_NEAR(glm::length(head.center - Vec3(1, 2, 5)), 0.0, 1e-9);
  // A mirroring transform keeps the triangles outward.
  ref.transform = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  HeadMesh mirrored = tuft::vtk::loadHead(ref, dir.path().string());
  EXPECT_NEAR(glm::length(mirrored.center - Vec3(-1, 2, 5)), 0.0, 1e-9);
  for (Vec3& v : mirrored.vertices) v -= mirrored.center;
  EXPECT_GT(signedVolume6(mirrored), 0.0);
}

TEST(LoadHead, BadReferencesAreNamed) {
  TempDir dir;
  tuft::HeadReference ref;
  ref.up = "up";
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::loadHead(ref, ""); }),
            "head.up: \"up\" is not an axis (expected one of +x, -x, +y, -y, +z, -z)");
  ref.up = "+z";
  ref.front = "+z";
  EXPECT_TRUE(contains(invalidInputMessage([&] { tuft::vtk::loadHead(ref, ""); }), "parallel"));
  ref = tuft::HeadReference{};
  ref.builtin.clear();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::loadHead(ref, ""); }),
            "head: neither a builtin name nor a path is set");
  ref.path = "missing.obj";
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::loadHead(ref, dir.path().string()); }),
            dir.file("missing.obj") + ": no such file");
  ScopedEnv env("TUFT_DATA_DIR", TUFT_TEST_DATA_DIR);
  ref = tuft::HeadReference{};
  ref.transform[15] = 2;
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::loadHead(ref, ""); }),
            "head.transform: the last row must be 0 0 0 1 (an affine transform)");
  ref.transform = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::loadHead(ref, ""); }),
            "head.transform: the matrix is singular");
}

// --- headToPolyData -------------------------------------------------------------------------

TEST(HeadToPolyData, PointsTrianglesAndOutwardNormals) {
  const Vec3 c(1, 2, 3);
  const HeadMesh sphere = tuft::test::icosphere(2, 2.0, c);
  vtkSmartPointer<vtkPolyData> data = tuft::vtk::headToPolyData(sphere);
  EXPECT_EQ(data->GetNumberOfPoints(), 162);
  EXPECT_EQ(data->GetNumberOfPolys(), 320);
  EXPECT_EQ(data->GetNumberOfCells(), 320);
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    const double* n = normals->GetTuple3(i);
    const Vec3 normal(n[0], n[1], n[2]);
    EXPECT_NEAR(glm::length(normal), 1.0, 1e-12);
    const Vec3 radial = glm::normalize(sphere.vertices[static_cast<std::size_t>(i)] - c);
    EXPECT_GT(glm::dot(normal, radial), 0.99);
  }
  double p[3];
  data->GetPoint(5, p);
  EXPECT_EQ(Vec3(p[0], p[1], p[2]), sphere.vertices[5]);
  HeadMesh empty;
  EXPECT_THROW(tuft::vtk::headToPolyData(empty), InvalidInput);
}
