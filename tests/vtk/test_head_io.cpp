// Reading head meshes (tuft/vtk/head_io.h, docs/reliability.md): every format round trips,
// orientation and triangulation, named errors, and files that are noise, truncated or
// corrupted are refused quietly without a crash. Inputs a reader would believe:
// test_head_io_refused.cpp; the builtin heads, loadHead and headToPolyData: test_head_load.cpp.
#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include "files.h"
#include "head_files.h"
#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace fs = std::filesystem;
using tuft::Axis;
using tuft::HeadMesh;
using tuft::InvalidInput;
using tuft::Vec3;

using tuft::test::contains;
using tuft::test::invalidInputMessage;
using tuft::test::signedVolume6;
using tuft::test::TempDir;
using tuft::test::writeMesh;

namespace {

// The shared plain-file writer and reader, by the names these tests use.
const auto writeText = tuft::test::writeFile;
const auto readBytes = tuft::test::readFile;

} // namespace

// --- reading files --------------------------------------------------------------------------

TEST(ReadHeadFile, EveryFormatRoundTrips) {
  TempDir dir;
  const HeadMesh sphere = tuft::test::icosphere(1, 2.0, Vec3(0.5, -1.0, 3.0)); // 80 / 42
  for (const char* name : {"s.obj", "s.ply", "s_ascii.ply", "s.stl", "s_ascii.stl", "s.vtp",
                           "s_ascii.vtp", "UPPER.PLY"}) {
    const bool binary = !contains(name, "ascii");
    writeMesh(sphere, dir.file(name), binary);
    const HeadMesh read = tuft::vtk::readHeadFile(dir.file(name));
    EXPECT_EQ(read.triangles.size(), 80u) << name;
    EXPECT_EQ(read.vertices.size(), 42u) << name;
    EXPECT_EQ(read.name, dir.file(name));
    EXPECT_EQ(read.center, Vec3(0.0));
    // Float files: positions agree to float precision, and the winding is kept (outward).
    const tuft::Bounds a = tuft::headBounds(sphere), b = tuft::headBounds(read);
    EXPECT_NEAR(glm::length(a.min - b.min), 0.0, 1e-5) << name;
    EXPECT_NEAR(glm::length(a.max - b.max), 0.0, 1e-5) << name;
    HeadMesh centred = read;
    for (Vec3& v : centred.vertices) v -= Vec3(0.5, -1.0, 3.0);
    EXPECT_GT(signedVolume6(centred), 0.0) << name;
  }
}

TEST(ReadHeadFile, VerticesAndTrianglesAreKeptInOrder) {
  TempDir dir;
  const HeadMesh box = tuft::test::box(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  for (const char* name : {"b.ply", "b.vtp", "b.obj"}) {
    writeMesh(box, dir.file(name));
    const HeadMesh read = tuft::vtk::readHeadFile(dir.file(name));
    ASSERT_EQ(read.vertices.size(), 8u) << name;
    ASSERT_EQ(read.triangles.size(), 12u) << name;
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(read.vertices[i], box.vertices[i]) << name;
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(read.triangles[i], box.triangles[i]) << name;
  }
}

TEST(ReadHeadFile, OrientationRotatesIntoTheModellingFrame) {
  TempDir dir;
  // A Y-up file whose face looks along +Z: its (0, 1, 0) is our +Z, its (0, 0, 1) our -Y.
  HeadMesh m = tuft::test::box(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  writeMesh(m, dir.file("yup.ply"));
  const HeadMesh read = tuft::vtk::readHeadFile(dir.file("yup.ply"), Axis::PosY, Axis::PosZ);
  ASSERT_EQ(read.vertices.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const Vec3& v = m.vertices[i];
    EXPECT_EQ(read.vertices[i], Vec3(v.x, -v.z, v.y)) << i;
  }
  const tuft::Bounds b = tuft::headBounds(read);
  EXPECT_EQ(b.min, Vec3(-1, -3, -2));
  EXPECT_EQ(b.max, Vec3(1, 3, 2));
}

TEST(ReadHeadFile, PolygonsAreTriangulated) {
  TempDir dir;
  // A cube of quads: 6 faces -> 12 triangles.
  writeText(dir.file("cube.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                  "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                  "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n"
                                  "f 4 1 5 8\n");
  const HeadMesh cube = tuft::vtk::readHeadFile(dir.file("cube.obj"));
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.triangles.size(), 12u);
  EXPECT_NEAR(signedVolume6(cube), 6.0, 1e-12);
}

TEST(ReadHeadFile, MissingDirectoryEmptyAndUnknownAreNamed) {
  TempDir dir;
  const std::string missing = dir.file("nothing.obj");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(missing); }),
            missing + ": no such file");
  fs::create_directories(dir.file("folder.ply"));
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("folder.ply")); }),
            dir.file("folder.ply") + ": is a directory, not a mesh file");
  writeText(dir.file("empty.stl"), "");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("empty.stl")); }),
            dir.file("empty.stl") + ": empty file");
  writeText(dir.file("head.xyz"), "1 2 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("head.xyz")); }),
            dir.file("head.xyz") +
                ": unknown extension \".xyz\" (supported: .obj, .ply, .stl, .vtp)");
  writeText(dir.file("noextension"), "1 2 3\n");
  EXPECT_TRUE(
      contains(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("noextension")); }),
               "unknown extension \"\""));
}

