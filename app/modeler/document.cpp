#include "document.h"

#include "commands.h"

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/sweep_cache.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/polydata.h"

#include <QUndoStack>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace tuft::modeler {

namespace fs = std::filesystem;

namespace {

// How many loaded heads a document keeps so that undoing a head import is instant.
constexpr std::size_t kRecentHeads = 4;

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::shared_ptr<const HeadData> loadHeadData(const HeadReference& reference) {
  auto head = std::make_shared<HeadData>();
  head->reference = reference;
  head->mesh = vtk::loadHead(reference, ".");
  head->surface = std::make_unique<HeadSurface>(head->mesh);
  head->polyData = vtk::headToPolyData(head->mesh);
  return head;
}

} // namespace

std::string projectFolder(const QString& path) {
  if (path.isEmpty()) return {};
  const fs::path folder = fs::path(path.toStdString()).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

Document::Document(QObject* parent)
    : QObject(parent), hairData_(vtkSmartPointer<vtkPolyData>::New()), undo_(new QUndoStack(this)) {
  state_ = std::make_unique<DocumentState>();
  // A document always has a head; an empty placeholder until the first adopt.
  auto none = std::make_shared<HeadData>();
  none->polyData = vtkSmartPointer<vtkPolyData>::New();
  state_->head = none;
}

Document::~Document() {
  // The stack announces its last clean state while it goes; nobody may look at a document
  // that is half gone.
  undo_->blockSignals(true);
  delete undo_;
}

const Tuft* Document::findTuft(std::int32_t id) const {
  for (const Tuft& t : state_->hairstyle.tufts)
    if (t.id == id) return &t;
  return nullptr;
}

std::optional<std::int32_t> Document::generatingFill(std::int32_t id) const {
  const std::vector<Tuft>& tufts = state_->hairstyle.tufts;
  for (std::size_t i = 0; i < tufts.size(); ++i)
    if (tufts[i].id == id) return state_->hairstyle.generatingFill(i);
  return std::nullopt;
}

std::vector<std::int32_t> Document::generatedTufts(std::int32_t fillId) const {
  std::vector<std::int32_t> ids;
  const std::vector<Tuft>& tufts = state_->hairstyle.tufts;
  for (std::size_t i = 0; i < tufts.size(); ++i)
    if (state_->hairstyle.generatingFill(i) == fillId) ids.push_back(tufts[i].id);
  return ids;
}

const HairMesh* Document::tuftMesh(std::int32_t id) const {
  const std::vector<Tuft>& tufts = state_->hairstyle.tufts;
  for (std::size_t i = 0; i < tufts.size(); ++i)
    if (tufts[i].id == id) return &state_->sweep.tufts[i].sweep->mesh;
  return nullptr;
}

bool Document::isModified() const {
  return !undo_->isClean();
}

Project Document::emptyProject() {
  Project project;
  project.name = "Untitled";
  const std::vector<std::string> heads = vtk::builtinHeads();
  if (!heads.empty() && std::find(heads.begin(), heads.end(), "mannequin") == heads.end())
    project.head.builtin = heads.front();
  return project;
}

std::unique_ptr<DocumentState> Document::build(const Project& input, const std::string& projectDir,
                                               const DocumentState* previous, int threads) {
  auto state = std::make_unique<DocumentState>();
  state->project = withAbsoluteHeadPath(input, projectDir);
  const Project& project = state->project;
  // The project file's rules, on the project as it would be saved: a head path is then
  // relative (in memory it is absolute on purpose, see tuft/edits.h withAbsoluteHeadPath).
  Project asSaved = project;
  if (!asSaved.head.path.empty())
    asSaved.head.path = fs::path(asSaved.head.path).filename().string();
  validateProject(asSaved, project.name.empty() ? "project" : project.name);

  // The head: reuse a loaded one when the reference is the same.
  if (previous) state->recentHeads = previous->recentHeads;
  for (const auto& head : state->recentHeads) {
    if (head->reference == project.head) {
      state->head = head;
      break;
    }
  }
  if (!state->head) {
    state->head = loadHeadData(project.head);
    state->recentHeads.insert(state->recentHeads.begin(), state->head);
    if (state->recentHeads.size() > kRecentHeads) state->recentHeads.resize(kRecentHeads);
  }
  const HeadData& head = *state->head;

  auto start = Clock::now();
  state->hairstyle = expandHairstyle(project, *head.surface);
  state->timing.expand = millisecondsSince(start);

  // The sweep: only what the previous state's cache does not have (a generated tuft is found
  // there under whatever id it had).
  start = Clock::now();
  ProjectSettings settings = project.settings;
  settings.sweep.threads = threads;
  SweepRebuild rebuilt = rebuildSweepCache(previous ? &previous->sweep : nullptr, state->hairstyle,
                                           settings, head.mesh.center);
  state->timing.sweep = millisecondsSince(start);
  state->timing.swept = static_cast<int>(rebuilt.swept.size());
  state->timing.reused = static_cast<int>(rebuilt.reused);
  state->sweep = std::move(rebuilt.cache);

  // After a previous state, install makes the mesh in the current one's arrays: the same
  // layout writes only the changed tufts' ranges (a slider step on one tuft of a thousand
  // copies one tuft, not the whole hair, twice), a new one is merged without new memory.
  if (previous) {
    state->mergeAt = previous;
    state->timing.patched = rebuilt.sameLayout && !state->hairstyle.tufts.empty();
    if (state->timing.patched) state->changedTufts = std::move(rebuilt.changed);
    return state;
  }
  start = Clock::now();
  mergeSweepCache(state->sweep, state->mesh);
  state->timing.merge = millisecondsSince(start);
  return state;
}

std::unique_ptr<DocumentState> Document::read(const std::string& path, int threads) {
  const Project project = loadProject(path);
  return build(project, projectFolder(QString::fromStdString(path)), nullptr, threads);
}

void Document::install(std::unique_ptr<DocumentState> state) {
  const bool headChanged = state->head != state_->head;
  bool patched = false;
  if (state->mergeAt) {
    auto start = Clock::now();
    if (state->mergeAt == state_.get()) {
      // Take the current mesh's arrays over; the patch checks that they have the layout, and
      // leaves them as they were when not.
      state->mesh = std::move(state_->mesh);
      if (state->timing.patched) {
        try {
          patchSweepCache(state->sweep, state->changedTufts, state->mesh);
          patched = true;
        } catch (const InvalidInput&) {
        }
      }
    }
    // A new layout, or built against a state that is no longer current: merged in full from
    // its own cache (nothing is swept again). The size was checked by the build.
    if (!patched) mergeSweepCache(state->sweep, state->mesh);
    state->timing.patched = patched;
    state->timing.merge = millisecondsSince(start);
    state->mergeAt = nullptr;
  }
  // The same polydata object for the document's life: the mappers that show it follow.
  const auto start = Clock::now();
  if (patched) {
    vtk::updateHairPolyDataRanges(state->mesh, state->changedTufts, state->project.name, *hairData_,
                                  vtk::HairColors::PerTuft);
  } else {
    vtk::updateHairPolyData(state->mesh, state->project.name, *hairData_, vtk::HairColors::PerTuft);
  }
  state->timing.convert = millisecondsSince(start);
  state_ = std::move(state);
  hairData_->Modified();
  if (headChanged) emit this->headChanged();
  emit projectChanged();
}

void Document::adopt(std::unique_ptr<DocumentState> state, const QString& path) {
  undo_->clear();
  install(std::move(state));
  path_ = path;
  undo_->setClean();
  emit pathChanged();
}

void Document::setProject(const Project& project) {
  // Projects in memory carry absolute head paths already; the folder only matters for a
  // relative one that an editor put there.
  install(build(project, projectFolder(path_), state_.get()));
}

void Document::change(const QString& text, const Project& after, const QString& mergeKey) {
  // Build first: a project that cannot be built is never pushed.
  std::unique_ptr<DocumentState> built = build(after, projectFolder(path_), state_.get());
  const Project before = state_->project;
  install(std::move(built));
  undo_->push(new ProjectCommand(this, text, before, state_->project, mergeKey));
}

void Document::change(const QString& text, std::unique_ptr<DocumentState> built) {
  const Project before = state_->project;
  install(std::move(built));
  undo_->push(new ProjectCommand(this, text, before, state_->project, QString()));
}

void Document::change(const QString& text, const Project& before, const Project& after) {
  if (!(state_->project == after)) setProject(after);
  undo_->push(new ProjectCommand(this, text, before, state_->project, QString()));
}

Project Document::projectForFolder(const std::string& folder) const {
  return withHeadPathRelativeTo(state_->project, folder);
}

void Document::save(const QString& path) {
  const std::string file = path.toStdString();
  // In memory the head path is absolute: relative to the file's folder it must stay inside it.
  saveProject(relocateProject(state_->project, "", file), file);
  path_ = path;
  undo_->setClean();
  emit pathChanged();
}

} // namespace tuft::modeler
