//! \file make_seeds.cpp
//! Writes the seed corpora of the head fuzz targets: small meshes in every variant of each
//! format that the readers handle differently (ASCII and binary, both byte orders, inline,
//! appended and compressed VTP, polygons and strips, OBJ index forms). Small, so that the
//! fuzzer mutates structure rather than bulk.
//!   fuzz_make_seeds <corpus folder>   (writes <folder>/head_obj, head_ply, head_stl, head_vtp)

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace fs = std::filesystem;

namespace {

vtkSmartPointer<vtkPolyData> tetrahedron() {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  vtkNew<vtkCellArray> polys;
  const vtkIdType faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& face : faces) polys->InsertNextCell(3, face);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

// A cube of quads, with per-point colours and normals-free texture coordinates, so that the
// writers emit their optional parts.
vtkSmartPointer<vtkPolyData> cube() {
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i) points->InsertNextPoint(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  vtkNew<vtkCellArray> polys;
  const vtkIdType faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& face : faces) polys->InsertNextCell(4, face);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  for (int i = 0; i < 8; ++i) colors->InsertNextTuple3(32 * i, 255 - 32 * i, 128);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  for (int i = 0; i < 8; ++i) tcoords->InsertNextTuple2((i & 1) * 1.0, ((i >> 1) & 1) * 1.0);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetScalars(colors);
  data->GetPointData()->SetTCoords(tcoords);
  return data;
}

// A square of two triangles as one strip, and a line: the cell kinds readHeadFile drops or
// converts.
vtkSmartPointer<vtkPolyData> stripAndLine() {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(1, 1, 0);
  vtkNew<vtkCellArray> strips;
  const vtkIdType strip[4] = {0, 1, 2, 3};
  strips->InsertNextCell(4, strip);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = {0, 3};
  lines->InsertNextCell(2, line);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetStrips(strips);
  data->SetLines(lines);
  return data;
}

vtkSmartPointer<vtkPolyData> sphere() {
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(6);
  source->SetPhiResolution(4);
  source->SetRadius(10);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(triangles->GetOutput());
  return data;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void ply(vtkPolyData* data, const fs::path& path, int type, bool bigEndian, bool colors) {
  vtkNew<vtkPLYWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.string().c_str());
  writer->SetFileType(type);
  if (bigEndian) writer->SetDataByteOrderToBigEndian();
  if (colors) {
    writer->SetArrayName("Colors");
    writer->SetColorModeToDefault();
  }
  writer->Write();
}

void stl(vtkPolyData* data, const fs::path& path, bool binary) {
  vtkNew<vtkTriangleFilter> triangles; // STL holds triangles only
  triangles->SetInputData(data);
  triangles->Update();
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputConnection(triangles->GetOutputPort());
  writer->SetFileName(path.string().c_str());
  if (binary)
    writer->SetFileTypeToBinary();
  else
    writer->SetFileTypeToASCII();
  writer->Write();
}

enum class VtpMode { Ascii, Inline, Appended, Compressed };

void vtp(vtkPolyData* data, const fs::path& path, VtpMode mode) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.string().c_str());
  writer->SetCompressorTypeToNone();
  switch (mode) {
  case VtpMode::Ascii:
    writer->SetDataModeToAscii();
    break;
  case VtpMode::Inline:
    writer->SetDataModeToBinary();
    break;
  case VtpMode::Appended:
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    break;
  case VtpMode::Compressed:
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    break;
  }
  writer->Write();
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds <corpus folder>\n";
    return 2;
  }
  const fs::path root(argv[1]);
  for (const char* format : {"obj", "ply", "stl", "vtp"})
    fs::create_directories(root / (std::string("head_") + format));
  const fs::path obj = root / "head_obj", plyDir = root / "head_ply", stlDir = root / "head_stl",
                 vtpDir = root / "head_vtp";

  // OBJ: the writer's own output, and by hand every index form the format allows.
  vtkNew<vtkOBJWriter> objWriter;
  objWriter->SetInputData(cube());
  objWriter->SetFileName((obj / "cube-writer.obj").string().c_str());
  objWriter->Write();
  objWriter->SetInputData(sphere());
  objWriter->SetFileName((obj / "sphere-writer.obj").string().c_str());
  objWriter->Write();
  writeText(obj / "tetra-plain.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  writeText(obj / "tetra-negative.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\n"
            "f -3 -2 -1\n");
  writeText(obj / "tetra-slashes.obj",
            "# texture coordinates and normals\nmtllib none.mtl\no tetra\ng side\n"
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"
            "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 0.577 0.577 0.577\nusemtl skin\ns 1\n"
            "f 1/1/1 3/3/1 2/2/1\nf 1//2 2//2 4//2\nf 1/1 4/2 3/3\nf 2/2/4 3/3/4 4/1/4\n"
            "l 1 2\np 3\n");
  writeText(obj / "quad-and-pentagon.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -0.5 0.5 0\nv 0.5 0.5 1\n"
            "f 1 2 3 4\nf 1 4 5\nf 1 2 6\nf 2 3 6\nf 3 4 6\nf 4 5 1 6\n");

  // PLY: ASCII, both binary byte orders, with and without colours.
  const int ascii = VTK_ASCII, binary = VTK_BINARY;
  ply(tetrahedron(), plyDir / "tetra-ascii.ply", ascii, false, false);
  ply(tetrahedron(), plyDir / "tetra-binary-le.ply", binary, false, false);
  ply(tetrahedron(), plyDir / "tetra-binary-be.ply", binary, true, false);
  ply(cube(), plyDir / "cube-colors-ascii.ply", ascii, false, true);
  ply(cube(), plyDir / "cube-colors-binary.ply", binary, false, true);
  ply(sphere(), plyDir / "sphere-binary.ply", binary, false, false);

  // STL: ASCII and binary.
  stl(tetrahedron(), stlDir / "tetra-ascii.stl", false);
  stl(tetrahedron(), stlDir / "tetra-binary.stl", true);
  stl(cube(), stlDir / "cube-binary.stl", true);
  stl(sphere(), stlDir / "sphere-binary.stl", true);

  // VTP: every data mode, polygons, strips and lines.
  vtp(tetrahedron(), vtpDir / "tetra-ascii.vtp", VtpMode::Ascii);
  vtp(tetrahedron(), vtpDir / "tetra-inline.vtp", VtpMode::Inline);
  vtp(tetrahedron(), vtpDir / "tetra-appended.vtp", VtpMode::Appended);
  vtp(tetrahedron(), vtpDir / "tetra-compressed.vtp", VtpMode::Compressed);
  vtp(cube(), vtpDir / "cube-ascii.vtp", VtpMode::Ascii);
  vtp(stripAndLine(), vtpDir / "strip-and-line-ascii.vtp", VtpMode::Ascii);
  vtp(sphere(), vtpDir / "sphere-compressed.vtp", VtpMode::Compressed);
  std::cout << "wrote the head seeds under " << root.string() << "\n";
  return 0;
}
