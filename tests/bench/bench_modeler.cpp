// The modeler's rebuild after an edit (docs/performance.md, "The modeler's rebuild"):
// Document::change on a project of 1 000 user tufts, everything it does before the view
// renders again: the fills, the sweep of what changed, the merged mesh and the one hair
// vtkPolyData the view shows. Two edits: a slider step on one tuft's d (the same layout: the
// tuft's ranges are written in place) and a tuft added (a new layout: the mesh and the
// polydata laid out again). Needs no display: nothing is rendered.
#include "bench_fixtures.h"
#include "document.h"
#include "hairview.h"
#include "thousand_tufts.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/project.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QString>

#include <cmath>
#include <memory>
#include <string>

namespace tuft::bench {
namespace {

using modeler::Document;

constexpr int kTufts = 1000;
constexpr std::int32_t kEdited = 500;

// The project of the modeler test editOneTuftOfThousand (tests/support/thousand_tufts.h).
Project thousandTufts(const Document& document) {
  Project project = test::withThousandTufts(document.project(), *document.head().surface);
  if (project.tufts.size() != static_cast<std::size_t>(kTufts))
    throw Error("the 1 000-tuft hairstyle has " + std::to_string(project.tufts.size()) + " tufts");
  return project;
}

// A document showing the 1 000 tufts, built once per benchmark.
std::unique_ptr<Document> thousandTuftDocument(Project& project) {
  auto document = std::make_unique<Document>();
  document->adopt(Document::build(Document::emptyProject(), "", nullptr), QString());
  project = thousandTufts(*document);
  document->change("Make the tufts", project);
  return document;
}

void timingCounters(benchmark::State& state, const Document& document) {
  const modeler::RebuildTiming& t = document.lastTiming();
  state.counters["tufts"] = double(document.hairstyle().tufts.size());
  state.counters["triangles"] = double(document.mesh().triangleCount());
  state.counters["swept"] = t.swept;
  state.counters["reused"] = t.reused;
  state.counters["patched"] = t.patched ? 1 : 0;
  state.counters["expand_ms"] = t.expand;
  state.counters["sweep_ms"] = t.sweep;
  state.counters["merge_ms"] = t.merge;
  state.counters["convert_ms"] = t.convert;
}

// One step of the d slider on tuft 500: d alternates between 31 and 30, one undo step (the
// steps of one drag merge, as the panel's slider pushes them).
void Modeler_EditOneTuft(benchmark::State& state) {
  Project project;
  const std::unique_ptr<Document> document = thousandTuftDocument(project);
  Tuft* edited = nullptr;
  for (Tuft& t : project.tufts)
    if (t.id == kEdited) edited = &t;
  if (!edited) {
    state.SkipWithError("no tuft 500");
    return;
  }
  int k = 0;
  for (auto _ : state) {
    edited->d = 31 - k;
    document->change("Change d", project, "d");
    k ^= 1;
  }
  if (!document->lastTiming().patched || document->lastTiming().swept != 1)
    state.SkipWithError("the edit was not one tuft swept and patched in place");
  timingCounters(state, *document);
}

// A tuft added at the end of the 1 000 (a copy of tuft 500 beside it): the hairstyle's layout
// changes. Only the addition is timed; between additions the tuft is taken away again,
// untimed, and its tip moved by a micrometre, so that every addition sweeps one new tuft, as
// drawing one does.
void Modeler_AddTuft(benchmark::State& state) {
  Project project;
  const std::unique_ptr<Document> document = thousandTuftDocument(project);
  const Project without = project;
  Tuft added = project.tufts.at(kEdited - 1);
  added.id = kTufts + 1;
  for (Vec3& p : added.points) p += Vec3(0.0, 0.0, 0.05);
  Project with = without;
  with.tufts.push_back(added);
  double shift = 0;
  for (auto _ : state) {
    state.PauseTiming();
    shift += 1e-6;
    with.tufts.back().points.back() = added.points.back() + Vec3(shift, 0.0, 0.0);
    document->setProject(without);
    state.ResumeTiming();
    document->change("Add a tuft", with);
  }
  if (document->lastTiming().patched || document->lastTiming().swept != 1)
    state.SkipWithError("the addition was not one tuft swept into a new layout");
  timingCounters(state, *document);
}

// The hair the view draws while half of the 1 000 tufts are in hidden groups (withoutTufts,
// hairview.h): made again after every edit while a group is hidden. Against the rebuild of
// one edit (Modeler_EditOneTuft), what hiding adds to it.
void Modeler_HideHalf(benchmark::State& state) {
  Project project;
  const std::unique_ptr<Document> document = thousandTuftDocument(project);
  std::vector<std::int32_t> hidden;
  for (std::int32_t id = 1; id <= kTufts; id += 2) hidden.push_back(id);
  vtkIdType shown = 0;
  for (auto _ : state) {
    const vtkSmartPointer<vtkPolyData> visible =
        modeler::withoutTufts(document->hairPolyData(), hidden);
    shown = visible->GetNumberOfCells();
    benchmark::DoNotOptimize(shown);
  }
  const vtkIdType all = document->hairPolyData()->GetNumberOfCells();
  if (shown <= 0 || shown >= all) state.SkipWithError("hiding half the tufts hid none or all");
  state.counters["triangles"] = double(all);
  state.counters["shown"] = double(shown);
}

} // namespace

BENCHMARK(Modeler_EditOneTuft)->Apply(common);
BENCHMARK(Modeler_AddTuft)->Apply(common);
BENCHMARK(Modeler_HideHalf)->Apply(common);

} // namespace tuft::bench

int main(int argc, char** argv) {
  // Document is a QObject with an undo stack; nothing is shown.
  QCoreApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
