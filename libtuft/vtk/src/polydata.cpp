#include "tuft/vtk/polydata.h"

#include "tuft/error.h"
#include "tuft/project.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace tuft::vtk {

namespace {

// The copies below reinterpret the mesh's arrays as flat float/int runs.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "glm::vec3 must be tightly packed");
static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "glm::vec2 must be tightly packed");
static_assert(sizeof(int) == sizeof(std::int32_t), "vtkIntArray must hold 32-bit ids");

void requireSize(std::size_t actual, std::size_t expected, const char* what,
                 const std::string& source) {
  if (actual != expected) {
    throw InvalidInput(source + ": " + what + " has " + std::to_string(actual) +
                       " entries, expected " + std::to_string(expected));
  }
}

template <typename Array>
vtkSmartPointer<Array> makeArray(const char* name, int components, std::size_t tuples,
                                 const void* data, std::size_t bytes) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
  if (bytes > 0) std::memcpy(array->GetVoidPointer(0), data, bytes);
  return array;
}

} // namespace

void validateHairMesh(const HairMesh& mesh, const std::string& source) {
  const std::size_t vertices = mesh.positions.size();
  requireSize(mesh.normals.size(), vertices, "normals", source);
  requireSize(mesh.texCoords.size(), vertices, "texCoords", source);
  requireSize(mesh.radius.size(), vertices, "radius", source);
  requireSize(mesh.arcFraction.size(), vertices, "arcFraction", source);
  requireSize(mesh.vertexTuft.size(), vertices, "vertexTuft", source);
  if (mesh.triangles.size() % 3 != 0) {
    throw InvalidInput(source + ": triangles has " + std::to_string(mesh.triangles.size()) +
                       " indices, not a multiple of 3");
  }
  requireSize(mesh.triangleTuft.size(), mesh.triangleCount(), "triangleTuft", source);
  // vtkTypeInt32Array offsets reach 3 * triangles; both must stay below 2^31.
  constexpr std::size_t limit = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (vertices > limit || mesh.triangles.size() > limit) {
    throw InvalidInput(source + ": " + std::to_string(vertices) + " vertices and " +
                       std::to_string(mesh.triangleCount()) +
                       " triangles exceed the 32-bit index range");
  }
  for (std::size_t i = 0; i < vertices; ++i) {
    const glm::vec3& p = mesh.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw InvalidInput(source + ": position " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.triangles[i] >= vertices) {
      throw InvalidInput(source + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                         std::to_string(mesh.triangles[i]) + " of " + std::to_string(vertices));
    }
  }
  for (std::size_t i = 0; i < mesh.tufts.size(); ++i) {
    const TuftRange& r = mesh.tufts[i];
    if (std::size_t(r.firstVertex) + r.vertexCount > vertices ||
        std::size_t(r.firstTriangle) + r.triangleCount > mesh.triangleCount()) {
      throw InvalidInput(source + ": tufts[" + std::to_string(i) + "] (id " +
                         std::to_string(r.tuftId) + ") lies outside the mesh arrays");
    }
  }
}

vtkSmartPointer<vtkPolyData> hairToPolyData(const HairMesh& mesh, const std::string& projectName) {
  validateHairMesh(mesh, projectName.empty() ? "hair mesh" : projectName + ": hair mesh");
  const std::size_t vertices = mesh.vertexCount();
  const std::size_t triangles = mesh.triangleCount();

  auto polyData = vtkSmartPointer<vtkPolyData>::New();

  auto positions = makeArray<vtkFloatArray>("Points", 3, vertices, mesh.positions.data(),
                                            vertices * sizeof(glm::vec3));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(positions);
  polyData->SetPoints(points);

  // Offsets 0, 3, 6, ... and the indices as they are: one memcpy, no per-cell insertion.
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(triangles + 1));
  std::int32_t* offset = offsets->GetPointer(0);
  for (std::size_t i = 0; i <= triangles; ++i) offset[i] = static_cast<std::int32_t>(3 * i);
  // Indices were checked to be below 2^31, so the unsigned bits read the same as signed.
  auto connectivity =
      makeArray<vtkTypeInt32Array>("Connectivity", 1, mesh.triangles.size(), mesh.triangles.data(),
                                   mesh.triangles.size() * sizeof(std::uint32_t));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  polyData->SetPolys(polys);

  vtkPointData* pointData = polyData->GetPointData();
  pointData->SetNormals(makeArray<vtkFloatArray>(arrays::kNormals, 3, vertices, mesh.normals.data(),
                                                 vertices * sizeof(glm::vec3)));
  pointData->SetTCoords(makeArray<vtkFloatArray>(
      arrays::kTCoords, 2, vertices, mesh.texCoords.data(), vertices * sizeof(glm::vec2)));
  pointData->AddArray(makeArray<vtkFloatArray>(arrays::kRadius, 1, vertices, mesh.radius.data(),
                                               vertices * sizeof(float)));
  pointData->AddArray(makeArray<vtkFloatArray>(arrays::kArcFraction, 1, vertices,
                                               mesh.arcFraction.data(), vertices * sizeof(float)));
  pointData->AddArray(makeArray<vtkIntArray>(arrays::kTuftId, 1, vertices, mesh.vertexTuft.data(),
                                             vertices * sizeof(std::int32_t)));
  polyData->GetCellData()->AddArray(makeArray<vtkIntArray>(
      arrays::kTuftId, 1, triangles, mesh.triangleTuft.data(), triangles * sizeof(std::int32_t)));

  auto version = vtkSmartPointer<vtkIntArray>::New();
  version->SetName(arrays::kFormatVersion);
  version->InsertNextValue(kProjectFormatVersion);
  auto name = vtkSmartPointer<vtkStringArray>::New();
  name->SetName(arrays::kProjectName);
  name->InsertNextValue(projectName);
  polyData->GetFieldData()->AddArray(version);
  polyData->GetFieldData()->AddArray(name);
  return polyData;
}

vtkSmartPointer<vtkUnsignedCharArray> tuftColors(const HairMesh& mesh) {
  const Color fallback;
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName(arrays::kColors);
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertexCount()));
  unsigned char* rgb = colors->GetPointer(0);
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
    rgb[3 * i] = fallback.r;
    rgb[3 * i + 1] = fallback.g;
    rgb[3 * i + 2] = fallback.b;
  }
  for (const TuftRange& range : mesh.tufts) {
    const std::size_t end = std::min<std::size_t>(
        std::size_t(range.firstVertex) + range.vertexCount, mesh.vertexCount());
    for (std::size_t i = range.firstVertex; i < end; ++i) {
      rgb[3 * i] = range.color.r;
      rgb[3 * i + 1] = range.color.g;
      rgb[3 * i + 2] = range.color.b;
    }
  }
  return colors;
}

} // namespace tuft::vtk
