#include "hair_samples.h"

#include "messages.h"
#include "tuft/error.h"
#include "tuft/project.h"
#include "tuft/vtk/polydata.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>
#include <string>

using tuft::HairMesh;
using tuft::InvalidInput;
using tuft::test::twoTufts;
namespace names = tuft::vtk::arrays;

using tuft::test::invalidInputMessage;

TEST(HairToPolyData, PointsAndTrianglesAreCopiedExactly) {
  const HairMesh mesh = twoTufts();
  vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(mesh, "bob");
  ASSERT_EQ(pd->GetNumberOfPoints(), 12);
  EXPECT_EQ(pd->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(pd->GetNumberOfPolys(), 16);
  EXPECT_EQ(pd->GetNumberOfCells(), 16);
  EXPECT_EQ(pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfStrips(), 0);
  for (vtkIdType i = 0; i < 12; ++i) {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], mesh.positions[i][c]) << "point " << i;
  }
  // 32-bit offsets and connectivity, as built with SetData.
  vtkCellArray* polys = pd->GetPolys();
  EXPECT_FALSE(polys->IsStorage64Bit());
  EXPECT_EQ(polys->GetOffsetsArray()->GetNumberOfTuples(), 17);
  EXPECT_EQ(polys->GetConnectivityArray()->GetNumberOfTuples(), 48);
  for (vtkIdType c = 0; c < 16; ++c) {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(c, count, ids);
    ASSERT_EQ(count, 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(ids[k], vtkIdType(mesh.triangles[3 * c + k]));
  }
  double b[6];
  pd->GetBounds(b);
  EXPECT_EQ(b[0], -1);
  EXPECT_EQ(b[1], 4);
  EXPECT_EQ(b[2], -1);
  EXPECT_EQ(b[3], 1);
  EXPECT_EQ(b[4], -1);
  EXPECT_EQ(b[5], 1);
}

