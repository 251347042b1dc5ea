// The conversions of polydata.h that do not copy into new arrays: the HairMesh handed over
// (hairToPolyData(HairMesh&&)) and the arrays of an earlier conversion reused
// (updateHairPolyData). Both must give what the copying hairToPolyData gives, bit for bit.
#include "hair_samples.h"

#include "messages.h"
#include "tuft/error.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/vtk/polydata.h"
#include "tufts.h"

#include <gtest/gtest.h>

#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

using tuft::HairMesh;
using tuft::InvalidInput;
using tuft::test::twoTufts;

using tuft::test::invalidInputMessage;
using tuft::test::lockAt;

namespace {

std::vector<tuft::TuftGeometry> threeLocks() {
  return {lockAt(1, 0), lockAt(2, 4), lockAt(3, 8)};
}

// A swept hairstyle of three tufts; `tipShift` moves every tip a little, which keeps the
// vertex and triangle counts (checked where it matters) but changes the values.
HairMesh sweptLocks(double tipShift = 0.0) {
  std::vector<tuft::TuftGeometry> tufts = threeLocks();
  for (auto& t : tufts) t.controlPoints.back() += tuft::Vec3(tipShift, 0, 0);
  return tuft::sweepHairstyle(tufts, {0, 0, 0}, 1.0, tuft::SweepOptions{});
}

// Class, name, components, tuples and every byte of two arrays.
void expectSameArray(vtkAbstractArray* a, vtkAbstractArray* b, const std::string& what) {
  ASSERT_NE(a, nullptr) << what;
  ASSERT_NE(b, nullptr) << what;
  EXPECT_STREQ(a->GetClassName(), b->GetClassName()) << what;
  EXPECT_EQ(a->GetName() == nullptr, b->GetName() == nullptr) << what;
  if (a->GetName() && b->GetName()) {
    EXPECT_STREQ(a->GetName(), b->GetName()) << what;
  }
  EXPECT_EQ(a->GetDataType(), b->GetDataType()) << what;
  ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents()) << what;
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples()) << what;
  const auto bytes = static_cast<std::size_t>(a->GetNumberOfValues() * a->GetDataTypeSize());
  if (bytes > 0) {
    EXPECT_EQ(std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes), 0) << what;
  }
}

void expectSameAttributes(vtkDataSetAttributes* a, vtkDataSetAttributes* b,
                          const std::string& what) {
  ASSERT_EQ(a->GetNumberOfArrays(), b->GetNumberOfArrays()) << what;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
    expectSameArray(a->GetAbstractArray(i), b->GetAbstractArray(i), what + " " + std::to_string(i));
  for (int attribute : {vtkDataSetAttributes::NORMALS, vtkDataSetAttributes::TCOORDS,
                        vtkDataSetAttributes::SCALARS})
    EXPECT_EQ(a->GetAttribute(attribute) == nullptr, b->GetAttribute(attribute) == nullptr)
        << what << " attribute " << attribute;
  if (a->GetNormals() && b->GetNormals()) {
    EXPECT_STREQ(a->GetNormals()->GetName(), b->GetNormals()->GetName()) << what;
  }
  if (a->GetTCoords() && b->GetTCoords()) {
    EXPECT_STREQ(a->GetTCoords()->GetName(), b->GetTCoords()->GetName()) << what;
  }
}

