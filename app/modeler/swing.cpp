//! \file swing.cpp
//! The Swing preview: the rig built from the document, the spring-bone steps on a timer, and
//! the posed hair copied into a polydata of its own (swing.h).

#include "swing.h"

#include "document.h"
#include "hairview.h"

#include "tuft/error.h"
#include "tuft/vtk/polydata.h"

#include <QTimer>

#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <utility>

namespace tuft::modeler {

namespace {

// The timer's interval: one frame of a 60 Hz display. Each tick simulates the wall-clock time
// since the last one in fixed steps (kTimeStep), so the motion keeps its real speed while the
// frames keep up.
constexpr int kTickMs = 16;

double msSince(const QElapsedTimer& clock) {
  return static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

// The project with every spring parameter cleared: two projects that are equal so differ in
// nothing but spring parameters, which change the motion but not the rig's chains.
Project withoutSpring(Project project) {
  project.settings.spring.reset();
  for (Tuft& t : project.tufts) t.spring.reset();
  for (Fill& f : project.fills) f.spring.reset();
  return project;
}

// A float array of `count` tuples of three, named `name`.
vtkSmartPointer<vtkFloatArray> floatTriples(vtkIdType count, const char* name) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(count);
  return array;
}

} // namespace

SwingPreview::SwingPreview(Document* document, HairView* view, QObject* parent)
    : QObject(parent), document_(document), view_(view), timer_(new QTimer(this)) {
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(kTickMs);
  connect(timer_, &QTimer::timeout, this, &SwingPreview::tick);
}

SwingPreview::~SwingPreview() = default;

void SwingPreview::setRock(double amplitudeDegrees, double period) {
  rock_.amplitudeDegrees = amplitudeDegrees;
  if (period > 0) rock_.period = period;
}

void SwingPreview::setTimerEnabled(bool enabled) {
  timerEnabled_ = enabled;
  if (!running()) return;
  if (enabled) {
    pending_ = 0;
    clock_.start();
    timer_->start();
  } else {
    timer_->stop();
  }
}

glm::dmat4 SwingPreview::headPose() const {
  return running() ? headPoseAt(rock_, time_) : glm::dmat4(1.0);
}

SpringRig SwingPreview::buildRig(std::vector<TuftRig>* tuftRigs) const {
  const Project& project = document_->project();
  const Hairstyle& hairstyle = document_->hairstyle();
  const HairMesh& mesh = document_->mesh();
  SpringRig rig = buildSpringRig(project, hairstyle, *document_->head().surface);
  std::vector<TuftRig> rigs;
  if (tuftRigs) rigs = buildRigs(project, hairstyle, document_->head().surface->center());
  // skinWeights and poseMesh take the chains in the order of the mesh's tufts; the rig comes
  // in hairstyle order. Matched by tuft id, so that the two orders need not agree.
  std::map<std::int32_t, std::size_t> chainOf, rigOf;
  for (std::size_t c = 0; c < rig.chains.size(); ++c) chainOf[rig.chains[c].tuftId] = c;
  for (std::size_t r = 0; r < rigs.size(); ++r) rigOf[rigs[r].tuftId] = r;
  std::vector<SpringChain> chains;
  std::vector<TuftRig> ordered;
  chains.reserve(mesh.tufts.size());
  for (const TuftRange& range : mesh.tufts) {
    const auto chain = chainOf.find(range.tuftId);
    const auto tuftRig = rigOf.find(range.tuftId);
    if (chain == chainOf.end() || (tuftRigs && tuftRig == rigOf.end()))
      throw InvalidInput("swing: tuft " + std::to_string(range.tuftId) + " has no joint chain");
    chains.push_back(std::move(rig.chains[chain->second]));
    if (tuftRigs) ordered.push_back(std::move(rigs[tuftRig->second]));
  }
  rig.chains = std::move(chains);
  if (tuftRigs) *tuftRigs = std::move(ordered);
  return rig;
}

void SwingPreview::start() {
  if (running()) return;
  time_ = 0;
  steps_ = 0;
  rebuild();
  show();
  if (timerEnabled_) {
    pending_ = 0;
    clock_.start();
    timer_->start();
  }
  emit runningChanged(true);
}

void SwingPreview::rebuild() {
  std::vector<TuftRig> tuftRigs;
  SpringRig rig = buildRig(&tuftRigs);
  std::vector<VertexWeights> weights = skinWeights(document_->mesh(), tuftRigs);
  // The rock turns about the vertical through the `head` joint, as `tuft swing` and the
  // three-vrm client turn the exported `head` node (docs/rig.md).
  rock_.pivot = rig.headJoint;
  auto simulation = std::make_unique<SpringSimulation>(std::move(rig));
  simulation->reset(headPoseAt(rock_, time_));

  // The posed hair: the document's arrays shared, its own points and normals (which the
  // document's hair keeps at rest).
  vtkPolyData* hair = document_->hairPolyData();
  auto posedData = vtkSmartPointer<vtkPolyData>::New();
  posedData->ShallowCopy(hair);
  const vtkIdType count = hair->GetNumberOfPoints();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(floatTriples(count, "Points"));
  posedData->SetPoints(points);
  posedData->GetPointData()->SetNormals(floatTriples(count, tuft::vtk::arrays::kNormals));

  project_ = document_->project();
  weights_ = std::move(weights);
  simulation_ = std::move(simulation);
  posedData_ = posedData;
}

void SwingPreview::stop() {
  if (!running()) return;
  timer_->stop();
  view_->setPose(nullptr, glm::dmat4(1.0));
  simulation_.reset();
  weights_.clear();
  posed_.clear();
  posedData_ = nullptr;
  emit runningChanged(false);
}

void SwingPreview::advance(int steps) {
  if (!running() || steps <= 0) return;
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < steps; ++i) {
    time_ += kTimeStep;
    ++steps_;
    simulation_->step(headPoseAt(rock_, time_), kTimeStep);
  }
  timing_.simulate = msSince(clock);
  show();
}

