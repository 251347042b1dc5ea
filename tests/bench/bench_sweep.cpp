// The sweep against VTK's own tube pipeline and against the memcpy of the same bytes
// (issue 6): same centre lines, same radii, same number of samples, same sides.
#include "bench_fixtures.h"

#include "tuft/memory.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"
#include "tuft/vtk/polydata.h"

#include <benchmark/benchmark.h>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSplineFilter.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>

#include <cstring>
#include <malloc.h>
#include <map>
#include <memory>
#include <sys/resource.h>
#include <utility>

namespace tuft::bench {
namespace {

const std::vector<TuftGeometry>& hairstyle(std::size_t count) {
  static std::map<std::size_t, std::vector<TuftGeometry>> cache;
  auto it = cache.find(count);
  if (it == cache.end()) it = cache.emplace(count, syntheticHairstyle(count)).first;
  return it->second;
}

// The swept mesh of `count` tufts (single thread), made once: the reference sizes.
const HairMesh& sweptHairstyle(std::size_t count) {
  static std::map<std::size_t, HairMesh> cache;
  auto it = cache.find(count);
  if (it == cache.end())
    it = cache
             .emplace(count,
                      sweepHairstyle(hairstyle(count), kHeadCenter, kBurying, sweepOptions(1)))
             .first;
  return it->second;
}

void meshCounters(benchmark::State& state, const HairMesh& mesh) {
  state.counters["tufts"] = double(mesh.tufts.size());
  state.counters["vertices"] = double(mesh.vertexCount());
  state.counters["triangles"] = double(mesh.triangleCount());
  state.counters["bytes"] = double(mesh.byteSize());
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(mesh.byteSize()));
}

// Minor page faults of the process so far (each a page the kernel had to clear and map).
double minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_minflt);
}

// The page faults per iteration since `before` (minorFaults() just before the timed loop), as
// the counter "faults": whether a "fresh" buffer really was new memory in this run (one fault
// per 4 KiB page, or per 2 MiB huge page).
void faultCounter(benchmark::State& state, double before) {
  if (state.iterations() > 0)
    state.counters["faults"] = (minorFaults() - before) / double(state.iterations());
}

// Between two iterations of the benchmarks compared with memcpy into fresh buffers (not timed):
// gives every freed page back to the kernel (malloc_trim also releases free pages inside the heap),
// so that the next iteration's allocations are new memory whatever ran before. Without it,
// glibc may serve a large array from free heap memory an earlier benchmark left behind, and
// "fresh" would quietly mean "reused" (the "faults" counter shows which it was).
void returnFreedMemory(benchmark::State& state) {
  state.PauseTiming();
  malloc_trim(0);
  state.ResumeTiming();
}

// --- the sweep -------------------------------------------------------------------------------

// Into one HairMesh whose buffers are reused from one iteration to the next, as the modeler
// does. Args: tufts, threads.
void Sweep_Reuse(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  HairMesh mesh;
  sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh); // warm the buffers
  const double faults = minorFaults();
  for (auto _ : state) {
    sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh);
    benchmark::DoNotOptimize(mesh.positions.data());
    benchmark::ClobberMemory();
  }
  faultCounter(state, faults);
  meshCounters(state, mesh);
}

// Into a new HairMesh every time (allocated, page-faulted in, freed). Args: tufts, threads.
void Sweep_Fresh(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  const double faults = minorFaults();
  for (auto _ : state) {
    {
      HairMesh mesh = sweepHairstyle(tufts, kHeadCenter, kBurying, options);
      benchmark::DoNotOptimize(mesh.positions.data());
    }
    returnFreedMemory(state);
  }
  faultCounter(state, faults);
  meshCounters(state, sweptHairstyle(std::size_t(state.range(0))));
}

// Sweep (reused buffers) and convert to the vtkPolyData the renderer draws.
void Sweep_ToPolyData(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  HairMesh mesh;
  sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh);
  for (auto _ : state) {
    sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh);
    vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(mesh, "bench");
    benchmark::DoNotOptimize(polyData.Get());
  }
  meshCounters(state, mesh);
}

