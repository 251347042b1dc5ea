// What the modeler does interactively (issue 6): a full-head fill generated and swept, one
// tuft re-swept after an edit, and a pick on the head.
#include "bench_fixtures.h"

#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/incremental.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

namespace tuft::bench {
namespace {

void fillCounters(benchmark::State& state, const FillResult& r) {
  state.counters["around"] = double(r.around.size());
  state.counters["crown"] = double(r.crown.size());
  state.counters["neck"] = double(r.neck.size());
  state.counters["tufts"] = double(r.around.size() + r.crown.size() + r.neck.size());
}

// Generating the tufts (control points only): generateFill.
void Fill_Generate(benchmark::State& state) {
  const FillCase& c = fullHeadFill();
  const Tuft& base = c.project.tufts.front();
  FillResult result;
  for (auto _ : state) {
    result = generateFill(c.project.fills.front(), base, base, *c.surface, c.project.settings);
    benchmark::DoNotOptimize(result.around.data());
  }
  fillCounters(state, result);
}

// Generating and sweeping into the merged mesh, the way a project is shown: expandHairstyle
// (every fill, tufts numbered), hairGeometry, sweepHairstyle into a reused mesh.
void Fill_GenerateAndSweep(benchmark::State& state) {
  const FillCase& c = fullHeadFill();
  SweepOptions options = c.project.settings.sweep;
  options.threads = int(state.range(0));
  HairMesh mesh;
  for (auto _ : state) {
    const Hairstyle style = expandHairstyle(c.project, *c.surface);
    sweepHairstyle(hairGeometry(style.tufts, c.project.settings), c.surface->center(),
                   c.project.settings.f, options, mesh);
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["tufts"] = double(mesh.tufts.size());
  state.counters["vertices"] = double(mesh.vertexCount());
  state.counters["bytes"] = double(mesh.byteSize());
}

// --- re-sweeping one edited tuft --------------------------------------------------------

constexpr std::size_t kEditTufts = 1000, kEdited = kEditTufts / 2;

// The edited tuft's two shapes, alternated: `resized` false keeps the vertex count (a tip
// moved by 0.1 mm), true changes it (a strongly bent tuft).
std::vector<TuftGeometry> editShapes(bool resized) {
  const TuftGeometry original = syntheticHairstyle(kEditTufts)[kEdited];
  TuftGeometry other = original;
  if (resized) {
    for (std::size_t i = 1; i < other.controlPoints.size(); ++i)
      other.controlPoints[i] += Vec3(0.0, 0.0, (i % 2 ? 2.5 : -2.5));
  } else {
    other.controlPoints.back() += Vec3(0.01, 0.0, 0.0);
  }
  return {original, other};
}

void Edit_Resweep(benchmark::State& state, bool resized) {
  const std::vector<TuftGeometry> shapes = editShapes(resized);
  const SweepOptions options = sweepOptions(1);
  HairMesh mesh, scratch;
  sweepHairstyle(syntheticHairstyle(kEditTufts), kHeadCenter, kBurying, options, mesh);
  std::uint32_t counts[2];
  for (int k = 0; k < 2; ++k) {
    resweepTuft(shapes[k], kEdited, kHeadCenter, kBurying, options, mesh, scratch);
    counts[k] = mesh.tufts[kEdited].vertexCount;
  }
  if ((counts[0] == counts[1]) == resized) {
    state.SkipWithError("the two shapes do not give the intended vertex counts");
    return;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const ResweepChange change =
        resweepTuft(shapes[k], kEdited, kHeadCenter, kBurying, options, mesh, scratch);
    benchmark::DoNotOptimize(change);
    k ^= 1;
  }
  state.counters["tufts"] = double(mesh.tufts.size());
  state.counters["vertices"] = double(mesh.vertexCount());
  state.counters["tuft_vertices_a"] = double(counts[0]);
  state.counters["tuft_vertices_b"] = double(counts[1]);
}
void Edit_ResweepInPlace(benchmark::State& state) {
  Edit_Resweep(state, false);
}
void Edit_ResweepResized(benchmark::State& state) {
  Edit_Resweep(state, true);
}

// sweepTuft alone into a reused scratch mesh: the part of an edit that does not depend on
// the size of the hairstyle.
void Edit_SweepOneTuft(benchmark::State& state) {
  const TuftGeometry tuft = editShapes(false).front();
  const SweepOptions options = sweepOptions(1);
  HairMesh scratch;
  for (auto _ : state) {
    scratch.clear();
    sweepTuft(tuft, kHeadCenter, kBurying, options, scratch);
    benchmark::DoNotOptimize(scratch.positions.data());
  }
  state.counters["vertices"] = double(scratch.vertexCount());
}

// --- picking the head ----------------------------------------------------------------------

// The builtin head (arg 1) or the same surface with every triangle split into four (arg 4).
const HeadMesh& pickHead(int split) {
  static const HeadMesh fine = splitTriangles(benchHead());
  return split == 4 ? fine : benchHead();
}

// A renderer showing the head from the front, 800 x 800 pixels, the way the modeler's view
// starts; nothing is rendered (picking needs only the camera).
struct PickScene {
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkPolyData> head;
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  explicit PickScene(const HeadMesh& mesh) : head(tuft::vtk::headToPolyData(mesh)) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(head);
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    window->SetSize(800, 800);
    window->AddRenderer(renderer);
    vtkCamera* camera = renderer->GetActiveCamera();
    const Vec3 h = mesh.center;
    camera->SetFocalPoint(h.x, h.y, h.z);
    camera->SetPosition(h.x + 8.0, h.y - 60.0, h.z + 10.0);
    camera->SetViewUp(0, 0, 1);
    renderer->ResetCameraClippingRange();
  }
};

// Screen points to pick at: the middle of the view (on the face) and around it.
constexpr double kPickPoints[4][2] = {{400, 400}, {430, 520}, {330, 450}, {470, 300}};

void Pick_VtkCellPicker(benchmark::State& state) {
  const HeadMesh& mesh = pickHead(int(state.range(0)));
  PickScene scene(mesh);
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(scene.head);
  locator->BuildLocator();
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->AddLocator(locator);
  picker->SetTolerance(0.0005);
  int hits = 0, k = 0;
  for (auto _ : state) {
    hits += picker->Pick(kPickPoints[k][0], kPickPoints[k][1], 0.0, scene.renderer);
    k = (k + 1) % 4;
  }
  state.counters["triangles"] = double(mesh.triangles.size());
  state.counters["hit_fraction"] = double(hits) / double(state.iterations());
}

// The same rays (from the camera through the same screen points) cast by HeadSurface.
void Pick_HeadSurfaceFirstHit(benchmark::State& state) {
  const HeadMesh& mesh = pickHead(int(state.range(0)));
  PickScene scene(mesh);
  const HeadSurface surface(mesh);
  Vec3 origins[4], directions[4];
  for (int k = 0; k < 4; ++k) {
    double world[4];
    scene.renderer->SetDisplayPoint(kPickPoints[k][0], kPickPoints[k][1], 0.0);
    scene.renderer->DisplayToWorld();
    scene.renderer->GetWorldPoint(world);
    double eye[3];
    scene.renderer->GetActiveCamera()->GetPosition(eye);
    origins[k] = Vec3(eye[0], eye[1], eye[2]);
    directions[k] = Vec3(world[0], world[1], world[2]) / world[3] - origins[k];
  }
  int hits = 0, k = 0;
  for (auto _ : state) {
    const auto hit = surface.firstHit(origins[k], directions[k]);
    hits += hit ? 1 : 0;
    benchmark::DoNotOptimize(hit);
    k = (k + 1) % 4;
  }
  state.counters["triangles"] = double(mesh.triangles.size());
  state.counters["hit_fraction"] = double(hits) / double(state.iterations());
}

// Building the acceleration structures, once per head.
void Pick_BuildStaticCellLocator(benchmark::State& state) {
  const HeadMesh& mesh = pickHead(int(state.range(0)));
  const vtkSmartPointer<vtkPolyData> head = tuft::vtk::headToPolyData(mesh);
  for (auto _ : state) {
    auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(head);
    locator->BuildLocator();
    benchmark::DoNotOptimize(locator.Get());
  }
  state.counters["triangles"] = double(mesh.triangles.size());
}

void Pick_BuildHeadSurface(benchmark::State& state) {
  const HeadMesh& mesh = pickHead(int(state.range(0)));
  for (auto _ : state) {
    HeadSurface surface(mesh);
    benchmark::DoNotOptimize(&surface);
  }
  state.counters["triangles"] = double(mesh.triangles.size());
}

} // namespace

BENCHMARK(Fill_Generate)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Fill_GenerateAndSweep)->Arg(1)->Arg(2)->Apply(common);
BENCHMARK(Edit_ResweepInPlace)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Edit_ResweepResized)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Edit_SweepOneTuft)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Pick_VtkCellPicker)->Arg(1)->Arg(4)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Pick_HeadSurfaceFirstHit)->Arg(1)->Arg(4)->Apply(common)->Unit(benchmark::kMicrosecond);
BENCHMARK(Pick_BuildStaticCellLocator)->Arg(1)->Arg(4)->Apply(common);
BENCHMARK(Pick_BuildHeadSurface)->Arg(1)->Arg(4)->Apply(common);

} // namespace tuft::bench