// Everything hairToPolyData puts into a vtkPolyData.
void expectSamePolyData(vtkPolyData* a, vtkPolyData* b) {
  ASSERT_NE(a->GetPoints(), nullptr);
  ASSERT_NE(b->GetPoints(), nullptr);
  expectSameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData(), "points");
  ASSERT_NE(a->GetPolys(), nullptr);
  ASSERT_NE(b->GetPolys(), nullptr);
  EXPECT_FALSE(a->GetPolys()->IsStorage64Bit());
  EXPECT_FALSE(b->GetPolys()->IsStorage64Bit());
  expectSameArray(a->GetPolys()->GetOffsetsArray(), b->GetPolys()->GetOffsetsArray(), "offsets");
  expectSameArray(a->GetPolys()->GetConnectivityArray(), b->GetPolys()->GetConnectivityArray(),
                  "connectivity");
  EXPECT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  EXPECT_EQ(a->GetNumberOfVerts() + a->GetNumberOfLines() + a->GetNumberOfStrips(), 0);
  EXPECT_EQ(b->GetNumberOfVerts() + b->GetNumberOfLines() + b->GetNumberOfStrips(), 0);
  expectSameAttributes(a->GetPointData(), b->GetPointData(), "point array");
  expectSameAttributes(a->GetCellData(), b->GetCellData(), "cell array");
  vtkFieldData* fa = a->GetFieldData();
  vtkFieldData* fb = b->GetFieldData();
  ASSERT_EQ(fa->GetNumberOfArrays(), fb->GetNumberOfArrays());
  auto* versionA = vtkIntArray::SafeDownCast(fa->GetAbstractArray("FormatVersion"));
  auto* versionB = vtkIntArray::SafeDownCast(fb->GetAbstractArray("FormatVersion"));
  ASSERT_NE(versionA, nullptr);
  ASSERT_NE(versionB, nullptr);
  EXPECT_EQ(versionA->GetValue(0), versionB->GetValue(0));
  auto* nameA = vtkStringArray::SafeDownCast(fa->GetAbstractArray("ProjectName"));
  auto* nameB = vtkStringArray::SafeDownCast(fb->GetAbstractArray("ProjectName"));
  ASSERT_NE(nameA, nullptr);
  ASSERT_NE(nameB, nullptr);
  ASSERT_EQ(nameA->GetNumberOfValues(), 1);
  ASSERT_EQ(nameB->GetNumberOfValues(), 1);
  EXPECT_EQ(nameA->GetValue(0), nameB->GetValue(0));
}

// The data pointers of the polydata's eight mesh arrays, in the HairMesh's order.
std::vector<const void*> arrayPointers(vtkPolyData* pd) {
  vtkPointData* p = pd->GetPointData();
  return {pd->GetPoints()->GetData()->GetVoidPointer(0),
          p->GetArray("Normals")->GetVoidPointer(0),
          p->GetArray("TCoords")->GetVoidPointer(0),
          p->GetArray("Radius")->GetVoidPointer(0),
          p->GetArray("ArcFraction")->GetVoidPointer(0),
          p->GetArray("TuftId")->GetVoidPointer(0),
          pd->GetPolys()->GetConnectivityArray()->GetVoidPointer(0),
          pd->GetCellData()->GetArray("TuftId")->GetVoidPointer(0)};
}

std::vector<const void*> meshPointers(const HairMesh& m) {
  return {m.positions.data(),   m.normals.data(),    m.texCoords.data(), m.radius.data(),
          m.arcFraction.data(), m.vertexTuft.data(), m.triangles.data(), m.triangleTuft.data()};
}

} // namespace

TEST(HairToPolyDataHandOver, SamePolyDataAsTheCopyWithTheMeshsOwnBuffers) {
  HairMesh mesh = sweptLocks();
  ASSERT_EQ(mesh.tufts.size(), 3u);
  ASSERT_GT(mesh.vertexCount(), 100u);
  const vtkSmartPointer<vtkPolyData> copied = tuft::vtk::hairToPolyData(mesh, "locks");
  const std::vector<const void*> buffers = meshPointers(mesh);
  const vtkSmartPointer<vtkPolyData> handed = tuft::vtk::hairToPolyData(std::move(mesh), "locks");
  expectSamePolyData(handed, copied);
  // Not copied: the VTK arrays hold the mesh's own buffers, and the mesh is left empty.
  EXPECT_EQ(arrayPointers(handed), buffers);
  EXPECT_EQ(mesh.vertexCount(), 0u);
  EXPECT_EQ(mesh.triangles.size(), 0u);
  EXPECT_EQ(mesh.triangleTuft.size(), 0u);
  EXPECT_EQ(mesh.vertexTuft.size(), 0u);
  EXPECT_TRUE(mesh.tufts.empty());
  EXPECT_EQ(mesh.byteSize(), 0u);
}

