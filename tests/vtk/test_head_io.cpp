#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include "messages.h"
#include "shapes.h"

// OpenMesh's vector copies trip GCC 12's -Wmaybe-uninitialized inside its own headers (a
// warning clang does not have).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using tuft::Axis;
using tuft::HeadMesh;
using tuft::InvalidInput;
using tuft::Vec3;

using tuft::test::invalidInputMessage;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("tuft_head_io_" + std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Writes `mesh` with the VTK writer for the file's extension.
void writeMesh(const HeadMesh& mesh, const std::string& path, bool binary = true) {
  vtkSmartPointer<vtkPolyData> data = tuft::vtk::headToPolyData(mesh);
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  int ok = 0;
  if (ext == ".obj") {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    ok = w->Write();
  } else if (ext == ".ply") {
    // The PLY writer appends ".ply" to a name that does not end in it (case-sensitively).
    const std::string lower = path + ".tmp.ply";
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(data);
    w->SetFileName(lower.c_str());
    if (binary)
      w->SetFileTypeToBinary();
    else
      w->SetFileTypeToASCII();
    ok = w->Write();
    fs::rename(lower, path);
  } else if (ext == ".stl") {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    if (binary)
      w->SetFileTypeToBinary();
    else
      w->SetFileTypeToASCII();
    ok = w->Write();
  } else if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    if (binary)
      w->SetDataModeToBinary();
    else
      w->SetDataModeToAscii();
    ok = w->Write();
  }
  ASSERT_EQ(ok, 1) << path;
}

double signedVolume6(const HeadMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += glm::dot(mesh.vertices[t[0]], glm::cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return v;
}

// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_.empty())
      unsetenv(name_);
    else
      setenv(name_, old_.c_str(), 1);
  }

private:
  const char* name_;
  std::string old_;
};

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

// --- inputs the readers would believe ----------------------------------------------------------

// An ASCII PLY of one triangle, with `extra` put before the vertex element (its header and
// data) or after the faces.
std::string plyTriangle(const std::string& extraBefore, const std::string& extraAfter) {
  std::string header = "ply\nformat ascii 1.0\n";
  std::string body;
  if (!extraBefore.empty()) {
    header += "element " + extraBefore + " 1\nproperty float w\n";
    body += "7\n";
  }
  header += "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\n";
  body += "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  if (!extraAfter.empty()) {
    header += "element " + extraAfter + " 1\nproperty float w\n";
    body += "7\n";
  }
  return header + "end_header\n" + body;
}

TEST(ReadHeadFile, PlyElementBeforeTheVerticesIsRefused) {
  // vtkPLYReader would read the vertices from the bytes of "junk" (garbage, or a crash).
  TempDir dir;
  writeText(dir.file("junk.ply"), plyTriangle("junk", ""));
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("junk.ply")); }),
            dir.file("junk.ply") +
                ": PLY element \"junk\" comes before the vertices and faces; such files are not "
                "supported (move it after them)");
  // After them it is never read, and the file is.
  writeText(dir.file("after.ply"), plyTriangle("", "junk"));
  const HeadMesh read = tuft::vtk::readHeadFile(dir.file("after.ply"));
  EXPECT_EQ(read.vertices.size(), 3u);
  EXPECT_EQ(read.triangles.size(), 1u);
  EXPECT_EQ(read.vertices[1], Vec3(1, 0, 0));
}

TEST(ReadHeadFile, PlyVertexElementTwiceIsRefused) {
  TempDir dir;
  std::string text = plyTriangle("", "");
  const std::string vertex =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  text.insert(text.find("element face"), vertex);
  text += "0 0 0\n1 0 0\n0 1 0\n";
  writeText(dir.file("twice.ply"), text);
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("twice.ply")); }),
            dir.file("twice.ply") + ": the PLY header declares the element \"vertex\" twice");
}

TEST(ReadHeadFile, BinaryStlWithASolidHeaderMustHaveItsSize) {
  TempDir dir;
  const HeadMesh sphere = tuft::test::icosphere(1, 2.0);
  writeMesh(sphere, dir.file("s.stl"), true);
  std::string bytes = readBytes(dir.file("s.stl"));
  ASSERT_EQ(bytes.size(), 84u + 50u * 80u);
  bytes.replace(0, 16, "solid but binary");
  writeText(dir.file("solid.stl"), bytes);
  // The right count: read as the binary STL it is.
  EXPECT_EQ(tuft::vtk::readHeadFile(dir.file("solid.stl")).triangles.size(), 80u);
  // 400 million triangles, which the reader would believe and allocate for.
  const std::uint32_t count = 400'000'000;
  for (int k = 0; k < 4; ++k) bytes[80 + k] = static_cast<char>(count >> (8 * k) & 0xff);
  writeText(dir.file("lying.stl"), bytes);
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("lying.stl")); }),
            dir.file("lying.stl") +
                ": not an STL file (neither ASCII \"solid\" nor a binary STL of the size its "
                "triangle count gives; truncated?)");
}