TEST(HairToPolyData, PointArraysHaveNamesTypesAndValues) {
  const HairMesh mesh = twoTufts();
  vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(mesh, "bob");
  vtkPointData* pointData = pd->GetPointData();
  EXPECT_EQ(pointData->GetNumberOfArrays(), 5);

  vtkDataArray* normals = pointData->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_EQ(normals->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(normals->GetNumberOfComponents(), 3);
  EXPECT_EQ(normals->GetNumberOfTuples(), 12);
  EXPECT_EQ(normals->GetComponent(0, 2), -1.0); // root apex points down
  EXPECT_EQ(normals->GetComponent(5, 2), 1.0);  // tip apex points up

  vtkDataArray* tcoords = pointData->GetTCoords();
  ASSERT_NE(tcoords, nullptr);
  EXPECT_STREQ(tcoords->GetName(), "TCoords");
  EXPECT_EQ(tcoords->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(tcoords->GetNumberOfComponents(), 2);
  EXPECT_EQ(tcoords->GetNumberOfTuples(), 12);
  EXPECT_EQ(tcoords->GetComponent(3, 0), 0.5); // ring vertex 2 of 4
  EXPECT_EQ(tcoords->GetComponent(3, 1), 0.5);

  vtkDataArray* radius = pointData->GetArray("Radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(radius->GetNumberOfComponents(), 1);
  EXPECT_EQ(radius->GetComponent(0, 0), 0.0);
  EXPECT_EQ(radius->GetComponent(1, 0), 1.0);

  vtkDataArray* s = pointData->GetArray("ArcFraction");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(s->GetComponent(2, 0), 0.5);
  EXPECT_EQ(s->GetComponent(11, 0), 1.0);

  vtkDataArray* tuftId = pointData->GetArray("TuftId");
  ASSERT_NE(tuftId, nullptr);
  EXPECT_EQ(tuftId->GetDataType(), VTK_INT);
  EXPECT_EQ(tuftId->GetNumberOfTuples(), 12);
  EXPECT_EQ(tuftId->GetComponent(5, 0), 7);
  EXPECT_EQ(tuftId->GetComponent(6, 0), 9);
}

TEST(HairToPolyData, CellTuftIdAndFieldData) {
  vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(twoTufts(), "anime bob");
  vtkDataArray* cellTuft = pd->GetCellData()->GetArray("TuftId");
  ASSERT_NE(cellTuft, nullptr);
  EXPECT_EQ(cellTuft->GetDataType(), VTK_INT);
  EXPECT_EQ(cellTuft->GetNumberOfTuples(), 16);
  EXPECT_EQ(cellTuft->GetComponent(7, 0), 7);
  EXPECT_EQ(cellTuft->GetComponent(8, 0), 9);

  auto* version = vtkIntArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("FormatVersion"));
  ASSERT_NE(version, nullptr);
  ASSERT_EQ(version->GetNumberOfTuples(), 1);
  EXPECT_EQ(version->GetValue(0), tuft::kProjectFormatVersion);
  auto* name = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("ProjectName"));
  ASSERT_NE(name, nullptr);
  ASSERT_EQ(name->GetNumberOfValues(), 1);
  EXPECT_EQ(name->GetValue(0), "anime bob");
}

TEST(HairToPolyData, EmptyMeshGivesEmptyPolyDataWithFieldData) {
  vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(HairMesh{}, "empty");
  EXPECT_EQ(pd->GetNumberOfPoints(), 0);
  EXPECT_EQ(pd->GetNumberOfCells(), 0);
  EXPECT_NE(pd->GetPointData()->GetNormals(), nullptr);
  EXPECT_NE(pd->GetFieldData()->GetAbstractArray("ProjectName"), nullptr);
}

TEST(HairToPolyData, RejectsInconsistentSizes) {
  HairMesh mesh = twoTufts();
  mesh.normals.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::hairToPolyData(mesh, "bob"); }),
            "bob: hair mesh: normals has 11 entries, expected 12");

  mesh = twoTufts();
  mesh.texCoords.push_back({0, 0});
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh); }),
            "hair mesh: texCoords has 13 entries, expected 12");

  mesh = twoTufts();
  mesh.triangles.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh); }),
            "hair mesh: triangles has 47 indices, not a multiple of 3");

  mesh = twoTufts();
  mesh.triangleTuft.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh); }),
            "hair mesh: triangleTuft has 15 entries, expected 16");

  mesh = twoTufts();
  mesh.radius.clear();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh); }),
            "hair mesh: radius has 0 entries, expected 12");
}

TEST(HairToPolyData, RejectsIndexOutOfRangeNonFinitePointsAndBadRanges) {
  HairMesh mesh = twoTufts();
  mesh.triangles[3 * 3 + 1] = 12;
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh, "x"); }),
            "x: triangle 3 uses vertex 12 of 12");

  mesh = twoTufts();
  mesh.positions[4].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh, "x"); }),
            "x: position 4 is not finite");

  mesh = twoTufts();
  mesh.tufts[1].vertexCount = 7;
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh, "x"); }),
            "x: tufts[1] (id 9) lies outside the mesh arrays");

  EXPECT_NO_THROW(tuft::vtk::validateHairMesh(twoTufts()));
}

TEST(TuftColors, EachVertexTakesItsTuftsColour) {
  HairMesh mesh = twoTufts();
  // A vertex outside every range keeps the default tuft colour.
  mesh.tufts[1].vertexCount = 5;
  vtkSmartPointer<vtkUnsignedCharArray> colors = tuft::vtk::tuftColors(mesh);
  EXPECT_STREQ(colors->GetName(), "Colors");
  ASSERT_EQ(colors->GetNumberOfComponents(), 3);
  ASSERT_EQ(colors->GetNumberOfTuples(), 12);
  for (vtkIdType i = 0; i < 12; ++i) {
    const tuft::Color expected = i < 6    ? tuft::test::kRed
                                 : i < 11 ? tuft::test::kGreen
                                          : tuft::Color{};
    EXPECT_EQ(colors->GetValue(3 * i), expected.r) << "vertex " << i;
    EXPECT_EQ(colors->GetValue(3 * i + 1), expected.g) << "vertex " << i;
    EXPECT_EQ(colors->GetValue(3 * i + 2), expected.b) << "vertex " << i;
  }
}
