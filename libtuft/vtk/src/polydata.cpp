#include "tuft/vtk/polydata.h"

#include "polydata_checks.h"

#include "tuft/error.h"
#include "tuft/memory.h"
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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <mutex>
#include <typeinfo>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tuft::vtk {

using detail::requireArraySizes;
using detail::validateTuftRange;

namespace {

// The copies below reinterpret the mesh's arrays as flat float/int runs.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "glm::vec3 must be tightly packed");
static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "glm::vec2 must be tightly packed");
static_assert(sizeof(int) == sizeof(std::int32_t), "vtkIntArray must hold 32-bit ids");

std::string meshSource(const std::string& projectName) {
  return projectName.empty() ? "hair mesh" : projectName + ": hair mesh";
}

// The arrays of one converted hairstyle, before they are put together.
struct HairArrays {
  vtkSmartPointer<vtkFloatArray> positions, normals, texCoords, radius, arcFraction;
  vtkSmartPointer<vtkIntArray> vertexTuft, triangleTuft;
  vtkSmartPointer<vtkTypeInt32Array> offsets, connectivity;
};

// Cell offsets 0, 3, 6, ..., 3 * triangles: every cell a triangle.
void writeOffsets(vtkTypeInt32Array& offsets, std::size_t triangles) {
  offsets.SetNumberOfValues(static_cast<vtkIdType>(triangles + 1));
  std::int32_t* offset = offsets.GetPointer(0);
  for (std::size_t i = 0; i <= triangles; ++i) offset[i] = static_cast<std::int32_t>(3 * i);
  offsets.Modified();
}

// Puts the arrays together in the one layout every conversion has: the same arrays in the
// same order, whichever way they were made.
void assemble(const HairArrays& a, const std::string& projectName, vtkPolyData& polyData) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(a.positions);
  polyData.SetPoints(points);
  // Offsets and indices as they are: no per-cell insertion.
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(a.offsets, a.connectivity);
  polyData.SetPolys(polys);

  vtkPointData* pointData = polyData.GetPointData();
  pointData->SetNormals(a.normals);
  pointData->SetTCoords(a.texCoords);
  pointData->AddArray(a.radius);
  pointData->AddArray(a.arcFraction);
  pointData->AddArray(a.vertexTuft);
  polyData.GetCellData()->AddArray(a.triangleTuft);

  auto version = vtkSmartPointer<vtkIntArray>::New();
  version->SetName(arrays::kFormatVersion);
  version->InsertNextValue(kProjectFormatVersion);
  auto name = vtkSmartPointer<vtkStringArray>::New();
  name->SetName(arrays::kProjectName);
  name->InsertNextValue(projectName);
  polyData.GetFieldData()->AddArray(version);
  polyData.GetFieldData()->AddArray(name);
}

void releaseHandedOver(void* data);

// Makes `array` use `count` values at `buffer`, which the registry below owns: VTK never
// frees it itself (save = 1, set first) but calls releaseHandedOver when it lets go of it.
template <typename Array>
void wrapBuffer(Array& array, typename Array::ValueType* buffer, vtkIdType count) {
  array.SetArray(buffer, count, 1);
  array.SetArrayFreeFunction(releaseHandedOver);
}

// The owners of the buffers that hairToPolyData(HairMesh&&) hands to VTK arrays, and of
// those the other conversions allocate for them. VTK calls an array's free function with
// nothing but the data pointer, so whatever owns the buffer (the mesh's vector, or a new[]
// array) is kept here under that pointer until VTK lets go of it.
class HandedOverBuffers {
public:
  template <class T> void* keep(MeshArray<T>&& values) {
    // Moving a vector keeps its buffer: the pointer VTK gets is the mesh's own.
    auto owner = std::make_shared<MeshArray<T>>(std::move(values));
    void* data = owner->data();
    keep(data, std::move(owner));
    return data;
  }
  //! A new buffer of `count` values, not initialised (every value is written next), with
  //! huge pages advised when it is large.
  template <class V> V* allocate(std::size_t count) {
    // The deleter frees the buffer should the owner itself fail to allocate.
    V* data = new V[count];
    std::shared_ptr<void> owner(data, [](void* p) { delete[] static_cast<V*>(p); });
    adviseHugePages(data, count * sizeof(V));
    keep(data, std::move(owner));
    return data;
  }
  void release(void* data) {
    std::shared_ptr<void> owner;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto it = owners_.find(data);
      if (it == owners_.end()) return;
      owner = std::move(it->second);
      owners_.erase(it);
    }
    // The vector is freed here, outside the lock.
  }