TEST(HairToPolyDataHandOver, HandMadeAndEmptyMeshes) {
  HairMesh two = twoTufts();
  expectSamePolyData(tuft::vtk::hairToPolyData(std::move(two), "bob"),
                     tuft::vtk::hairToPolyData(twoTufts(), "bob"));
  expectSamePolyData(tuft::vtk::hairToPolyData(HairMesh{}, ""),
                     tuft::vtk::hairToPolyData(static_cast<const HairMesh&>(HairMesh{}), ""));
}

TEST(HairToPolyDataHandOver, AnInvalidMeshThrowsAndStaysAsItWas) {
  HairMesh mesh = twoTufts();
  mesh.normals.pop_back();
  const std::vector<const void*> buffers = meshPointers(mesh);
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::hairToPolyData(std::move(mesh), "bob"); }),
            "bob: hair mesh: normals has 11 entries, expected 12");
  EXPECT_EQ(mesh.vertexCount(), 12u);
  EXPECT_EQ(mesh.normals.size(), 11u);
  EXPECT_EQ(mesh.tufts.size(), 2u);
  EXPECT_EQ(meshPointers(mesh), buffers);
}

TEST(HairToPolyDataHandOver, ArraysOutliveThePolyDataAndCanGrow) {
  HairMesh mesh = twoTufts();
  vtkSmartPointer<vtkDataArray> normals;
  vtkSmartPointer<vtkDataArray> radius;
  {
    const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(std::move(mesh), "bob");
    normals = pd->GetPointData()->GetNormals();
    radius = pd->GetPointData()->GetArray("Radius");
  }
  // The polydata is gone; its arrays still hold the values.
  ASSERT_EQ(normals->GetNumberOfTuples(), 12);
  EXPECT_EQ(normals->GetComponent(0, 2), -1.0);
  EXPECT_EQ(normals->GetComponent(5, 2), 1.0);
  // Growing reallocates into VTK's own memory (and gives the handed-over buffer back).
  const double extra[3] = {0.0, 0.6, 0.8};
  for (int i = 0; i < 1000; ++i) normals->InsertNextTuple(extra);
  ASSERT_EQ(normals->GetNumberOfTuples(), 1012);
  EXPECT_EQ(normals->GetComponent(0, 2), -1.0);
  EXPECT_EQ(normals->GetComponent(5, 2), 1.0);
  EXPECT_EQ(normals->GetComponent(1011, 1), 0.6f);
  // Shrinking to nothing frees it too.
  radius->SetNumberOfTuples(0);
  EXPECT_EQ(radius->GetNumberOfTuples(), 0);
}

TEST(UpdateHairPolyData, SameCountsReuseEveryArrayInPlace) {
  const HairMesh first = sweptLocks();
  const HairMesh second = sweptLocks(0.01);
  ASSERT_EQ(second.vertexCount(), first.vertexCount());
  ASSERT_EQ(second.triangleCount(), first.triangleCount());
  ASSERT_NE(second.positions, first.positions);
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(first, "first");
  pd->GetPointData()->AddArray(tuft::vtk::tuftColors(first));
  const std::vector<const void*> before = arrayPointers(pd);
  const void* offsets = pd->GetPolys()->GetOffsetsArray()->GetVoidPointer(0);
  const vtkMTimeType time = pd->GetMTime();

  EXPECT_TRUE(tuft::vtk::updateHairPolyData(second, "second", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(second, "second"));
  EXPECT_EQ(arrayPointers(pd), before);
  EXPECT_EQ(pd->GetPolys()->GetOffsetsArray()->GetVoidPointer(0), offsets);
  EXPECT_EQ(pd->GetPointData()->GetArray("Colors"), nullptr); // not hairToPolyData's
  EXPECT_GT(pd->GetMTime(), time);
  EXPECT_GT(pd->GetPoints()->GetData()->GetMTime(), time);
}

TEST(UpdateHairPolyData, OtherCountsOrAnEmptyPolyDataGetNewArrays) {
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(twoTufts(), "bob");
  const HairMesh locks = sweptLocks();
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(locks, "locks", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(locks, "locks"));
  // The second time the sizes match.
  EXPECT_TRUE(tuft::vtk::updateHairPolyData(locks, "locks", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(locks, "locks"));
  // Back to a smaller mesh, and to none at all.
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(twoTufts(), "bob", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(twoTufts(), "bob"));
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(HairMesh{}, "", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(HairMesh{}, ""));

  const auto fresh = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(locks, "locks", *fresh));
  expectSamePolyData(fresh, tuft::vtk::hairToPolyData(locks, "locks"));
}

TEST(UpdateHairPolyData, IntoTheArraysOfAHandedOverMesh) {
  HairMesh mesh = sweptLocks();
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(std::move(mesh), "locks");
  const std::vector<const void*> before = arrayPointers(pd);
  const HairMesh second = sweptLocks(0.01);
  EXPECT_TRUE(tuft::vtk::updateHairPolyData(second, "locks", *pd));
  EXPECT_EQ(arrayPointers(pd), before);
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(second, "locks"));
}

