// Frame times of the modeler's scene with the OpenGL the machine has (Mesa llvmpipe on a
// private Xvfb here; issue 6): the head and the full-head fill of about a thousand tufts,
// the hair as one merged actor (what the modeler draws) against one actor per tuft (for
// reference), the first frame of a new window (context, shaders, buffers) and the frames
// after it. Needs an X display: `make bench` runs it through run_display_benchmarks.sh.
//
//   tuft_bench_render [Google Benchmark flags]
//   tuft_bench_render --write-project=FILE   writes the full-head fill project and exits
#include "bench_fixtures.h"

#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/polydata.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <utility>
#include <vector>

namespace tuft::bench {
namespace {

// The view: the size of a modeler's 3D view on a 1280 x 1024 screen, no multisampling (the
// modeler's default format has none either).
constexpr int kWidth = 1024, kHeight = 768;

// The scene's data, converted once: what is timed is drawing it.
struct RenderInput {
  vtkSmartPointer<vtkPolyData> head;
  vtkSmartPointer<vtkPolyData> merged; //!< the whole hair, with per-vertex Colors
  std::vector<vtkSmartPointer<vtkPolyData>> tufts;
  std::vector<Color> colors;
  double triangles = 0;
};

// One tuft's ranges of `mesh` as a mesh of its own (indices from 0).
HairMesh tuftMesh(const HairMesh& mesh, const TuftRange& r) {
  HairMesh t;
  const auto v0 = std::ptrdiff_t(r.firstVertex), v1 = v0 + std::ptrdiff_t(r.vertexCount);
  const auto t0 = std::ptrdiff_t(r.firstTriangle), t1 = t0 + std::ptrdiff_t(r.triangleCount);
  t.positions.assign(mesh.positions.begin() + v0, mesh.positions.begin() + v1);
  t.normals.assign(mesh.normals.begin() + v0, mesh.normals.begin() + v1);
  t.texCoords.assign(mesh.texCoords.begin() + v0, mesh.texCoords.begin() + v1);
  t.radius.assign(mesh.radius.begin() + v0, mesh.radius.begin() + v1);
  t.arcFraction.assign(mesh.arcFraction.begin() + v0, mesh.arcFraction.begin() + v1);
  t.vertexTuft.assign(mesh.vertexTuft.begin() + v0, mesh.vertexTuft.begin() + v1);
  t.triangles.assign(mesh.triangles.begin() + 3 * t0, mesh.triangles.begin() + 3 * t1);
  for (std::uint32_t& index : t.triangles) index -= r.firstVertex;
  t.triangleTuft.assign(mesh.triangleTuft.begin() + t0, mesh.triangleTuft.begin() + t1);
  TuftRange own = r;
  own.firstVertex = own.firstTriangle = 0;
  t.tufts = {own};
  return t;
}

const RenderInput& renderInput() {
  static const RenderInput input = [] {
    RenderInput in;
    const FillCase& c = fullHeadFill();
    in.head = tuft::vtk::headToPolyData(benchHead());
    const Hairstyle style = expandHairstyle(c.project, *c.surface);
    const HairMesh mesh =
        sweepHairstyle(hairGeometry(style.tufts, c.project.settings), c.surface->center(),
                       c.project.settings.f, sweepOptions(1));
    in.merged = tuft::vtk::hairToPolyData(mesh, c.project.name);
    in.merged->GetPointData()->AddArray(tuft::vtk::tuftColors(mesh));
    for (const TuftRange& r : mesh.tufts) {
      in.tufts.push_back(tuft::vtk::hairToPolyData(tuftMesh(mesh, r), ""));
      in.colors.push_back(r.color);
    }
    in.triangles = double(mesh.triangleCount()) + double(in.head->GetNumberOfCells());
    return in;
  }();
  return input;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// A render window showing the head and the hair, from the front and a little to the side.
struct Scene {
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  std::size_t actors = 0;

  Scene(const RenderInput& in, bool actorPerTuft) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(kWidth, kHeight);
    window->AddRenderer(renderer);
    renderer->SetBackground(0.32, 0.34, 0.43);
    vtkSmartPointer<vtkActor> head = actorFor(in.head);
    head->GetProperty()->SetColor(0.93, 0.82, 0.74);
    renderer->AddActor(head);
    if (actorPerTuft) {
      for (std::size_t i = 0; i < in.tufts.size(); ++i) {
        vtkSmartPointer<vtkActor> tuft = actorFor(in.tufts[i]);
        const Color c = in.colors[i];
        tuft->GetProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
        renderer->AddActor(tuft);
      }
    } else {
      // The modeler's way: one actor, each vertex coloured by its tuft.
      vtkSmartPointer<vtkActor> hair = actorFor(in.merged);
      auto* mapper = static_cast<vtkPolyDataMapper*>(hair->GetMapper());
      mapper->ScalarVisibilityOn();
      mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectColorArray(tuft::vtk::arrays::kColors);
      mapper->SetColorModeToDirectScalars();
      renderer->AddActor(hair);
    }
    actors = std::size_t(renderer->GetActors()->GetNumberOfItems());
    renderer->ResetCamera();
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetViewUp(0, 0, 1);
    camera->SetPosition(0, -1, 0);
    camera->SetFocalPoint(0, 0, 0);
    renderer->ResetCamera();
    camera->Azimuth(35);
    camera->Elevation(10);
    renderer->ResetCameraClippingRange();
  }

  // One frame, waited for: llvmpipe may still be drawing when Render returns.
  void frame() {
    window->Render();
    window->WaitForCompletion();
  }
};

// The fraction of the view's pixels that show something other than the background: a
// picture of the head and its hair, not an empty view, is what was timed.
double coveredFraction(vtkRenderWindow* window) {
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, kWidth - 1, kHeight - 1, 0, pixels, 0);
  const unsigned char* rgb = pixels->GetPointer(0);
  const vtkIdType n = pixels->GetNumberOfTuples();
  vtkIdType covered = 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (rgb[3 * i] != rgb[0] || rgb[3 * i + 1] != rgb[1] || rgb[3 * i + 2] != rgb[2]) ++covered;
  return n > 0 ? double(covered) / double(n) : 0.0;
}

void renderCounters(benchmark::State& state, Scene& scene) {
  state.counters["covered"] = coveredFraction(scene.window);
  state.counters["actors"] = double(scene.actors);
  state.counters["triangles"] = renderInput().triangles;
  state.counters["pixels"] = double(kWidth) * kHeight;
}

// A new window's first frame: the OpenGL context, the shaders, every actor's buffers
// uploaded, and the frame itself. Arg: 0 merged hair, 1 one actor per tuft.
void Render_FirstFrame(benchmark::State& state) {
  const RenderInput& in = renderInput();
  std::size_t actors = 0;
  for (auto _ : state) {
    auto scene = std::make_unique<Scene>(in, state.range(0) == 1);
    scene->frame();
    actors = scene->actors;
    state.PauseTiming();
    scene->window->Finalize();
    scene.reset();
    state.ResumeTiming();
  }
  state.counters["actors"] = double(actors);
  state.counters["triangles"] = in.triangles;
}

// The frames after it, the camera turning by 2 degrees each: what orbiting the view costs.
void Render_Frame(benchmark::State& state) {
  Scene scene(renderInput(), state.range(0) == 1);
  scene.frame();
  scene.frame();
  for (auto _ : state) {
    scene.renderer->GetActiveCamera()->Azimuth(2);
    scene.renderer->ResetCameraClippingRange();
    scene.frame();
  }
  renderCounters(state, scene);
  scene.window->Finalize();
}

} // namespace

BENCHMARK(Render_FirstFrame)->Arg(0)->Arg(1)->Apply(common);
BENCHMARK(Render_Frame)->Arg(0)->Arg(1)->Apply(common);

} // namespace tuft::bench

int main(int argc, char** argv) {
  constexpr const char* kWriteProject = "--write-project=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kWriteProject, std::strlen(kWriteProject)) == 0) {
      try {
        tuft::saveProject(tuft::bench::fullHeadFill().project,
                          argv[i] + std::strlen(kWriteProject));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "tuft_bench_render: %s\n", e.what());
        return 1;
      }
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
