//! \file hairview_lod.cpp
//! The view's coarse level of detail of the swept hair (hairview_lod.h).

#include "hairview_lod.h"

#include "tuft/vtk/polydata.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace tuft::modeler {

namespace {

// Runs of equal values: [begin, end) of each, in order.
struct Run {
  vtkIdType begin = 0;
  vtkIdType end = 0;
};

std::vector<Run> runsOf(vtkDataArray* ids) {
  std::vector<Run> runs;
  const vtkIdType n = ids->GetNumberOfTuples();
  auto* ints = vtkIntArray::FastDownCast(ids);
  auto at = [&](vtkIdType i) {
    return ints ? ints->GetValue(i) : static_cast<int>(ids->GetComponent(i, 0));
  };
  for (vtkIdType i = 0; i < n;) {
    const int id = at(i);
    vtkIdType j = i + 1;
    while (j < n && at(j) == id) ++j;
    runs.push_back({i, j});
    i = j;
  }
  return runs;
}

// The coarse copy, for one storage width of the cell array's connectivity.
template <class Index>
vtkSmartPointer<vtkPolyData> coarse(vtkPolyData* hair, const Index* connectivity,
                                    const std::vector<Run>& vertexRuns,
                                    const std::vector<Run>& cellRuns, int ringStep, int sideStep) {
  auto* inPoints = vtkFloatArray::FastDownCast(hair->GetPoints()->GetData());
  auto* inNormals =
      vtkFloatArray::FastDownCast(hair->GetPointData()->GetArray(tuft::vtk::arrays::kNormals));
  auto* inColors = vtkUnsignedCharArray::FastDownCast(
      hair->GetPointData()->GetArray(tuft::vtk::arrays::kColors));
  const float* position = inPoints->GetPointer(0);
  const float* normal = inNormals ? inNormals->GetPointer(0) : nullptr;
  const unsigned char* color = inColors ? inColors->GetPointer(0) : nullptr;

  std::vector<float> positions, normals;
  std::vector<unsigned char> colors;
  std::vector<std::int32_t> triangles;
  positions.reserve(static_cast<std::size_t>(hair->GetNumberOfPoints()));
  triangles.reserve(static_cast<std::size_t>(hair->GetNumberOfCells()));
  // Copies input vertex `v` and returns its new index.
  auto keep = [&](vtkIdType v) {
    const auto index = static_cast<std::int32_t>(positions.size() / 3);
    positions.insert(positions.end(), position + 3 * v, position + 3 * v + 3);
    if (normal) normals.insert(normals.end(), normal + 3 * v, normal + 3 * v + 3);
    if (color) colors.insert(colors.end(), color + 3 * v, color + 3 * v + 3);
    return index;
  };
  auto triangle = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    triangles.push_back(a);
    triangles.push_back(b);
    triangles.push_back(c);
  };

  for (std::size_t t = 0; t < vertexRuns.size() && t < cellRuns.size(); ++t) {
    const vtkIdType first = vertexRuns[t].begin;
    const vtkIdType vertices = vertexRuns[t].end - first;
    const vtkIdType firstCell = cellRuns[t].begin;
    const vtkIdType cells = cellRuns[t].end - firstCell;
    // The root fan (sweep_tube.cpp): the first `sides` triangles all start at the root apex.
    vtkIdType sides = 0;
    while (sides < cells && connectivity[3 * (firstCell + sides)] == first) ++sides;
    const vtkIdType rings = sides > 0 ? (vertices - 2) / sides : 0;
    const bool tube =
        sides >= 3 && rings >= 1 && rings * sides + 2 == vertices && cells == 2 * rings * sides;
    if (!tube) {
      // Not a swept tube: the tuft as it is.
      const auto offset = static_cast<std::int32_t>(positions.size() / 3);
      for (vtkIdType v = first; v < first + vertices; ++v) keep(v);
      for (vtkIdType c = 3 * firstCell; c < 3 * (firstCell + cells); ++c)
        triangles.push_back(offset + static_cast<std::int32_t>(connectivity[c] - first));
      continue;
    }
    const vtkIdType step = std::max<vtkIdType>(1, std::min<vtkIdType>(sideStep, sides / 3));
    std::vector<vtkIdType> around;
    for (vtkIdType j = 0; j < sides; j += step) around.push_back(j);
    std::vector<vtkIdType> along;
    for (vtkIdType k = 0; k < rings; k += ringStep) along.push_back(k);
    if (along.back() != rings - 1) along.push_back(rings - 1);

    const std::int32_t root = keep(first);
    const auto m = static_cast<std::int32_t>(around.size());
    const std::int32_t firstRing = root + 1;
    for (vtkIdType k : along)
      for (vtkIdType j : around) keep(first + 1 + k * sides + j);
    const std::int32_t tip = keep(first + 1 + rings * sides);
    // The triangles of sweep_tube.cpp on the kept rings: the root fan, the bands, the tip fan.
    for (std::int32_t j = 0; j < m; ++j) triangle(root, firstRing + (j + 1) % m, firstRing + j);
    for (std::size_t r = 0; r + 1 < along.size(); ++r) {
      const std::int32_t here = firstRing + static_cast<std::int32_t>(r) * m;
      for (std::int32_t j = 0; j < m; ++j) {
        const std::int32_t j1 = (j + 1) % m;
        triangle(here + j, here + j1, here + m + j1);
        triangle(here + j, here + m + j1, here + m + j);
      }
    }
    const std::int32_t lastRing = firstRing + static_cast<std::int32_t>(along.size() - 1) * m;
    for (std::int32_t j = 0; j < m; ++j) triangle(lastRing + j, lastRing + (j + 1) % m, tip);
  }