TEST(UpdateHairPolyData, AnArrayUnderTwoNamesIsNotWrittenTwice) {
  // A hand-made polydata whose point and cell TuftId are one array (12 vertices, 12
  // triangles would fit both): the update must still give hairToPolyData's result.
  HairMesh mesh = twoTufts();
  mesh.triangles.resize(36);
  mesh.triangleTuft.resize(12);
  mesh.tufts[1].triangleCount = 4;
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(mesh, "bob");
  pd->GetCellData()->RemoveArray("TuftId");
  pd->GetCellData()->AddArray(pd->GetPointData()->GetArray("TuftId"));
  mesh.triangleTuft.assign(12, 42);
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(mesh, "bob", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(mesh, "bob"));
  EXPECT_EQ(pd->GetCellData()->GetArray("TuftId")->GetComponent(0, 0), 42.0);
  EXPECT_EQ(pd->GetPointData()->GetArray("TuftId")->GetComponent(0, 0), 7.0);
}

TEST(UpdateHairPolyData, AnInvalidMeshThrowsAndLeavesThePolyDataAsItWas) {
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(twoTufts(), "bob");
  HairMesh bad = twoTufts();
  bad.positions[0].x = std::numeric_limits<float>::infinity();
  bad.radius[0] = 5;
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::updateHairPolyData(bad, "bob", *pd); }),
            "bob: hair mesh: position 0 is not finite");
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(twoTufts(), "bob"));
}

TEST(ValidateHairMesh, FindsEveryBadPositionAndIndexWhereverItIs) {
  // Every component of every position, and every index, in turn: the quick pass over the
  // arrays (four values at a time, then the rest) must see each one, and the message name it.
  const HairMesh good = sweptLocks();
  ASSERT_NE(good.positions.size() * 3 % 4, 0u); // a tail after the last group of four
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  HairMesh mesh = good;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const float kept = mesh.positions[i][c];
      mesh.positions[i][c] = bad[(i + std::size_t(c)) % 3];
      ASSERT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh, "x"); }),
                "x: position " + std::to_string(i) + " is not finite");
      mesh.positions[i][c] = kept;
    }
  }
  const auto vertices = static_cast<std::uint32_t>(good.vertexCount());
  const std::uint32_t badIndex[] = {vertices, vertices + 1, 0x7fffffffu, 0x80000000u, 0xffffffffu};
  if (mesh.triangles.size() % 4 == 0) { // a tail after the last group of four here too
    mesh.triangles.resize(mesh.triangles.size() - 3);
    mesh.triangleTuft.pop_back();
    mesh.tufts.back().triangleCount -= 1;
  }
  ASSERT_NE(mesh.triangles.size() % 4, 0u);
  ASSERT_NO_THROW(tuft::vtk::validateHairMesh(mesh, "x"));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const std::uint32_t kept = mesh.triangles[i];
    const std::uint32_t index = badIndex[i % 5];
    mesh.triangles[i] = index;
    ASSERT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(mesh, "x"); }),
              "x: triangle " + std::to_string(i / 3) + " uses vertex " + std::to_string(index) +
                  " of " + std::to_string(vertices));
    mesh.triangles[i] = vertices - 1; // the largest good index
    EXPECT_NO_THROW(tuft::vtk::validateHairMesh(mesh, "x"));
    mesh.triangles[i] = kept;
  }
  // No vertices at all: any index is out of range.
  HairMesh empty;
  empty.triangles = {0, 0, 0};
  empty.triangleTuft = {1};
  EXPECT_EQ(invalidInputMessage([&] { tuft::vtk::validateHairMesh(empty, "x"); }),
            "x: triangle 0 uses vertex 0 of 0");
}