private:
  void keep(const void* data, std::shared_ptr<void> owner) {
    const std::lock_guard<std::mutex> lock(mutex_);
    owners_.emplace(data, std::move(owner));
  }

  std::mutex mutex_;
  std::unordered_map<const void*, std::shared_ptr<void>> owners_;
};

// Never destroyed: a VTK array may be released during static destruction, after any static
// object of this file would be gone.
HandedOverBuffers& handedOverBuffers() {
  static auto* buffers = new HandedOverBuffers;
  return *buffers;
}

void releaseHandedOver(void* data) {
  handedOverBuffers().release(data);
}

// A VTK array that takes over `values` (left empty) without copying; it frees them with
// releaseHandedOver when it is deleted or reallocates.
template <typename Array, typename T>
vtkSmartPointer<Array> handOver(const char* name, int components, MeshArray<T>& values) {
  using Value = typename Array::ValueType;
  static_assert(sizeof(T) % sizeof(Value) == 0, "a mesh element must be whole VTK values");
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  if (values.empty()) {
    MeshArray<T>().swap(values);
    array->SetNumberOfTuples(0);
    return array;
  }
  const auto count = static_cast<vtkIdType>(values.size() * (sizeof(T) / sizeof(Value)));
  wrapBuffer(*array, static_cast<Value*>(handedOverBuffers().keep(std::move(values))), count);
  return array;
}

// A VTK array of `tuples` x `components` values copied from `data`, in a buffer of the
// registry's (huge pages advised when large: faulting in a new array's 4 KiB pages one at a
// time costs more than copying into it).
template <typename Array>
vtkSmartPointer<Array> copiedArray(const char* name, int components, std::size_t tuples,
                                   const void* data) {
  using Value = typename Array::ValueType;
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const std::size_t count = tuples * std::size_t(components);
  if (count == 0) {
    array->SetNumberOfTuples(0);
    return array;
  }
  Value* buffer = handedOverBuffers().allocate<Value>(count);
  std::memcpy(buffer, data, count * sizeof(Value));
  wrapBuffer(*array, buffer, static_cast<vtkIdType>(count));
  return array;
}

// New cell offsets 0, 3, 6, ..., 3 * triangles, in a buffer of the registry's.
vtkSmartPointer<vtkTypeInt32Array> newOffsets(std::size_t triangles) {
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  std::int32_t* offset = handedOverBuffers().allocate<std::int32_t>(triangles + 1);
  for (std::size_t i = 0; i <= triangles; ++i) offset[i] = static_cast<std::int32_t>(3 * i);
  wrapBuffer(*offsets, offset, static_cast<vtkIdType>(triangles + 1));
  return offsets;
}

// What updateHairPolyData has reused so far.
struct Reuse {
  bool all = true;                            //!< no array had to be made anew
  std::vector<const vtkAbstractArray*> taken; //!< arrays already written (one array may sit
                                              //!< under two names in a hand-made polydata)
};

// `previous` when it is an Array (exactly) of `components` x `tuples` not taken yet, else
// null (and `reuse.all` false).
template <typename Array>
Array* reusable(vtkAbstractArray* previous, int components, std::size_t tuples, Reuse& reuse) {
  if (previous && typeid(*previous) == typeid(Array) &&
      previous->GetNumberOfComponents() == components &&
      previous->GetNumberOfTuples() == static_cast<vtkIdType>(tuples) &&
      std::find(reuse.taken.begin(), reuse.taken.end(), previous) == reuse.taken.end()) {
    reuse.taken.push_back(previous);
    return static_cast<Array*>(previous);
  }
  reuse.all = false;
  return nullptr;
}

// copiedArray's array, written into `previous` when it is reusable.
template <typename Array>
vtkSmartPointer<Array> reuseOrCopy(vtkAbstractArray* previous, const char* name, int components,
                                   std::size_t tuples, const void* data, Reuse& reuse) {
  Array* array = reusable<Array>(previous, components, tuples, reuse);
  if (!array) return copiedArray<Array>(name, components, tuples, data);
  array->SetName(name);
  const std::size_t count = tuples * std::size_t(components);
  if (count > 0)
    std::memcpy(array->GetVoidPointer(0), data, count * sizeof(typename Array::ValueType));
  array->DataChanged();
  array->Modified();
  return array;
}

// Every vertex's colour: its tuft's (mesh.tufts), the default tuft colour outside every range.
void fillColor(unsigned char* rgb, std::size_t count, const Color& color) {
  for (std::size_t i = 0; i < count; ++i) {
    rgb[3 * i] = color.r;
    rgb[3 * i + 1] = color.g;
    rgb[3 * i + 2] = color.b;
  }
}

