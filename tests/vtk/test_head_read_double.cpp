// OBJ and PLY heads read in double precision (tuft/vtk/head_io.h, docs/reliability.md,
// "Readers"): every PLY encoding and numeric type, OBJ's negative indices and polygons, a head
// far from the origin that is the same head in .obj, .ply and .vtp, files of float values read
// bit for bit as VTK's readers read them, and the refusals of the readers with their messages.
#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include "files.h"
#include "messages.h"
#include "shapes.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using tuft::HeadMesh;
using tuft::Vec3;
using tuft::test::invalidInputMessage;
using tuft::test::TempDir;

namespace {

const auto writeText = tuft::test::writeFile;

// A value's shortest text that reads back as the same double.
std::string exact(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// `value` as `size` bytes of `type` ("float", "double", or an integer type), in the byte order
// asked for.
std::string bytesOf(double value, const std::string& type, bool bigEndian) {
  std::uint64_t bits = 0;
  int size = 0;
  if (type == "float") {
    const float f = static_cast<float>(value);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    bits = u;
    size = 4;
  } else if (type == "double") {
    std::memcpy(&bits, &value, 8);
    size = 8;
  } else {
    size = type == "uchar" || type == "char" ? 1 : type == "ushort" || type == "short" ? 2 : 4;
    bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(value));
  }
  std::string out(static_cast<std::size_t>(size), '\0');
  for (int k = 0; k < size; ++k)
    out[static_cast<std::size_t>(bigEndian ? size - 1 - k : k)] =
        static_cast<char>(bits >> (8 * k) & 0xff);
  return out;
}

// `mesh` as a PLY of `format` whose vertices are `coordinate` x, y, z with a uchar before and a
// float after them, whose faces are lists of `countType` and `indexType` with an int after
// them, and an "edge" element after both (read past).
std::string plyOf(const HeadMesh& mesh, const std::string& format, const std::string& coordinate,
                  const std::string& countType, const std::string& indexType) {
  std::string text = "ply\nformat " + format + " 1.0\ncomment made by test_head_read_double\n";
  text += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  text += "property uchar red\n";
  for (const char* axis : {"x", "y", "z"}) text += "property " + coordinate + " " + axis + "\n";
  text += "property float confidence\n";
  text += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  text += "property list " + countType + " " + indexType + " vertex_indices\nproperty int flags\n";
  text += "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  const auto value = [&](double v, const std::string& type) {
    if (!ascii) return bytesOf(v, type, big);
    return (type == "float" ? exact(static_cast<float>(v)) : exact(v)) + " ";
  };
  const auto endLine = [&] {
    if (ascii) text.back() = '\n';
  };
  for (const Vec3& v : mesh.vertices) {
    text += value(200, "uchar");
    for (int axis = 0; axis < 3; ++axis) text += value(v[axis], coordinate);
    text += value(0.5, "float");
    endLine();
  }
  for (const auto& t : mesh.triangles) {
    text += value(3, countType);
    for (std::uint32_t index : t) text += value(index, indexType);
    text += value(-7, "int");
    endLine();
  }
  text += value(0, "int") + value(1, "int");
  endLine();
  return text;
}

// What the VTK path read (before the OBJ and PLY readers of head_io.cpp): VTK's reader, then
// vtkTriangleFilter, as float points given as doubles.
HeadMesh readWithVtk(const std::string& path, bool ply) {
  vtkSmartPointer<vtkPolyDataAlgorithm> reader;
  if (ply) {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  } else {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(reader->GetOutputPort());
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* data = triangulate->GetOutput();
  HeadMesh head;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double p[3];
    data->GetPoint(i, p);
    head.vertices.emplace_back(p[0], p[1], p[2]);
  }
  vtkNew<vtkIdList> cell;
  for (data->GetPolys()->InitTraversal(); data->GetPolys()->GetNextCell(cell);)
    head.triangles.push_back({static_cast<std::uint32_t>(cell->GetId(0)),
                              static_cast<std::uint32_t>(cell->GetId(1)),
                              static_cast<std::uint32_t>(cell->GetId(2))});
  return head;
}