void SwingPreview::show() {
  QElapsedTimer clock;
  clock.start();
  const glm::dmat4 pose = headPoseAt(rock_, time_);
  const HairMesh& rest = document_->mesh();
  poseMesh(rest, weights_, jointTransforms(simulation_->rig(), simulation_->joints(), pose),
           posed_);
  timing_.pose = msSince(clock);
  clock.start();
  // Both arrays were made with the mesh's vertex count; a glm::vec3 is three floats.
  const std::size_t count = std::min<std::size_t>(
      posed_.positions.size(), static_cast<std::size_t>(posedData_->GetNumberOfPoints()));
  auto* points = static_cast<vtkFloatArray*>(posedData_->GetPoints()->GetData());
  auto* normals = static_cast<vtkFloatArray*>(posedData_->GetPointData()->GetNormals());
  if (count > 0) {
    std::memcpy(points->GetPointer(0), posed_.positions.data(), count * sizeof(glm::vec3));
    std::memcpy(normals->GetPointer(0), posed_.normals.data(), count * sizeof(glm::vec3));
  }
  points->Modified();
  normals->Modified();
  posedData_->GetPoints()->Modified();
  posedData_->Modified();
  view_->setPose(posedData_, pose);
  view_->hairChanged();
  timing_.upload = msSince(clock);
}

void SwingPreview::documentChanged() {
  if (!running()) return;
  const Project& now = document_->project();
  if (now == project_) return;
  if (withoutSpring(now) == withoutSpring(project_)) {
    // The same chains with other parameters: the motion goes on with them.
    if (simulation_->updateParameters(buildRig(nullptr))) {
      project_ = now;
      return;
    }
  }
  // Other tufts or another head: a new rig, from rest at the head's pose now.
  rebuild();
  show();
}

void SwingPreview::tick() {
  if (!running()) return;
  pending_ += static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  clock_.start();
  const int steps = static_cast<int>(std::min<double>(kMaxStepsPerTick, pending_ / kTimeStep));
  // What could not be simulated in this tick is dropped, not carried to the next.
  pending_ = steps == kMaxStepsPerTick ? 0.0 : pending_ - steps * kTimeStep;
  if (steps == 0) return;
  advance(steps);
  QElapsedTimer clock;
  clock.start();
  view_->render();
  timing_.render = msSince(clock);
}

} // namespace tuft::modeler