// The conversion alone (validation included).
void HairToPolyData(benchmark::State& state) {
  const HairMesh& mesh = sweptHairstyle(std::size_t(state.range(0)));
  for (auto _ : state) {
    vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(mesh, "bench");
    benchmark::DoNotOptimize(polyData.Get());
  }
  meshCounters(state, mesh);
}

// Sweep into a new HairMesh and hand it over to the vtkPolyData without a copy
// (hairToPolyData(HairMesh&&)): a new output every time, like VTK's pipeline makes.
void Sweep_HandOverToPolyData(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  const double faults = minorFaults();
  for (auto _ : state) {
    HairMesh mesh = sweepHairstyle(tufts, kHeadCenter, kBurying, options);
    vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(std::move(mesh), "bench");
    benchmark::DoNotOptimize(polyData.Get());
  }
  faultCounter(state, faults);
  meshCounters(state, sweptHairstyle(std::size_t(state.range(0))));
}

// Sweep into a reused HairMesh and write it into the arrays of the vtkPolyData of the
// previous frame (updateHairPolyData): the modeler's loop, nothing allocated.
void Sweep_UpdatePolyData(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  HairMesh mesh;
  sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh);
  const vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(mesh, "bench");
  bool reused = true;
  for (auto _ : state) {
    sweepHairstyle(tufts, kHeadCenter, kBurying, options, mesh);
    reused = tuft::vtk::updateHairPolyData(mesh, "bench", *polyData) && reused;
    benchmark::ClobberMemory();
  }
  if (!reused) state.SkipWithError("updateHairPolyData made new arrays");
  meshCounters(state, mesh);
}