// Every vertex rounded to float, as VTK's readers stored it.
HeadMesh asFloat(HeadMesh head) {
  // Through a volatile float: GCC 12's vectorizer at -O2 drops the rounding of a double to
  // float and back in a loop like this one.
  for (Vec3& v : head.vertices)
    for (int axis = 0; axis < 3; ++axis) {
      const volatile float rounded = static_cast<float>(v[axis]);
      v[axis] = rounded;
    }
  return head;
}

// The sphere of radius 10 at (1e8, 1e8, 1e8): a step of 8 between floats there.
HeadMesh farSphere() {
  return tuft::test::icosphere(2, 10.0, Vec3(1e8, 1e8 + 0.25, 1e8 - 0.125));
}

const std::string kOffset = std::string(TUFT_TEST_SOURCE_DIR) + "/hostile/offset/";

} // namespace

TEST(ReadHeadDouble, PlyOfEveryEncodingAndTypeIsReadExactly) {
  TempDir dir;
  const HeadMesh sphere = farSphere(); // 162 vertices, 320 triangles
  struct Case {
    const char* format;
    const char* coordinate;
    const char* countType;
    const char* indexType;
  };
  for (const Case& c : {Case{"ascii", "double", "uchar", "int"},
                        Case{"binary_little_endian", "double", "ushort", "uint"},
                        Case{"binary_big_endian", "double", "uint", "ushort"},
                        Case{"binary_big_endian", "float", "char", "short"},
                        Case{"binary_little_endian", "float", "int", "int"},
                        Case{"ascii", "float", "uchar", "uint"}}) {
    const std::string path = dir.file(std::string(c.format) + "-" + c.coordinate + "-" +
                                      c.countType + "-" + c.indexType + ".ply");
    writeText(path, plyOf(sphere, c.format, c.coordinate, c.countType, c.indexType));
    const HeadMesh read = tuft::vtk::readHeadFile(path);
    // double: the file's values as they are; float: the floats the file holds.
    const HeadMesh expected = std::string(c.coordinate) == "double" ? sphere : asFloat(sphere);
    EXPECT_EQ(read.vertices, expected.vertices) << path;
    EXPECT_EQ(read.triangles, sphere.triangles) << path;
  }
}

TEST(ReadHeadDouble, ObjIsReadInDoublePrecisionWithNegativeIndicesAndPolygons) {
  TempDir dir;
  // A square pyramid at 1e8: its base a quad (two triangles by the ear cut), its sides given
  // with negative indices, texture and normal indices, which are checked and not used.
  const double o = 1e8;
  const std::vector<Vec3> corners = {
      {o, o, o}, {o + 1, o, o}, {o + 1, o + 1, o}, {o, o + 1, o}, {o + 0.5, o + 0.5, o + 0.75}};
  std::string text = "# a pyramid\nvt 0 0\nvn 0 0 1\n";
  for (const Vec3& v : corners)
    text += "v " + exact(v.x) + " " + exact(v.y) + " " + exact(v.z) + "\n";
  text += "f 4 3 2 1\n"
          "f -5/1/1 -4/1/1 -1/1/1\n"
          "f 2//1 3//1 5//1\n"
          "f -3 -2 -1\n"
          "f 4/1 1/1 5/1\n";
  writeText(dir.file("pyramid.obj"), text);
  const HeadMesh read = tuft::vtk::readHeadFile(dir.file("pyramid.obj"));
  EXPECT_EQ(read.vertices, corners);
  ASSERT_EQ(read.triangles.size(), 6u);
  // The quad 4 3 2 1 (indices 3 2 1 0), then the sides in file order.
  using Triangles = std::vector<std::array<std::uint32_t, 3>>;
  const Triangles sides = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  EXPECT_EQ(Triangles(read.triangles.begin() + 2, read.triangles.end()), sides);
  for (int t = 0; t < 2; ++t)
    for (std::uint32_t index : read.triangles[static_cast<std::size_t>(t)]) EXPECT_LT(index, 4u);
}

