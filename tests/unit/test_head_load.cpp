// The head a project refers to, after its file is read (tuft/head_load.h): the transform (a
// mirror reverses the triangles), the bundled heads' metadata and its errors, H given, stored
// or fitted. The reader is a callback here, giving a box or an icosphere for any path.
#include "tuft/error.h"
#include "tuft/head_load.h"

#include "files.h"
#include "messages.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

// A reader that hands out `mesh` (renamed after the path, H at the origin as a file has none)
// and remembers the paths it was asked for.
struct FakeReader {
  HeadMesh mesh;
  std::vector<std::string> paths;
  HeadFileReader reader() {
    return [this](const std::string& path) {
      paths.push_back(path);
      HeadMesh m = mesh;
      m.name = path;
      m.center = Vec3(0.0);
      return m;
    };
  }
};

const std::array<double, 16> kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// ---------------------------------------------------------------------------------------------
// The transform

TEST(HeadTransform, MirrorReversesTheTrianglesAndKeepsThemOutward) {
  const HeadMesh before = box(Vec3(0.0), Vec3(1, 2, 3));
  HeadMesh head = before;
  head.center = Vec3(1, 1, 1);
  // x -> 4 - x: a mirror (determinant -1) and a shift.
  transformHead(head, {-1, 0, 0, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, false);
  ASSERT_EQ(head.vertices.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(head.vertices[i],
              Vec3(4 - before.vertices[i].x, before.vertices[i].y, before.vertices[i].z))
        << i;
  ASSERT_EQ(head.triangles.size(), before.triangles.size());
  for (std::size_t i = 0; i < head.triangles.size(); ++i) {
    const auto& t = before.triangles[i];
    EXPECT_EQ(head.triangles[i], (std::array<std::uint32_t, 3>{t[0], t[2], t[1]})) << i;
  }
  EXPECT_EQ(head.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  // Still outward: the box's volume (1 x 2 x 3) stays positive.
  EXPECT_EQ(signedVolume6(head), 36.0);
  EXPECT_EQ(signedVolume6(before), 36.0);
  EXPECT_EQ(head.center, Vec3(1, 1, 1)); // not moved unless asked

  transformHead(head, {-1, 0, 0, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, true);
  EXPECT_EQ(head.center, Vec3(3, 1, 1));
  EXPECT_EQ(head.triangles, before.triangles); // mirrored twice: as it was
  EXPECT_EQ(head.vertices, before.vertices);
}

TEST(HeadTransform, ScalingAndTurningKeepTheTriangles) {
  const HeadMesh before = box();
  HeadMesh head = before;
  head.center = Vec3(1, 2, 3);
  // A quarter turn about z (x -> -y, y -> x), scaled by 2, shifted up by 5.
  transformHead(head, {0, -2, 0, 0, 2, 0, 0, 0, 0, 0, 2, 5, 0, 0, 0, 1}, true);
  EXPECT_EQ(head.triangles, before.triangles);
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec3& p = before.vertices[i];
    EXPECT_EQ(head.vertices[i], Vec3(-2 * p.y, 2 * p.x, 2 * p.z + 5)) << i;
  }
  EXPECT_EQ(head.center, Vec3(-4, 2, 11));
  EXPECT_EQ(signedVolume6(head), 8 * signedVolume6(before));
}

TEST(HeadTransform, BadMatricesAreRefusedAndLeaveTheMesh) {
  const HeadMesh before = box();
  struct Case {
    std::array<double, 16> m;
    const char* message;
  };
  std::array<double, 16> notFinite = kIdentity;
  notFinite[3] = std::nan("");
  std::array<double, 16> projective = kIdentity;
  projective[14] = 0.5;
  std::array<double, 16> singular = kIdentity;
  singular[10] = 0; // flattens z
  for (const Case& c : {Case{notFinite, "head.transform: an entry is not finite"},
                        Case{projective, "head.transform: the last row must be 0 0 0 1 (an "
                                         "affine transform)"},
                        Case{singular, "head.transform: the matrix is singular"}}) {
    HeadMesh head = before;
    EXPECT_EQ(invalidInputMessage([&] { transformHead(head, c.m, true); }), c.message);
    EXPECT_EQ(head.vertices, before.vertices);
    EXPECT_EQ(head.triangles, before.triangles);
  }
}

TEST(HeadTransform, IdentityIsExact) {
  EXPECT_TRUE(isIdentityTransform(kIdentity));
  std::array<double, 16> m = kIdentity;
  m[5] = 1 + 1e-16; // rounds to 1
  EXPECT_TRUE(isIdentityTransform(m));
  m[5] = 1 + 1e-15;
  EXPECT_FALSE(isIdentityTransform(m));
  m = kIdentity;
  m[7] = 1e-300;
  EXPECT_FALSE(isIdentityTransform(m));
}

// ---------------------------------------------------------------------------------------------
// The bundled heads

// A data folder with heads/a.ply (any bytes: the reader is the fake) and a.json holding
// `json`.
struct DataFolder {
  TempDir dir{"tuft-head-load"};
  std::string heads() const { return (dir.path() / "heads").string(); }
  std::string json() const { return (dir.path() / "heads" / "a.json").string(); }
  explicit DataFolder(const std::string& meta) {
    fs::create_directory(heads());
    writeFile(heads() + "/a.ply", "ply\n");
    writeFile(json(), meta);
  }
};

TEST(BuiltinHeadMetadata, ListsPlyFilesWithJsonBesideThem) {
  DataFolder data(R"({"center": [0, 0, 0]})");
  writeFile(data.heads() + "/b.PLY", "");
  writeFile(data.heads() + "/b.json", "");
  writeFile(data.heads() + "/c.ply", ""); // no metadata
  writeFile(data.heads() + "/d.json", "");
  writeFile(data.heads() + "/e.obj", "");
  writeFile(data.heads() + "/e.json", "");
  EXPECT_EQ(builtinHeads(data.dir.path().string()), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(builtinHeads((data.dir.path() / "nowhere").string()).empty());
}

TEST(BuiltinHeadMetadata, UnknownNamesListTheAvailableOnes) {
  DataFolder data(R"({"center": [0, 0, 0]})");
  FakeReader read{box(), {}};
  EXPECT_EQ(
      invalidInputMessage([&] { loadBuiltinHead("b", data.dir.path().string(), read.reader()); }),
      "head \"b\": no such builtin head (available: a)");
  const std::string empty = (data.dir.path() / "empty").string();
  EXPECT_EQ(invalidInputMessage([&] { loadBuiltinHead("a", empty, read.reader()); }),
            "head \"a\": no such builtin head (available: none in " + empty + "/heads)");
  EXPECT_TRUE(read.paths.empty());
}

TEST(BuiltinHeadMetadata, BadMetadataIsNamedBeforeTheMeshIsRead) {
  struct Case {
    const char* json;
    std::string message; // after "<json path>: "
  };
  const std::string notAnAxis = "\" is not an axis (expected one of +x, -x, +y, -y, +z, -z)";
  for (const Case& c : {
           Case{R"({"up": 3, "center": [0, 0, 0]})", "up: not a string"},
           Case{R"({"front": null, "center": [0, 0, 0]})", "front: not a string"},
           Case{R"({"up": "q", "center": [0, 0, 0]})", "up: \"q" + notAnAxis},
           Case{R"({"front": "+w", "center": [0, 0, 0]})", "front: \"+w" + notAnAxis},
           Case{R"({"up": "+y"})", "center: expected an array of 3 numbers"},
           Case{R"({"center": [1, 2]})", "center: expected an array of 3 numbers"},
           Case{R"({"center": [1, 2, "3"]})", "center: expected an array of 3 numbers"},
           Case{R"({"center": {"x": 1}})", "center: expected an array of 3 numbers"},
       }) {
    DataFolder data(c.json);
    FakeReader read{box(), {}};
    EXPECT_EQ(
        invalidInputMessage([&] { loadBuiltinHead("a", data.dir.path().string(), read.reader()); }),
        data.json() + ": " + c.message)
        << c.json;
    EXPECT_TRUE(read.paths.empty()) << c.json;
  }
  DataFolder broken("{\"center\": [0, 0,");
  FakeReader read{box(), {}};
  const std::string message =
      invalidInputMessage([&] { loadBuiltinHead("a", broken.dir.path().string(), read.reader()); });
  EXPECT_EQ(message.rfind(broken.json() + ": not valid JSON: [json.exception.parse_error.", 0), 0u)
      << message;
  EXPECT_TRUE(read.paths.empty());
}

TEST(BuiltinHeadMetadata, StoredCenterTurnsWithTheVertices) {
  // up +y, front +z: the modelling frame's (x, y, z) is the file's (x, -z, y).
  DataFolder data(R"({"up": "+y", "front": "+z", "center": [1, 2, 3]})");
  FakeReader read{box(Vec3(0.0), Vec3(1, 2, 3)), {}};
  const HeadMesh head = loadBuiltinHead("a", data.dir.path().string(), read.reader());
  EXPECT_EQ(read.paths, (std::vector<std::string>{data.heads() + "/a.ply"}));
  EXPECT_EQ(head.name, "a");
  EXPECT_EQ(head.center, Vec3(1, -3, 2));
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec3& p = read.mesh.vertices[i];
    EXPECT_EQ(head.vertices[i], Vec3(p.x, -p.z, p.y)) << i;
  }
  EXPECT_EQ(head.triangles, read.mesh.triangles);

  // No axes: +z up, -y front, the file's frame kept.
  DataFolder plain(R"({"center": [1, 2, 3]})");
  const HeadMesh same = loadBuiltinHead("a", plain.dir.path().string(), read.reader());
  EXPECT_EQ(same.center, Vec3(1, 2, 3));
  EXPECT_EQ(same.vertices, read.mesh.vertices);
}

// ---------------------------------------------------------------------------------------------
// The head a project refers to

TEST(HeadLoad, FileHeadIsResolvedTurnedAndFitted) {
  FakeReader read{icosphere(2, 2.0, Vec3(1, 2, 3)), {}};
  HeadReference ref;
  ref.builtin.clear();
  ref.path = "heads/h.obj";
  const HeadMesh fitted = loadHead(ref, "/projects/p", "/no/data", read.reader());
  EXPECT_EQ(read.paths, (std::vector<std::string>{"/projects/p/heads/h.obj"}));
  EXPECT_EQ(fitted.name, "/projects/p/heads/h.obj");
  EXPECT_EQ(fitted.vertices, read.mesh.vertices);
  // H fitted to the cranium of the sphere: its centre, and exactly fitCraniumCenter's.
  EXPECT_EQ(fitted.center, fitCraniumCenter(fitted));
  EXPECT_NEAR(fitted.center.x, 1, 1e-9);
  EXPECT_NEAR(fitted.center.y, 2, 1e-9);
  EXPECT_NEAR(fitted.center.z, 3, 1e-9);

  // Fitted after the transform (a shift by 10 in x), on the final mesh.
  ref.transform[3] = 10;
  const HeadMesh moved = loadHead(ref, "", "/no/data", read.reader());
  EXPECT_EQ(read.paths.back(), "heads/h.obj"); // no project folder: as given
  EXPECT_EQ(moved.center, fitCraniumCenter(moved));
  EXPECT_NEAR(moved.center.x, 11, 1e-9);

  // Given: taken as it is, not transformed.
  ref.center = Vec3(0.5, 0.25, -4);
  const HeadMesh given = loadHead(ref, "/projects/p", "/no/data", read.reader());
  EXPECT_EQ(given.center, Vec3(0.5, 0.25, -4));
  EXPECT_EQ(given.vertices[0], read.mesh.vertices[0] + Vec3(10, 0, 0));

  ref.path = "/abs/h.ply";
  loadHead(ref, "/projects/p", "/no/data", read.reader());
  EXPECT_EQ(read.paths.back(), "/abs/h.ply");
}

TEST(HeadLoad, BuiltinKeepsItsStoredCenterThroughTheTransform) {
  DataFolder data(R"({"center": [0, 0, 1]})");
  FakeReader read{icosphere(2), {}};
  HeadReference ref;
  ref.builtin = "a";
  // Mirrored in x and doubled: the stored H moves with the mesh, the triangles turn back.
  ref.transform = {-2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  const HeadMesh head = loadHead(ref, "/projects/p", data.dir.path().string(), read.reader());
  EXPECT_EQ(head.name, "a");
  EXPECT_EQ(head.center, Vec3(0, 0, 2));
  EXPECT_GT(signedVolume6(head), 0);
  EXPECT_EQ(head.triangles[0],
            (std::array<std::uint32_t, 3>{read.mesh.triangles[0][0], read.mesh.triangles[0][2],
                                          read.mesh.triangles[0][1]}));
  // The project's up/front turn the builtin after its own metadata, H with it: -y up, +z
  // front make (x, y, z) (-x, -z, -y).
  ref.transform = kIdentity;
  ref.up = "-y";
  ref.front = "+z";
  const HeadMesh turned = loadHead(ref, "", data.dir.path().string(), read.reader());
  EXPECT_EQ(turned.center, Vec3(0, -1, 0));
  ref.center = Vec3(7, 8, 9);
  EXPECT_EQ(loadHead(ref, "", data.dir.path().string(), read.reader()).center, Vec3(7, 8, 9));
}

TEST(HeadLoad, BadReferencesAreNamed) {
  FakeReader read{box(), {}};
  HeadReference ref;
  ref.builtin.clear();
  EXPECT_EQ(invalidInputMessage([&] { loadHead(ref, "", "/no/data", read.reader()); }),
            "head: neither a builtin name nor a path is set");
  ref.path = "h.obj";
  ref.up = "w";
  EXPECT_EQ(invalidInputMessage([&] { loadHead(ref, "", "/no/data", read.reader()); }),
            "head.up: \"w\" is not an axis (expected one of +x, -x, +y, -y, +z, -z)");
  EXPECT_TRUE(read.paths.empty()); // the axes are read first
  ref.up = "+z";
  ref.front = "z";
  EXPECT_EQ(invalidInputMessage([&] { loadHead(ref, "", "/no/data", read.reader()); }),
            "head orientation: up +z and front +z are parallel");
  EXPECT_EQ(read.paths, (std::vector<std::string>{"h.obj"}));
  // What the reader gives is validated, naming the file.
  ref.front = "-y";
  FakeReader empty{HeadMesh{}, {}};
  EXPECT_EQ(invalidInputMessage([&] { loadHead(ref, "/p", "/no/data", empty.reader()); }),
            "/p/h.obj: no triangles");
  EXPECT_EQ(invalidInputMessage([&] { readHead("x.stl", Axis::PosZ, Axis::NegY, empty.reader()); }),
            "x.stl: no triangles");
}

} // namespace