// The conversions alone. Handing over needs a mesh of its own each time: the copy is made
// with the timers stopped (and leaves its pages warm, as a sweep would).
void HairToPolyData_HandOver(benchmark::State& state) {
  const HairMesh& mesh = sweptHairstyle(std::size_t(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    HairMesh copy = mesh;
    state.ResumeTiming();
    vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(std::move(copy), "bench");
    benchmark::DoNotOptimize(polyData.Get());
    state.PauseTiming();
    polyData = nullptr; // frees the arrays, outside the timing like the copy
    state.ResumeTiming();
  }
  meshCounters(state, mesh);
}

void UpdateHairPolyData(benchmark::State& state) {
  const HairMesh& mesh = sweptHairstyle(std::size_t(state.range(0)));
  const vtkSmartPointer<vtkPolyData> polyData = tuft::vtk::hairToPolyData(mesh, "bench");
  bool reused = true;
  for (auto _ : state) {
    reused = tuft::vtk::updateHairPolyData(mesh, "bench", *polyData) && reused;
    benchmark::ClobberMemory();
  }
  if (!reused) state.SkipWithError("updateHairPolyData made new arrays");
  meshCounters(state, mesh);
}

// --- VTK's own pipeline --------------------------------------------------------------------

// The centre line of one tuft as VTK's pipeline gets it: the stroke's points P_0..S_n with
// the profile radius at their arc-length fractions, and the number of samples our sweep
// made for it.
struct VtkTuft {
  std::vector<Vec3> points;
  std::vector<double> radius;
  int samples = 0;
};

const std::vector<VtkTuft>& vtkInput(std::size_t count) {
  static std::map<std::size_t, std::vector<VtkTuft>> cache;
  auto it = cache.find(count);
  if (it != cache.end()) return it->second;
  std::vector<VtkTuft> input;
  const SweepOptions options = sweepOptions(1);
  for (const TuftGeometry& t : hairstyle(count)) {
    const Stroke stroke = makeStroke(t.controlPoints, kHeadCenter, kBurying);
    VtkTuft v;
    v.points = stroke.points;
    const double length = strokeLength(stroke);
    for (double knot : stroke.knots) {
      const double s = strokeLength(stroke, stroke.parameterBegin(), knot) / length;
      v.radius.push_back(0.5 * profileDiameter(t.profile, s, t.maxDiameter, t.peak));
    }
    v.samples = int(sampleStroke(stroke, t.profile, t.maxDiameter, t.peak, options).size());
    input.push_back(std::move(v));
  }
  return cache.emplace(count, std::move(input)).first->second;
}

// vtkSplineFilter (the same number of samples) -> vtkTubeFilter (absolute-scalar radius, 12
// sides, capped) -> vtkAppendPolyData, one spline and tube per tuft; optionally
// vtkTriangleFilter at the end, for triangles like ours instead of strips.
vtkSmartPointer<vtkPolyData> vtkTubes(const std::vector<VtkTuft>& input, bool triangulate) {
  auto append = vtkSmartPointer<vtkAppendPolyData>::New();
  for (const VtkTuft& t : input) {
    const auto n = vtkIdType(t.points.size());
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    auto radius = vtkSmartPointer<vtkDoubleArray>::New();
    radius->SetName("Radius");
    radius->SetNumberOfValues(n);
    auto line = vtkSmartPointer<vtkCellArray>::New();
    line->InsertNextCell(int(n));
    for (vtkIdType i = 0; i < n; ++i) {
      points->SetPoint(i, t.points[i].x, t.points[i].y, t.points[i].z);
      radius->SetValue(i, t.radius[i]);
      line->InsertCellPoint(i);
    }
    auto polyLine = vtkSmartPointer<vtkPolyData>::New();
    polyLine->SetPoints(points);
    polyLine->SetLines(line);
    polyLine->GetPointData()->SetScalars(radius);

    auto spline = vtkSmartPointer<vtkSplineFilter>::New();
    spline->SetInputData(polyLine);
    spline->SetSubdivideToSpecified();
    spline->SetNumberOfSubdivisions(t.samples - 1);
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputConnection(spline->GetOutputPort());
    tube->SetNumberOfSides(12);
    tube->CappingOn();
    tube->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
    append->AddInputConnection(tube->GetOutputPort());
  }
  if (!triangulate) {
    append->Update();
    return append->GetOutput();
  }
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputConnection(append->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

void VtkPipeline(benchmark::State& state, bool triangulate) {
  const auto& input = vtkInput(std::size_t(state.range(0)));
  vtkIdType points = 0, cells = 0;
  const double faults = minorFaults();
  for (auto _ : state) {
    vtkSmartPointer<vtkPolyData> out = vtkTubes(input, triangulate);
    points = out->GetNumberOfPoints();
    cells = out->GetNumberOfCells();
    benchmark::DoNotOptimize(out.Get());
  }
  faultCounter(state, faults);
  state.counters["tufts"] = double(input.size());
  state.counters["vertices"] = double(points);
  state.counters["cells"] = double(cells);
}
void VtkPipeline_Strips(benchmark::State& state) {
  VtkPipeline(state, false);
}
void VtkPipeline_Triangles(benchmark::State& state) {
  VtkPipeline(state, true);
}

// --- the physical limit ---------------------------------------------------------------------

// One memcpy of the output's bytes into a buffer that stays allocated (warm).
void Memcpy_Warm(benchmark::State& state) {
  const HairMesh& mesh = sweptHairstyle(std::size_t(state.range(0)));
  const std::size_t bytes = mesh.byteSize();
  std::vector<char> source(bytes, 1), target(bytes, 0);
  for (auto _ : state) {
    std::memcpy(target.data(), source.data(), bytes);
    benchmark::DoNotOptimize(target.data());
    benchmark::ClobberMemory();
  }
  meshCounters(state, mesh);
}

// The output's eight arrays copied into freshly allocated buffers of the same sizes, freed
// after: the same allocation pattern as a sweep into a new HairMesh (huge pages advised for
// the large ones, as the sweep does), with nothing computed. With `zeroed`, every buffer is
// value-initialised (zero-filled) before the copy, as std::vector::resize does to the arrays
// of a new HairMesh: the difference is what the zero-fill costs.
void copyIntoFreshBuffers(benchmark::State& state, bool zeroed) {
  const HairMesh& m = sweptHairstyle(std::size_t(state.range(0)));
  const std::pair<const void*, std::size_t> arrays[] = {
      {m.positions.data(), m.positions.size() * sizeof(glm::vec3)},
      {m.normals.data(), m.normals.size() * sizeof(glm::vec3)},
      {m.texCoords.data(), m.texCoords.size() * sizeof(glm::vec2)},
      {m.radius.data(), m.radius.size() * sizeof(float)},
      {m.arcFraction.data(), m.arcFraction.size() * sizeof(float)},
      {m.vertexTuft.data(), m.vertexTuft.size() * sizeof(std::int32_t)},
      {m.triangles.data(), m.triangles.size() * sizeof(std::uint32_t)},
      {m.triangleTuft.data(), m.triangleTuft.size() * sizeof(std::int32_t)}};
  const double faults = minorFaults();
  for (auto _ : state) {
    std::unique_ptr<char[]> copies[8];
    for (int i = 0; i < 8; ++i) {
      copies[i].reset(new char[arrays[i].second]);        // not zero-filled
      adviseHugePages(copies[i].get(), arrays[i].second); // as the sweep does
      if (zeroed) {
        std::memset(copies[i].get(), 0, arrays[i].second); // what resize does first
        benchmark::ClobberMemory();
      }
      std::memcpy(copies[i].get(), arrays[i].first, arrays[i].second);
      benchmark::DoNotOptimize(copies[i].get());
    }
    benchmark::ClobberMemory();
    for (auto& copy : copies) copy.reset();
    returnFreedMemory(state);
  }
  faultCounter(state, faults);
  meshCounters(state, m);
}

void Memcpy_Fresh(benchmark::State& state) {
  copyIntoFreshBuffers(state, false);
}
void Memcpy_FreshZeroed(benchmark::State& state) {
  copyIntoFreshBuffers(state, true);
}

// --- memory -------------------------------------------------------------------------------

// Peak heap bytes while sweeping into a new mesh, against the output's own bytes.
void Sweep_PeakMemory(benchmark::State& state) {
  const auto& tufts = hairstyle(std::size_t(state.range(0)));
  const SweepOptions options = sweepOptions(int(state.range(1)));
  double peak = 0, bytes = 0;
  for (auto _ : state) {
    const std::size_t before = heapBytes();
    resetHeapPeak();
    HairMesh mesh = sweepHairstyle(tufts, kHeadCenter, kBurying, options);
    peak = double(heapPeak() - before);
    bytes = double(mesh.byteSize());
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["peak_bytes"] = peak;
  state.counters["output_bytes"] = bytes;
  state.counters["peak_over_output"] = peak / bytes;
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int tufts : {100, 1000, 10000}) b->Args({tufts, 1});
}

} // namespace

BENCHMARK(Sweep_Reuse)->Apply(sizes)->Args({1000, 2})->Args({10000, 2})->Apply(common);
BENCHMARK(Sweep_Fresh)->Apply(sizes)->Args({1000, 2})->Args({10000, 2})->Apply(common);
BENCHMARK(Sweep_ToPolyData)->Apply(sizes)->Apply(common);
BENCHMARK(Sweep_HandOverToPolyData)->Apply(sizes)->Apply(common);
BENCHMARK(Sweep_UpdatePolyData)->Apply(sizes)->Apply(common);
BENCHMARK(HairToPolyData)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(HairToPolyData_HandOver)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(UpdateHairPolyData)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(VtkPipeline_Strips)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(VtkPipeline_Triangles)->Arg(1000)->Apply(common);
BENCHMARK(Memcpy_Warm)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(Memcpy_Fresh)->Arg(100)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(Memcpy_FreshZeroed)->Arg(1000)->Arg(10000)->Apply(common);
BENCHMARK(Sweep_PeakMemory)->Args({10000, 1})->Args({10000, 2})->Iterations(1)->Apply(common);

} // namespace tuft::bench