  auto out = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkFloatArray>::New();
  points->SetNumberOfComponents(3);
  points->SetNumberOfTuples(static_cast<vtkIdType>(positions.size() / 3));
  std::copy(positions.begin(), positions.end(), points->GetPointer(0));
  auto coordinates = vtkSmartPointer<vtkPoints>::New();
  coordinates->SetData(points);
  out->SetPoints(coordinates);
  if (normal) {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(tuft::vtk::arrays::kNormals);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(normals.size() / 3));
    std::copy(normals.begin(), normals.end(), array->GetPointer(0));
    out->GetPointData()->SetNormals(array);
  }
  if (color) {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName(tuft::vtk::arrays::kColors);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(colors.size() / 3));
    std::copy(colors.begin(), colors.end(), array->GetPointer(0));
    out->GetPointData()->AddArray(array);
  }
  const auto count = static_cast<vtkIdType>(triangles.size() / 3);
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfTuples(count + 1);
  for (vtkIdType i = 0; i <= count; ++i) offsets->SetValue(i, static_cast<std::int32_t>(3 * i));
  auto indices = vtkSmartPointer<vtkTypeInt32Array>::New();
  indices->SetNumberOfTuples(static_cast<vtkIdType>(triangles.size()));
  std::copy(triangles.begin(), triangles.end(), indices->GetPointer(0));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, indices);
  out->SetPolys(polys);
  return out;
}

} // namespace

vtkSmartPointer<vtkPolyData> coarseHair(vtkPolyData* hair, int ringStep, int sideStep) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (!hair || hair->GetNumberOfCells() == 0 || !hair->GetPoints()) return out;
  vtkDataArray* vertexTuft = hair->GetPointData()->GetArray(tuft::vtk::arrays::kTuftId);
  vtkDataArray* cellTuft = hair->GetCellData()->GetArray(tuft::vtk::arrays::kTuftId);
  vtkCellArray* polys = hair->GetPolys();
  const bool triangles = polys && polys->GetNumberOfCells() == hair->GetNumberOfCells() &&
                         polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells();
  if (!vertexTuft || !cellTuft || !triangles ||
      !vtkFloatArray::FastDownCast(hair->GetPoints()->GetData())) {
    // Not the swept hair's layout: drawn as it is.
    out->ShallowCopy(hair);
    return out;
  }
  ringStep = std::max(1, ringStep);
  sideStep = std::max(1, sideStep);
  const std::vector<Run> vertexRuns = runsOf(vertexTuft);
  const std::vector<Run> cellRuns = runsOf(cellTuft);
  if (polys->IsStorage64Bit())
    return coarse(hair, polys->GetConnectivityArray64()->GetPointer(0), vertexRuns, cellRuns,
                  ringStep, sideStep);
  return coarse(hair, polys->GetConnectivityArray32()->GetPointer(0), vertexRuns, cellRuns,
                ringStep, sideStep);
}

vtkSmartPointer<vtkPolyData> coarseHead(vtkPolyData* head, double keep) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (!head) return out;
  vtkCellArray* polys = head->GetPolys();
  const vtkIdType cells = head->GetNumberOfCells();
  const bool triangles = polys && polys->GetNumberOfCells() == cells &&
                         polys->GetNumberOfConnectivityIds() == 3 * cells;
  if (!triangles || cells < kMinCoarseHeadTriangles || !(keep > 0.0 && keep < 1.0)) {
    out->ShallowCopy(head);
    return out;
  }
  auto decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
  decimate->SetInputData(head);
  decimate->SetTargetReduction(1.0 - keep);
  decimate->VolumePreservationOn();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(decimate->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOff(); // the head is outward-oriented, and decimation keeps that
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  out->ShallowCopy(normals->GetOutput());
  return out;
}

vtkStandardNewMacro(CoarseHairFilter);

int CoarseHairFilter::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                  vtkInformationVector* output) {
  vtkPolyData* in = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* out = vtkPolyData::GetData(output);
  if (!in || !out) return 0;
  out->ShallowCopy(coarseHair(in));
  ++executions_;
  return 1;
}

vtkStandardNewMacro(CoarseHeadFilter);

int CoarseHeadFilter::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                  vtkInformationVector* output) {
  vtkPolyData* in = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* out = vtkPolyData::GetData(output);
  if (!in || !out) return 0;
  out->ShallowCopy(coarseHead(in));
  ++executions_;
  return 1;
}

} // namespace tuft::modeler
