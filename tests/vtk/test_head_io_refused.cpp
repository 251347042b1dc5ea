// Head files that VTK's readers would believe (tuft/vtk/head_io.h, docs/reliability.md): a PLY
// element before the vertices or twice, a binary STL of the wrong size, a not-a-number OBJ
// vertex, VTP compression headers and point counts beyond a head, short strips: each refused
// with its message.
#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include "files.h"
#include "head_files.h"
#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using tuft::HeadMesh;
using tuft::InvalidInput;
using tuft::Vec3;

using tuft::test::contains;
using tuft::test::invalidInputMessage;
using tuft::test::TempDir;
using tuft::test::writeMesh;

namespace {

// The shared plain-file writer and reader, by the names these tests use.
const auto writeText = tuft::test::writeFile;
const auto readBytes = tuft::test::readFile;

} // namespace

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

// A binary STL of exactly the size its count gives, but of more triangles than a head may have
// (kMaxHeadElements): refused from its 84 bytes, before the reader allocates for 20 000 001
// triangles. The rest of the file is a hole (a sparse file), so it costs no disk.
TEST(ReadHeadFile, BinaryStlOfMoreTrianglesThanAHeadIsRefused) {
  TempDir dir;
  std::string header(84, '\0');
  const std::uint32_t count = 20'000'001;
  for (int k = 0; k < 4; ++k) header[80 + k] = static_cast<char>(count >> (8 * k) & 0xff);
  writeText(dir.file("many.stl"), header);
  fs::resize_file(dir.file("many.stl"), 84 + 50 * std::uintmax_t{count});
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("many.stl")); }),
            dir.file("many.stl") +
                ": the binary STL holds 20000001 triangles, more than a head may have (20000000)");
}