TEST(ReadHeadDouble, ObjPolygonNamingALaterVertexKeepsItsPlace) {
  TempDir dir;
  // The quad comes before two of its vertices; its two triangles still come first.
  writeText(dir.file("later.obj"), "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 4 5\nf 1 2 3\n"
                                   "v 1 1 0\nv 0 1 0\n");
  const HeadMesh read = tuft::vtk::readHeadFile(dir.file("later.obj"));
  ASSERT_EQ(read.triangles.size(), 3u);
  EXPECT_EQ(read.triangles[2], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(read.triangles, readWithVtk(dir.file("later.obj"), false).triangles);
}

// The sphere of the head cases at 1e8 in three formats (tests/hostile/make_offset.py): the same
// head, and its fit the same. VTK's OBJ and PLY readers made it planar (floats 8 apart).
TEST(ReadHeadDouble, SphereFarFromTheOriginIsTheSameHeadInEveryFormat) {
  const HeadMesh vtp = tuft::vtk::readHeadFile(kOffset + "sphere-at-1e8.vtp");
  ASSERT_EQ(vtp.vertices.size(), 162u);
  for (const char* ext : {"obj", "ply"}) {
    const HeadMesh read = tuft::vtk::readHeadFile(kOffset + "sphere-at-1e8." + ext);
    EXPECT_EQ(read.vertices, vtp.vertices) << ext;
    EXPECT_EQ(read.triangles, vtp.triangles) << ext;
    EXPECT_EQ(tuft::fitCraniumCenter(read), tuft::fitCraniumCenter(vtp)) << ext;
  }
}

// Files of float values read as VTK's readers and vtkTriangleFilter read them, bit for bit: the
// bundled head, the head cases' sphere, polygons of 4 and 5 corners.
TEST(ReadHeadDouble, FloatFilesAreReadAsVtkReadThem) {
  for (const std::string& path :
       {std::string(TUFT_TEST_DATA_DIR) + "/heads/mannequin.ply",
        std::string(TUFT_TEST_SOURCE_DIR) + "/hostile/projects/heads/sphere.ply",
        std::string(TUFT_TEST_SOURCE_DIR) + "/fuzz/corpus/head_ply/tetra-binary-be.ply",
        std::string(TUFT_TEST_SOURCE_DIR) + "/fuzz/corpus/head_ply/cube-colors-ascii.ply"}) {
    const HeadMesh read = tuft::vtk::readHeadFile(path);
    const HeadMesh vtk = readWithVtk(path, true);
    EXPECT_EQ(read.vertices, vtk.vertices) << path;
    EXPECT_EQ(read.triangles, vtk.triangles) << path;
  }
  // OBJ has no types: its decimals are read as doubles now, and as floats they are VTK's.
  for (const std::string& path :
       {std::string(TUFT_TEST_SOURCE_DIR) + "/cli/projects/sphere-head.obj",
        std::string(TUFT_TEST_SOURCE_DIR) + "/fuzz/corpus/head_obj/quad-and-pentagon.obj",
        std::string(TUFT_TEST_SOURCE_DIR) + "/fuzz/corpus/head_obj/tetra-negative.obj"}) {
    const HeadMesh read = tuft::vtk::readHeadFile(path);
    const HeadMesh vtk = readWithVtk(path, false);
    EXPECT_EQ(asFloat(read).vertices, vtk.vertices) << path;
    EXPECT_EQ(read.triangles, vtk.triangles) << path;
  }
}

// --- refused, each with its message ---------------------------------------------------------

TEST(ReadHeadDouble, TruncatedBinaryPlyIsRefused) {
  TempDir dir;
  const std::string whole = plyOf(farSphere(), "binary_big_endian", "double", "uchar", "int");
  // Cut in vertex 100: each is 1 + 24 + 4 bytes.
  const std::size_t data = whole.find("end_header\n") + 11;
  writeText(dir.file("cut.ply"), whole.substr(0, data + 29 * 100 + 10));
  // The header's counts do not fit what is left: refused before anything is read.
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("cut.ply")); }),
            dir.file("cut.ply") + ": truncated PLY: 162 vertex elements cannot fit in 2910 bytes");
  // Enough bytes for the counts' least sizes, but cut inside a face: the faces are 17 bytes
  // each (1 + 12 + 4) and the edge 8: 320 * 17 + 8 - 100 = 5348 bytes hold faces 0 to 313 and
  // part of face 314.
  writeText(dir.file("cut-face.ply"), whole.substr(0, whole.size() - 100));
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("cut-face.ply")); }),
            dir.file("cut-face.ply") + ": truncated PLY: the file ends inside face 314 of 320");
}