void writeTuftColors(const HairMesh& mesh, unsigned char* rgb) {
  fillColor(rgb, mesh.vertexCount(), Color{});
  for (const TuftRange& range : mesh.tufts) {
    const std::size_t end = std::min<std::size_t>(
        std::size_t(range.firstVertex) + range.vertexCount, mesh.vertexCount());
    if (range.firstVertex < end)
      fillColor(rgb + 3 * std::size_t(range.firstVertex), end - range.firstVertex, range.color);
  }
}

// The arrays updateHairPolyDataRanges writes into.
struct RangeArrays {
  vtkFloatArray *points = nullptr, *normals = nullptr, *texCoords = nullptr, *radius = nullptr,
                *arcFraction = nullptr;
  vtkIntArray *vertexTuft = nullptr, *triangleTuft = nullptr;
  vtkTypeInt32Array* connectivity = nullptr;
  vtkUnsignedCharArray* colors = nullptr;
};

// `array` as an Array (exactly) of `components` x `tuples`; throws InvalidInput otherwise.
template <typename Array>
Array* layoutArray(vtkAbstractArray* array, int components, std::size_t tuples, const char* what,
                   const std::string& source) {
  if (!array || typeid(*array) != typeid(Array) || array->GetNumberOfComponents() != components ||
      array->GetNumberOfTuples() != static_cast<vtkIdType>(tuples)) {
    throw InvalidInput(source + ": the polydata's " + what + " array is not laid out for " +
                       std::to_string(tuples) + " x " + std::to_string(components) + " values");
  }
  return static_cast<Array*>(array);
}

// Copies `count` mesh elements (each whole VTK values) to the array's tuple `first` on.
template <typename T, typename Array>
void copyValues(const T* from, std::size_t count, Array& array, std::size_t first) {
  using Value = typename Array::ValueType;
  static_assert(sizeof(T) % sizeof(Value) == 0, "a mesh element must be whole VTK values");
  constexpr std::size_t per = sizeof(T) / sizeof(Value);
  if (count > 0)
    std::memcpy(array.GetPointer(0) + per * first, static_cast<const void*>(from),
                count * sizeof(T));
}

} // namespace

vtkSmartPointer<vtkPolyData> hairToPolyData(const HairMesh& mesh, const std::string& projectName) {
  validateHairMesh(mesh, meshSource(projectName));
  const std::size_t vertices = mesh.vertexCount();
  const std::size_t triangles = mesh.triangleCount();
  HairArrays a;
  a.positions = copiedArray<vtkFloatArray>("Points", 3, vertices, mesh.positions.data());
  a.offsets = newOffsets(triangles);
  // Indices were checked to be below 2^31, so the unsigned bits read the same as signed.
  a.connectivity = copiedArray<vtkTypeInt32Array>("Connectivity", 1, mesh.triangles.size(),
                                                  mesh.triangles.data());
  a.normals = copiedArray<vtkFloatArray>(arrays::kNormals, 3, vertices, mesh.normals.data());
  a.texCoords = copiedArray<vtkFloatArray>(arrays::kTCoords, 2, vertices, mesh.texCoords.data());
  a.radius = copiedArray<vtkFloatArray>(arrays::kRadius, 1, vertices, mesh.radius.data());
  a.arcFraction =
      copiedArray<vtkFloatArray>(arrays::kArcFraction, 1, vertices, mesh.arcFraction.data());
  a.vertexTuft = copiedArray<vtkIntArray>(arrays::kTuftId, 1, vertices, mesh.vertexTuft.data());
  a.triangleTuft =
      copiedArray<vtkIntArray>(arrays::kTuftId, 1, triangles, mesh.triangleTuft.data());
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  assemble(a, projectName, *polyData);
  return polyData;
}

vtkSmartPointer<vtkPolyData> hairToPolyData(HairMesh&& mesh, const std::string& projectName) {
  validateHairMesh(mesh, meshSource(projectName));
  const std::size_t triangles = mesh.triangleCount();
  HairArrays a;
  a.positions = handOver<vtkFloatArray>("Points", 3, mesh.positions);
  a.offsets = newOffsets(triangles);
  a.connectivity = handOver<vtkTypeInt32Array>("Connectivity", 1, mesh.triangles);
  a.normals = handOver<vtkFloatArray>(arrays::kNormals, 3, mesh.normals);
  a.texCoords = handOver<vtkFloatArray>(arrays::kTCoords, 2, mesh.texCoords);
  a.radius = handOver<vtkFloatArray>(arrays::kRadius, 1, mesh.radius);
  a.arcFraction = handOver<vtkFloatArray>(arrays::kArcFraction, 1, mesh.arcFraction);
  a.vertexTuft = handOver<vtkIntArray>(arrays::kTuftId, 1, mesh.vertexTuft);
  a.triangleTuft = handOver<vtkIntArray>(arrays::kTuftId, 1, mesh.triangleTuft);
  mesh.tufts.clear();
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  assemble(a, projectName, *polyData);
  return polyData;
}