TEST(ReadHeadFile, ObjNotANumberVertexIsRefused) {
  // vtkOBJReader reads "nan" as 0: the vertex would silently move to the origin.
  TempDir dir;
  writeText(dir.file("nan.obj"), "v 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("nan.obj")); }),
            dir.file("nan.obj") + ": line 2: \"v\": \"nan\" is not a finite number");
  writeText(dir.file("inf.obj"), "v 1 0 0\nv 0 1 0\nv 0 0 -inf\nf 1 2 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("inf.obj")); }),
            dir.file("inf.obj") + ": line 3: \"v\": \"-inf\" is not a finite number");
}

// The word size of a .vtp's compression headers (its header_type).
std::size_t vtpHeaderWord(const std::string& text) {
  return text.find("header_type=\"UInt64\"") != std::string::npos ? 8 : 4;
}

TEST(ReadHeadFile, VtpCompressionHeaderClaimingTooManyBlocksIsRefused) {
  TempDir dir;
  const HeadMesh sphere = tuft::test::icosphere(1, 2.0);
  // Appended raw data: the first array's header starts right after the '_'.
  {
    vtkSmartPointer<vtkPolyData> data = tuft::vtk::headToPolyData(sphere);
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(data);
    w->SetFileName(dir.file("raw.vtp").c_str());
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToZLib();
    ASSERT_EQ(w->Write(), 1);
  }
  std::string bytes = readBytes(dir.file("raw.vtp"));
  EXPECT_EQ(tuft::vtk::readHeadFile(dir.file("raw.vtp")).triangles.size(), 80u);
  const std::size_t word = vtpHeaderWord(bytes);
  const std::size_t start = bytes.find('_', bytes.find("<AppendedData")) + 1;
  for (std::size_t k = 0; k < word; ++k) bytes[start + k] = k < 4 ? '\xff' : '\0';
  writeText(dir.file("raw-huge.vtp"), bytes);
  const std::string message =
      invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("raw-huge.vtp")); });
  EXPECT_TRUE(contains(message, dir.file("raw-huge.vtp") + ": the compressed data array \""))
      << message;
  EXPECT_TRUE(contains(message, "\" claims 4294967295 blocks, more than the file can hold"))
      << message;

  // Inline base64 ("binary"): "////" decodes to three 0xff bytes, at least 16.7 million blocks.
  writeMesh(sphere, dir.file("inline.vtp"), true);
  bytes = readBytes(dir.file("inline.vtp"));
  EXPECT_EQ(tuft::vtk::readHeadFile(dir.file("inline.vtp")).triangles.size(), 80u);
  std::size_t content = bytes.find('>', bytes.find("format=\"binary\"")) + 1;
  while (std::isspace(static_cast<unsigned char>(bytes[content]))) ++content;
  bytes.replace(content, 4, "////");
  writeText(dir.file("inline-huge.vtp"), bytes);
  EXPECT_TRUE(
      contains(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("inline-huge.vtp")); }),
               " blocks, more than the file can hold"));
}

TEST(ReadHeadFile, VtpDeclaringMorePointsThanAHeadIsRefused) {
  TempDir dir;
  writeMesh(tuft::test::icosphere(1, 2.0), dir.file("s.vtp"), true);
  std::string text = readBytes(dir.file("s.vtp"));
  const std::size_t at = text.find("NumberOfPoints=\"42\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 19, "NumberOfPoints=\"3000000000\"");
  writeText(dir.file("many.vtp"), text);
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("many.vtp")); }),
            dir.file("many.vtp") +
                ": NumberOfPoints is 3000000000, more than a head may have (20000000)");
}

// vtkTriangleFilter reads a strip's first points whatever its size: a strip of no points made
// it read address 0 (fuzz_head_vtp; the input is tests/fuzz/regressions/head_vtp/
// strip-of-no-points.vtp). Strips and polygons of fewer than 3 points are refused.
TEST(ReadHeadFile, VtpStripOfFewerThanThreePointsIsRefused) {
  TempDir dir;
  const std::string head =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      " <PolyData>\n"
      "  <Piece NumberOfPoints=\"4\" NumberOfStrips=\"1\">\n"
      "   <Points>\n"
      "    <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n"
      "     0 0 0 1 0 0 0 1 0 1 1 0\n"
      "    </DataArray>\n"
      "   </Points>\n"
      "   <Strips>\n"
      "    <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">";
  const std::string tail = "</DataArray>\n"
                           "   </Strips>\n"
                           "  </Piece>\n"
                           " </PolyData>\n"
                           "</VTKFile>\n";
  const auto write = [&](const std::string& name, const std::string& connectivity,
                         const std::string& offsets) {
    writeText(dir.file(name), head + connectivity +
                                  "</DataArray>\n    <DataArray type=\"Int64\" "
                                  "Name=\"offsets\" format=\"ascii\">" +
                                  offsets + tail);
    return dir.file(name);
  };
  const std::string two = write("two.vtp", "0 1", "2");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(two); }),
            two + ": triangle strip 0 has 2 points, at least 3 are needed");
  // The same file with a strip of four points is a head of two triangles.
  const std::string four = write("four.vtp", "0 1 2 3", "4");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(four); }), "");
  EXPECT_EQ(tuft::vtk::readHeadFile(four).triangles.size(), 2u);
  const std::string found =
      std::string(TUFT_TEST_SOURCE_DIR) + "/fuzz/regressions/head_vtp/strip-of-no-points.vtp";
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(found); }),
            found + ": triangle strip 0 has 0 points, at least 3 are needed");
}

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