namespace {

// hairToPolyData followed by the modeler's colours: what both updates must give.
vtkSmartPointer<vtkPolyData> coloredPolyData(const HairMesh& mesh, const std::string& name) {
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(mesh, name);
  pd->GetPointData()->AddArray(tuft::vtk::tuftColors(mesh));
  return pd;
}

// Six locks, and the same six after tufts 1 and 4 were swept again with the same counts (a tip
// moved), tuft 4 in a new colour and under a new id: the same layout.
struct Edit {
  HairMesh before, after;
};
Edit editedLocks() {
  std::vector<tuft::TuftGeometry> tufts;
  for (int i = 0; i < 6; ++i) tufts.push_back(lockAt(i + 1, 4.0 * i));
  Edit e;
  e.before = tuft::sweepHairstyle(tufts, {0, 0, 0}, 1.0, tuft::SweepOptions{});
  tufts[1].controlPoints.back() += tuft::Vec3(0.01, 0, 0);
  tufts[4].controlPoints.back() += tuft::Vec3(0, 0.01, 0);
  tufts[4].color = {200, 100, 50};
  tufts[4].id = 40;
  e.after = tuft::sweepHairstyle(tufts, {0, 0, 0}, 1.0, tuft::SweepOptions{});
  return e;
}

// Whether the two meshes have the same tuft ranges.
bool sameLayout(const HairMesh& a, const HairMesh& b) {
  if (a.tufts.size() != b.tufts.size()) return false;
  for (std::size_t i = 0; i < a.tufts.size(); ++i)
    if (a.tufts[i].firstVertex != b.tufts[i].firstVertex ||
        a.tufts[i].vertexCount != b.tufts[i].vertexCount ||
        a.tufts[i].firstTriangle != b.tufts[i].firstTriangle ||
        a.tufts[i].triangleCount != b.tufts[i].triangleCount)
      return false;
  return true;
}

} // namespace

TEST(UpdateHairPolyData, WithTuftColorsIsTheConversionFollowedByTuftColors) {
  const HairMesh first = sweptLocks();
  const HairMesh second = sweptLocks(0.01);
  ASSERT_EQ(second.vertexCount(), first.vertexCount());
  const auto pd = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_FALSE(tuft::vtk::updateHairPolyData(first, "first", *pd, tuft::vtk::HairColors::PerTuft));
  expectSamePolyData(pd, coloredPolyData(first, "first"));
  const void* colors = pd->GetPointData()->GetArray("Colors")->GetVoidPointer(0);
  const std::vector<const void*> before = arrayPointers(pd);
  // The same counts: every array reused, the colours' too.
  EXPECT_TRUE(tuft::vtk::updateHairPolyData(second, "second", *pd, tuft::vtk::HairColors::PerTuft));
  expectSamePolyData(pd, coloredPolyData(second, "second"));
  EXPECT_EQ(arrayPointers(pd), before);
  EXPECT_EQ(pd->GetPointData()->GetArray("Colors")->GetVoidPointer(0), colors);
  // Without colours again: the array goes.
  EXPECT_TRUE(tuft::vtk::updateHairPolyData(second, "second", *pd));
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(second, "second"));
}

TEST(UpdateHairPolyDataRanges, TheEditedTuftsRangesMakeTheConversionOfTheNewMesh) {
  const Edit e = editedLocks();
  ASSERT_TRUE(sameLayout(e.before, e.after));
  ASSERT_NE(e.before.positions, e.after.positions);
  const vtkSmartPointer<vtkPolyData> pd = coloredPolyData(e.before, "before");
  const std::vector<const void*> before = arrayPointers(pd);
  const void* colors = pd->GetPointData()->GetArray("Colors")->GetVoidPointer(0);
  const vtkMTimeType time = pd->GetMTime();
  const vtkMTimeType radiusTime = pd->GetPointData()->GetArray("Radius")->GetMTime();

  tuft::vtk::updateHairPolyDataRanges(e.after, {1, 4}, "after", *pd,
                                      tuft::vtk::HairColors::PerTuft);
  // Array for array, bit for bit: points, triangles, every point and cell array (the colours
  // included), the field data with the new name.
  expectSamePolyData(pd, coloredPolyData(e.after, "after"));
  EXPECT_EQ(arrayPointers(pd), before);
  EXPECT_EQ(pd->GetPointData()->GetArray("Colors")->GetVoidPointer(0), colors);
  EXPECT_GT(pd->GetMTime(), time);
  EXPECT_GT(pd->GetPointData()->GetArray("Radius")->GetMTime(), radiusTime);
  EXPECT_GT(pd->GetPoints()->GetMTime(), time);
  // The cached range follows the new values.
  double range[2];
  pd->GetCellData()->GetArray("TuftId")->GetRange(range);
  EXPECT_EQ(range[1], 40.0);
}