bool updateHairPolyData(const HairMesh& mesh, const std::string& projectName, vtkPolyData& polyData,
                        HairColors colors) {
  validateHairMesh(mesh, meshSource(projectName));
  const std::size_t vertices = mesh.vertexCount();
  const std::size_t triangles = mesh.triangleCount();
  // The arrays there are now, held while the polydata is emptied below.
  vtkDataArray* points = polyData.GetPoints() ? polyData.GetPoints()->GetData() : nullptr;
  vtkCellArray* polys = polyData.GetPolys();
  const bool polys32 = polys && !polys->IsStorage64Bit();
  vtkPointData* pointData = polyData.GetPointData();
  vtkCellData* cellData = polyData.GetCellData();
  Reuse reuse;
  HairArrays a;
  a.positions =
      reuseOrCopy<vtkFloatArray>(points, "Points", 3, vertices, mesh.positions.data(), reuse);
  a.offsets = reusable<vtkTypeInt32Array>(polys32 ? polys->GetOffsetsArray32() : nullptr, 1,
                                          triangles + 1, reuse);
  if (a.offsets) {
    writeOffsets(*a.offsets, triangles);
  } else {
    a.offsets = newOffsets(triangles);
  }
  a.connectivity = reuseOrCopy<vtkTypeInt32Array>(
      polys32 ? polys->GetConnectivityArray32() : nullptr, "Connectivity", 1, mesh.triangles.size(),
      mesh.triangles.data(), reuse);
  a.normals = reuseOrCopy<vtkFloatArray>(pointData->GetArray(arrays::kNormals), arrays::kNormals, 3,
                                         vertices, mesh.normals.data(), reuse);
  a.texCoords = reuseOrCopy<vtkFloatArray>(pointData->GetArray(arrays::kTCoords), arrays::kTCoords,
                                           2, vertices, mesh.texCoords.data(), reuse);
  a.radius = reuseOrCopy<vtkFloatArray>(pointData->GetArray(arrays::kRadius), arrays::kRadius, 1,
                                        vertices, mesh.radius.data(), reuse);
  a.arcFraction =
      reuseOrCopy<vtkFloatArray>(pointData->GetArray(arrays::kArcFraction), arrays::kArcFraction, 1,
                                 vertices, mesh.arcFraction.data(), reuse);
  a.vertexTuft = reuseOrCopy<vtkIntArray>(pointData->GetArray(arrays::kTuftId), arrays::kTuftId, 1,
                                          vertices, mesh.vertexTuft.data(), reuse);
  a.triangleTuft = reuseOrCopy<vtkIntArray>(cellData->GetArray(arrays::kTuftId), arrays::kTuftId, 1,
                                            triangles, mesh.triangleTuft.data(), reuse);
  vtkSmartPointer<vtkUnsignedCharArray> rgb;
  if (colors == HairColors::PerTuft) {
    rgb = reusable<vtkUnsignedCharArray>(pointData->GetAbstractArray(arrays::kColors), 3, vertices,
                                         reuse);
    if (!rgb) {
      rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
      rgb->SetName(arrays::kColors);
      rgb->SetNumberOfComponents(3);
      rgb->SetNumberOfTuples(static_cast<vtkIdType>(vertices));
    }
    writeTuftColors(mesh, rgb->GetPointer(0));
    rgb->DataChanged();
    rgb->Modified();
  }
  // Empty it (points, cells, every attribute array, field data), then lay it out again, so
  // that it holds exactly what hairToPolyData makes (and the colours after it).
  polyData.Initialize();
  assemble(a, projectName, polyData);
  if (rgb) polyData.GetPointData()->AddArray(rgb);
  return reuse.all;
}

vtkSmartPointer<vtkUnsignedCharArray> tuftColors(const HairMesh& mesh) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName(arrays::kColors);
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertexCount()));
  writeTuftColors(mesh, colors->GetPointer(0));
  return colors;
}