TEST(ReadHeadDouble, PlyCountsBeyondTheFileAreRefusedBeforeReading) {
  TempDir dir;
  std::string text = plyOf(farSphere(), "ascii", "double", "uchar", "int");
  text.replace(text.find("element vertex 162"), 18, "element vertex 19999999");
  writeText(dir.file("many.ply"), text);
  const std::string message =
      invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("many.ply")); });
  EXPECT_EQ(message.rfind(dir.file("many.ply") + ": truncated PLY: 19999999 vertex elements "
                                                 "cannot fit in ",
                          0),
            0u)
      << message;
}

TEST(ReadHeadDouble, NotFiniteCoordinatesAreRefused) {
  TempDir dir;
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                             "property double y\nproperty double z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  for (const char* bad : {"inf", "-inf", "nan", "1e39"}) {
    // 1e39 is a double, but no float: a float property holding it is not finite.
    std::string text = header + "0 0 0\n1 0 " + bad + "\n0 1 0\n3 0 1 2\n";
    if (std::string(bad) == "1e39")
      text.replace(text.find("property double z"), 17, "property float z");
    writeText(dir.file("bad.ply"), text);
    EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("bad.ply")); }),
              dir.file("bad.ply") + ": vertex 1 is not finite")
        << bad;
  }
  writeText(dir.file("bad.obj"), "v 0 0 0\nv 1 0 1e400\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("bad.obj")); }),
            dir.file("bad.obj") + ": line 2: \"v\": \"1e400\" is not a finite number");
}

TEST(ReadHeadDouble, IndicesOutOfRangeAreRefused) {
  TempDir dir;
  writeText(dir.file("far.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uchar uint vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("far.ply")); }),
            dir.file("far.ply") + ": PLY face 0 refers to vertex 3 of 3");
  // -4 on line 4 counts back past the first vertex (three are read so far).
  writeText(dir.file("before.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\nv 0 0 1\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("before.obj")); }),
            dir.file("before.obj") + ": line 4: index \"-4\" refers to a missing vertex");
  writeText(dir.file("after.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("after.obj")); }),
            dir.file("after.obj") + ": line 4: index \"4\" refers to a missing vertex");
}

TEST(ReadHeadDouble, FacesOfFewerThanThreeCornersAreRefused) {
  TempDir dir;
  // In the words vtkOBJReader used, the first such line once the whole file is checked.
  writeText(dir.file("two.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\nf 1\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("two.obj")); }),
            dir.file("two.obj") +
                ": cannot be read as OBJ: Error reading file near line 5 while processing the "
                "'f' command");
  writeText(dir.file("two.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 2\n"
                                 "property list uchar int vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n");
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::readHeadFile(dir.file("two.ply")); }),
            dir.file("two.ply") + ": polygon 1 has 2 points, at least 3 are needed");
}