TEST(ReadHeadFile, NoTrianglesIsNotATriangleMesh) {
  TempDir dir;
  writeText(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("points.obj")); }),
            dir.file("points.obj") + ": not a triangle mesh (the OBJ file has no polygons)");
  writeText(dir.file("words.obj"), "hello world\nthis is not a mesh\n");
  EXPECT_TRUE(contains(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("words.obj")); }),
                       dir.file("words.obj") + ": "));
}

namespace {

// Reads `path` with stdout and stderr captured: "ok" for a valid mesh, else the message of
// the InvalidInput. Anything VTK printed is returned in `printed`.
std::string readQuietly(const std::string& path, std::string& printed) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  std::string outcome = "ok";
  try {
    const HeadMesh m = tuft::vtk::readHeadFile(path);
    tuft::validateHead(m, path);
  } catch (const InvalidInput& e) {
    outcome = e.what();
  }
  printed = ::testing::internal::GetCapturedStderr();
  printed += ::testing::internal::GetCapturedStdout();
  return outcome;
}

} // namespace

TEST(ReadHeadFile, NoiseIsRejectedQuietly) {
  TempDir dir;
  std::mt19937 rng(5);
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xff);
  for (const char* name : {"noise.ply", "noise.stl", "noise.vtp", "noise.obj"}) {
    writeText(dir.file(name), noise);
    std::string printed;
    const std::string outcome = readQuietly(dir.file(name), printed);
    EXPECT_TRUE(contains(outcome, dir.file(name) + ": ")) << outcome;
    EXPECT_EQ(printed, "") << name;
  }
  std::string printed;
  EXPECT_EQ(readQuietly(dir.file("noise.stl"), printed),
            dir.file("noise.stl") + ": not an STL file (neither ASCII \"solid\" nor a binary STL " +
                "of the size its triangle count gives; truncated?)");
}

TEST(ReadHeadFile, TruncatedAndCorruptedFilesNeverCrash) {
  // Every format, binary and ASCII, cut at many lengths and with bytes overwritten at many
  // places. Each read either refuses the file with a message naming it or returns a valid
  // mesh (a reader may salvage what is there), and prints nothing.
  TempDir dir;
  const HeadMesh sphere = tuft::test::icosphere(2, 1.0);
  std::mt19937 rng(17);
  int refused = 0, salvaged = 0;
  for (const char* name :
       {"b.ply", "a_ascii.ply", "b.stl", "a_ascii.stl", "b.vtp", "a_ascii.vtp", "a.obj"}) {
    const std::string good = dir.file(std::string("good_") + name);
    writeMesh(sphere, good, !contains(name, "ascii"));
    const std::string bytes = readBytes(good);
    for (int k = 0; k < 40; ++k) {
      std::string broken;
      if (k < 20) {
        broken = bytes.substr(0, 1 + rng() % (bytes.size() - 1));
      } else {
        broken = bytes;
        for (int flips = 0; flips < 1 + k % 4; ++flips)
          broken[rng() % broken.size()] = static_cast<char>(rng() & 0xff);
      }
      const std::string file = dir.file(std::to_string(k) + "_" + name);
      writeText(file, broken);
      std::string printed;
      const std::string outcome = readQuietly(file, printed);
      EXPECT_EQ(printed, "") << file;
      if (outcome == "ok") {
        ++salvaged;
      } else {
        ++refused;
        EXPECT_TRUE(contains(outcome, file + ": ")) << outcome;
      }
    }
  }
  // Truncation must be caught almost always; the counts show the test reached both paths.
  EXPECT_GT(refused, 100);
  EXPECT_GT(salvaged, 0);
}

TEST(ReadHeadFile, ReaderMessagesBecomeOurs) {
  TempDir dir;
  writeText(dir.file("bad.ply"), "this is not a ply file\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("bad.ply")); }),
            dir.file("bad.ply") + ": not a PLY file (bad header)");
  writeText(dir.file("bad.vtp"), "<VTKFile type=\"PolyData\"><broken");
  const std::string vtp =
      invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("bad.vtp")); });
  EXPECT_TRUE(contains(vtp, dir.file("bad.vtp") + ": cannot be read as VTP: ")) << vtp;
  EXPECT_FALSE(contains(vtp, "0x")) << vtp; // no object addresses from VTK's prefix
}

TEST(ReadHeadFile, OutOfRangeObjIndexDoesNotCrash) {
  TempDir dir;
  writeText(dir.file("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  ::testing::internal::CaptureStderr();
  std::string message = "accepted";
  try {
    const HeadMesh m = tuft::vtk::readHeadFile(dir.file("range.obj"));
    tuft::validateHead(m, "range.obj");
  } catch (const InvalidInput& e) {
    message = e.what();
  }
  ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(contains(message, dir.file("range.obj") + ": ")) << message;
}