void updateHairPolyDataRanges(const HairMesh& mesh, const std::vector<std::size_t>& tufts,
                              const std::string& projectName, vtkPolyData& polyData,
                              HairColors colors) {
  const std::string source = meshSource(projectName);
  const std::size_t vertices = mesh.vertexCount();
  const std::size_t triangles = mesh.triangleCount();
  // The mesh: its arrays' sizes, then what of it is written.
  requireArraySizes(mesh, source);
  for (std::size_t index : tufts) {
    if (index >= mesh.tufts.size()) {
      throw InvalidInput(source + ": tuft index " + std::to_string(index) +
                         " is outside a mesh of " + std::to_string(mesh.tufts.size()) + " tufts");
    }
    validateTuftRange(mesh, index, source);
  }
  // The polydata: every array as updateHairPolyData lays it out for this mesh.
  RangeArrays a;
  a.points =
      layoutArray<vtkFloatArray>(polyData.GetPoints() ? polyData.GetPoints()->GetData() : nullptr,
                                 3, vertices, "points", source);
  vtkCellArray* polys = polyData.GetPolys();
  if (!polys || polys->IsStorage64Bit() || polys->GetNumberOfCells() != vtkIdType(triangles)) {
    throw InvalidInput(source + ": the polydata's triangles are not laid out for this mesh");
  }
  a.connectivity = layoutArray<vtkTypeInt32Array>(polys->GetConnectivityArray32(), 1,
                                                  mesh.triangles.size(), "connectivity", source);
  vtkPointData* pointData = polyData.GetPointData();
  a.normals = layoutArray<vtkFloatArray>(pointData->GetArray(arrays::kNormals), 3, vertices,
                                         arrays::kNormals, source);
  a.texCoords = layoutArray<vtkFloatArray>(pointData->GetArray(arrays::kTCoords), 2, vertices,
                                           arrays::kTCoords, source);
  a.radius = layoutArray<vtkFloatArray>(pointData->GetArray(arrays::kRadius), 1, vertices,
                                        arrays::kRadius, source);
  a.arcFraction = layoutArray<vtkFloatArray>(pointData->GetArray(arrays::kArcFraction), 1, vertices,
                                             arrays::kArcFraction, source);
  a.vertexTuft = layoutArray<vtkIntArray>(pointData->GetArray(arrays::kTuftId), 1, vertices,
                                          "point TuftId", source);
  a.triangleTuft = layoutArray<vtkIntArray>(polyData.GetCellData()->GetArray(arrays::kTuftId), 1,
                                            triangles, "cell TuftId", source);
  if (colors == HairColors::PerTuft) {
    a.colors = layoutArray<vtkUnsignedCharArray>(pointData->GetAbstractArray(arrays::kColors), 3,
                                                 vertices, arrays::kColors, source);
  }
  auto* name =
      vtkStringArray::SafeDownCast(polyData.GetFieldData()->GetAbstractArray(arrays::kProjectName));
  if (!name || name->GetNumberOfValues() != 1) {
    throw InvalidInput(source + ": the polydata has no ProjectName");
  }

  // Checked: now the writes, range by range.
  for (std::size_t index : tufts) {
    const TuftRange& r = mesh.tufts[index];
    const std::size_t v = r.firstVertex, n = r.vertexCount;
    const std::size_t t = r.firstTriangle, m = r.triangleCount;
    copyValues(mesh.positions.data() + v, n, *a.points, v);
    copyValues(mesh.normals.data() + v, n, *a.normals, v);
    copyValues(mesh.texCoords.data() + v, n, *a.texCoords, v);
    copyValues(mesh.radius.data() + v, n, *a.radius, v);
    copyValues(mesh.arcFraction.data() + v, n, *a.arcFraction, v);
    copyValues(mesh.vertexTuft.data() + v, n, *a.vertexTuft, v);
    copyValues(mesh.triangles.data() + 3 * t, 3 * m, *a.connectivity, 3 * t);
    copyValues(mesh.triangleTuft.data() + t, m, *a.triangleTuft, t);
    if (a.colors) fillColor(a.colors->GetPointer(0) + 3 * v, n, r.color);
  }
  if (name->GetValue(0) != projectName) {
    name->SetValue(0, projectName);
    name->Modified();
  }
  if (!tufts.empty()) {
    const std::initializer_list<vtkAbstractArray*> written = {
        a.points,     a.normals,      a.texCoords,    a.radius, a.arcFraction,
        a.vertexTuft, a.triangleTuft, a.connectivity, a.colors};
    for (vtkAbstractArray* array : written) {
      if (!array) continue;
      array->DataChanged();
      array->Modified();
    }
    polyData.GetPoints()->Modified();
    polys->Modified();
  }
  polyData.Modified();
}

} // namespace tuft::vtk