TEST(UpdateHairPolyDataRanges, WithoutColoursAndWithNoTufts) {
  const Edit e = editedLocks();
  const vtkSmartPointer<vtkPolyData> pd = tuft::vtk::hairToPolyData(e.before, "locks");
  tuft::vtk::updateHairPolyDataRanges(e.after, {4, 1}, "locks", *pd);
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(e.after, "locks"));
  // No tufts: only the name.
  tuft::vtk::updateHairPolyDataRanges(e.after, {}, "renamed", *pd);
  expectSamePolyData(pd, tuft::vtk::hairToPolyData(e.after, "renamed"));
}

TEST(UpdateHairPolyDataRanges, RefusesAnotherLayoutAndBadRangesLeavingThePolyDataAsItWas) {
  const Edit e = editedLocks();
  const vtkSmartPointer<vtkPolyData> pd = coloredPolyData(e.before, "locks");
  const auto unchanged = [&] { expectSamePolyData(pd, coloredPolyData(e.before, "locks")); };
  using tuft::vtk::HairColors;
  using tuft::vtk::updateHairPolyDataRanges;

  const HairMesh other = sweptLocks();
  EXPECT_EQ(invalidInputMessage(
                [&] { updateHairPolyDataRanges(other, {0}, "locks", *pd, HairColors::PerTuft); }),
            "locks: hair mesh: the polydata's points array is not laid out for " +
                std::to_string(other.vertexCount()) + " x 3 values");
  unchanged();
  EXPECT_EQ(invalidInputMessage(
                [&] { updateHairPolyDataRanges(e.after, {6}, "locks", *pd, HairColors::PerTuft); }),
            "locks: hair mesh: tuft index 6 is outside a mesh of 6 tufts");
  HairMesh bad = e.after;
  bad.positions[bad.tufts[4].firstVertex + 3].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(invalidInputMessage([&] {
              updateHairPolyDataRanges(bad, {1, 4}, "locks", *pd, HairColors::PerTuft);
            }),
            "locks: hair mesh: position " + std::to_string(bad.tufts[4].firstVertex + 3) +
                " is not finite");
  unchanged();
  bad = e.after;
  bad.triangles[3 * bad.tufts[1].firstTriangle + 2] = 100000;
  EXPECT_EQ(invalidInputMessage(
                [&] { updateHairPolyDataRanges(bad, {1}, "locks", *pd, HairColors::PerTuft); }),
            "locks: hair mesh: triangle " + std::to_string(bad.tufts[1].firstTriangle) +
                " uses vertex 100000 of " + std::to_string(bad.vertexCount()));
  unchanged();
  // Colours asked for where there are none.
  const vtkSmartPointer<vtkPolyData> plain = tuft::vtk::hairToPolyData(e.before, "locks");
  EXPECT_EQ(invalidInputMessage([&] {
              updateHairPolyDataRanges(e.after, {1}, "locks", *plain, HairColors::PerTuft);
            }),
            "locks: hair mesh: the polydata's Colors array is not laid out for " +
                std::to_string(e.after.vertexCount()) + " x 3 values");
  expectSamePolyData(plain, tuft::vtk::hairToPolyData(e.before, "locks"));
  // An empty polydata has no layout at all.
  const auto empty = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_EQ(invalidInputMessage([&] { updateHairPolyDataRanges(e.after, {1}, "", *empty); }),
            "hair mesh: the polydata's points array is not laid out for " +
                std::to_string(e.after.vertexCount()) + " x 3 values");
}
