#include "document.h"

#include "commands.h"

#include "tuft/error.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/polydata.h"

#include <QUndoStack>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <unordered_map>

namespace tuft::modeler {

namespace fs = std::filesystem;

namespace {

// How many loaded heads a document keeps so that undoing a head import is instant.
constexpr std::size_t kRecentHeads = 4;

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void hashCombine(std::size_t& seed, std::size_t value) {
  seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
}

std::size_t hashDouble(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return std::hash<std::uint64_t>()(bits);
}

std::size_t geometryHash(const TuftGeometry& g) {
  std::size_t seed = g.controlPoints.size();
  for (const Vec3& p : g.controlPoints) {
    hashCombine(seed, hashDouble(p.x));
    hashCombine(seed, hashDouble(p.y));
    hashCombine(seed, hashDouble(p.z));
  }
  hashCombine(seed, hashDouble(g.maxDiameter));
  hashCombine(seed, hashDouble(g.peak));
  hashCombine(seed, static_cast<std::size_t>(g.profile));
  // A tuft keeps its curve under the other profiles, where the sweep ignores it; hashing it
  // anyway only costs a re-sweep when it is edited.
  for (double v : g.profileCurve) hashCombine(seed, hashDouble(v));
  const TuftStyle& style = g.style;
  hashCombine(seed, static_cast<std::size_t>(style.shape));
  hashCombine(seed, hashDouble(style.flatness));
  hashCombine(seed, hashDouble(style.twist));
  hashCombine(seed, static_cast<std::size_t>(style.curl.kind));
  hashCombine(seed, hashDouble(style.curl.amplitude));
  hashCombine(seed, hashDouble(style.curl.turns));
  hashCombine(seed, hashDouble(style.curl.start));
  return seed;
}

bool sameGeometry(const SweptTuft& cached, const TuftGeometry& g, std::size_t hash) {
  return cached.hash == hash && cached.maxDiameter == g.maxDiameter && cached.peak == g.peak &&
         cached.profile == g.profile && cached.style == g.style &&
         cached.profileCurve == g.profileCurve && cached.controlPoints == g.controlPoints;
}

// Everything besides a tuft's own geometry that its sweep depends on.
bool sameSweepContext(const DocumentState& a, const Project& project, const HeadData& head) {
  const ProjectSettings& s = a.project.settings;
  const ProjectSettings& t = project.settings;
  return a.head->mesh.center == head.mesh.center && s.f == t.f && s.sweep.sides == t.sweep.sides &&
         s.sweep.maxAngleDegrees == t.sweep.maxAngleDegrees &&
         s.sweep.radiusTolerance == t.sweep.radiusTolerance &&
         s.sweep.minSamplesPerSegment == t.sweep.minSamplesPerSegment &&
         s.sweep.maxDepth == t.sweep.maxDepth;
}

// Relative head paths become absolute against the project's folder, so that the in-memory
// project does not depend on where it will be saved.
Project withAbsoluteHeadPath(Project project, const std::string& projectDir) {
  if (!project.head.path.empty()) {
    fs::path head(project.head.path);
    if (head.is_relative()) {
      const fs::path base = projectDir.empty() ? fs::current_path() : fs::path(projectDir);
      head = fs::absolute(base / head);
    }
    project.head.path = head.lexically_normal().string();
  }
  return project;
}

std::shared_ptr<const HeadData> loadHeadData(const HeadReference& reference) {
  auto head = std::make_shared<HeadData>();
  head->reference = reference;
  head->mesh = vtk::loadHead(reference, ".");
  head->surface = std::make_unique<HeadSurface>(head->mesh);
  head->polyData = vtk::headToPolyData(head->mesh);
  return head;
}

// Runs work(i) for i in [0, count) on up to `threads` threads (0 = all hardware threads);
// the first exception is passed on once every thread has stopped.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work) {
  unsigned workers = threads > 0 ? static_cast<unsigned>(threads)
                                 : std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, count));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) work(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto run = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count || stop) return;
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// Appends one cached tuft to the merged mesh under its current id and colour.
void appendTuft(const HairMesh& piece, std::int32_t id, const Color& color, HairMesh& out) {
  const auto firstVertex = static_cast<std::uint32_t>(out.positions.size());
  const auto firstTriangle = static_cast<std::uint32_t>(out.triangleCount());
  out.positions.insert(out.positions.end(), piece.positions.begin(), piece.positions.end());
  out.normals.insert(out.normals.end(), piece.normals.begin(), piece.normals.end());
  out.texCoords.insert(out.texCoords.end(), piece.texCoords.begin(), piece.texCoords.end());
  out.radius.insert(out.radius.end(), piece.radius.begin(), piece.radius.end());
  out.arcFraction.insert(out.arcFraction.end(), piece.arcFraction.begin(), piece.arcFraction.end());
  out.vertexTuft.insert(out.vertexTuft.end(), piece.positions.size(), id);
  const std::size_t firstIndex = out.triangles.size();
  out.triangles.resize(firstIndex + piece.triangles.size());
  std::uint32_t* indices = out.triangles.data() + firstIndex;
  for (std::size_t i = 0; i < piece.triangles.size(); ++i)
    indices[i] = piece.triangles[i] + firstVertex;
  out.triangleTuft.insert(out.triangleTuft.end(), piece.triangleCount(), id);
  TuftRange range;
  range.tuftId = id;
  range.firstVertex = firstVertex;
  range.vertexCount = static_cast<std::uint32_t>(piece.positions.size());
  range.firstTriangle = firstTriangle;
  range.triangleCount = static_cast<std::uint32_t>(piece.triangleCount());
  range.color = color;
  out.tufts.push_back(range);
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
  state_->polyData = vtkSmartPointer<vtkPolyData>::New();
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
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    if (tufts[i].id == id) {
      if (state_->owner[i] == 0) return std::nullopt;
      return state_->owner[i];
    }
  }
  return std::nullopt;
}

std::vector<std::int32_t> Document::generatedTufts(std::int32_t fillId) const {
  std::vector<std::int32_t> ids;
  const std::vector<Tuft>& tufts = state_->hairstyle.tufts;
  for (std::size_t i = 0; i < tufts.size(); ++i)
    if (state_->owner[i] == fillId) ids.push_back(tufts[i].id);
  return ids;
}

const HairMesh* Document::tuftMesh(std::int32_t id) const {
  const std::vector<Tuft>& tufts = state_->hairstyle.tufts;
  for (std::size_t i = 0; i < tufts.size(); ++i)
    if (tufts[i].id == id) return &state_->swept[i]->mesh;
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
  // relative (in memory it is absolute on purpose, see withAbsoluteHeadPath).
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

  const std::vector<Tuft>& tufts = state->hairstyle.tufts;
  state->owner.assign(tufts.size(), 0);
  std::size_t next = project.tufts.size();
  for (const FillSummary& fill : state->hairstyle.fills) {
    const std::size_t count = static_cast<std::size_t>(fill.around + fill.crown + fill.neck);
    for (std::size_t i = 0; i < count && next < tufts.size(); ++i)
      state->owner[next++] = fill.fillId;
  }

  // Swept tufts of the previous state, by geometry: ids of generated tufts shift whenever a
  // user tuft is added, so the id is no key.
  std::unordered_multimap<std::size_t, std::shared_ptr<const SweptTuft>> cache;
  if (previous && previous->head && sameSweepContext(*previous, project, head)) {
    cache.reserve(previous->swept.size());
    for (const auto& swept : previous->swept) cache.emplace(swept->hash, swept);
  }

  start = Clock::now();
  state->swept.resize(tufts.size());
  std::vector<std::size_t> missing;
  std::vector<TuftGeometry> geometry(tufts.size());
  std::vector<std::size_t> hashes(tufts.size());
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    geometry[i] = tuftGeometry(tufts[i], project.settings);
    hashes[i] = geometryHash(geometry[i]);
    const auto range = cache.equal_range(hashes[i]);
    for (auto it = range.first; it != range.second; ++it) {
      if (sameGeometry(*it->second, geometry[i], hashes[i])) {
        state->swept[i] = it->second;
        break;
      }
    }
    if (!state->swept[i]) missing.push_back(i);
  }
  parallelFor(missing.size(), threads, [&](std::size_t m) {
    const std::size_t i = missing[m];
    auto swept = std::make_shared<SweptTuft>();
    swept->controlPoints = geometry[i].controlPoints;
    swept->maxDiameter = geometry[i].maxDiameter;
    swept->peak = geometry[i].peak;
    swept->profile = geometry[i].profile;
    swept->profileCurve = geometry[i].profileCurve;
    swept->style = geometry[i].style;
    swept->hash = hashes[i];
    try {
      sweepTuft(geometry[i], head.mesh.center, project.settings.f, project.settings.sweep,
                swept->mesh);
    } catch (const InvalidInput& e) {
      const std::string what = i < project.tufts.size()
                                   ? "tuft " + std::to_string(tufts[i].id)
                                   : "generated tuft " + std::to_string(tufts[i].id);
      throw InvalidInput(what + ": " + e.what());
    }
    state->swept[i] = std::move(swept);
  });
  state->timing.sweep = millisecondsSince(start);
  state->timing.swept = static_cast<int>(missing.size());
  state->timing.reused = static_cast<int>(tufts.size() - missing.size());

  // The same tufts with the same sizes as the current mesh: only the changed ranges need
  // writing, which install does in place (a slider step on one tuft of a thousand copies one
  // tuft, not the whole hair, twice).
  if (!tufts.empty() && previous && previous->polyData && previous->polyData->GetPoints() &&
      previous->swept.size() == tufts.size() && previous->mesh.tufts.size() == tufts.size()) {
    bool sameSizes = true;
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < tufts.size() && sameSizes; ++i) {
      const HairMesh& before = previous->swept[i]->mesh;
      const HairMesh& after = state->swept[i]->mesh;
      sameSizes = before.positions.size() == after.positions.size() &&
                  before.triangles.size() == after.triangles.size();
      const TuftRange& range = previous->mesh.tufts[i];
      if (state->swept[i] != previous->swept[i] || range.tuftId != tufts[i].id ||
          range.color != tufts[i].color)
        changed.push_back(i);
    }
    if (sameSizes) {
      state->patchOf = previous;
      state->changedTufts = std::move(changed);
      state->timing.patched = true;
      return state;
    }
  }

  start = Clock::now();
  std::size_t vertices = 0;
  std::size_t indices = 0;
  for (const auto& swept : state->swept) {
    vertices += swept->mesh.positions.size();
    indices += swept->mesh.triangles.size();
  }
  HairMesh& mesh = state->mesh;
  mesh.positions.reserve(vertices);
  mesh.normals.reserve(vertices);
  mesh.texCoords.reserve(vertices);
  mesh.radius.reserve(vertices);
  mesh.arcFraction.reserve(vertices);
  mesh.vertexTuft.reserve(vertices);
  mesh.triangles.reserve(indices);
  mesh.triangleTuft.reserve(indices / 3);
  mesh.tufts.reserve(tufts.size());
  for (std::size_t i = 0; i < tufts.size(); ++i)
    appendTuft(state->swept[i]->mesh, tufts[i].id, tufts[i].color, mesh);
  state->timing.merge = millisecondsSince(start);

  start = Clock::now();
  state->polyData = vtk::hairToPolyData(mesh, project.name);
  state->polyData->GetPointData()->AddArray(vtk::tuftColors(mesh));
  state->timing.convert = millisecondsSince(start);
  return state;
}

std::unique_ptr<DocumentState> Document::read(const std::string& path, int threads) {
  const Project project = loadProject(path);
  return build(project, projectFolder(QString::fromStdString(path)), nullptr, threads);
}

void Document::install(std::unique_ptr<DocumentState> state) {
  const bool headChanged = state->head != state_->head;
  if (state->patchOf && state->patchOf == state_.get()) {
    // Take the current mesh and polydata over and rewrite the changed tufts' ranges.
    state->mesh = std::move(state_->mesh);
    state->polyData = state_->polyData;
    patchRanges(*state);
    state->patchOf = nullptr;
    state_ = std::move(state);
  } else {
    if (state->patchOf) {
      // Built against a state that is no longer current: merge in full after all.
      state = build(state->project, "", nullptr);
    }
    state_ = std::move(state);
    // The same polydata object for the document's life: the mappers that show it follow.
    hairData_->ShallowCopy(state_->polyData);
  }
  hairData_->Modified();
  if (headChanged) emit this->headChanged();
  emit projectChanged();
}

void Document::patchRanges(DocumentState& state) {
  const auto start = Clock::now();
  if (state.changedTufts.empty()) return;
  HairMesh& mesh = state.mesh;
  const std::vector<Tuft>& tufts = state.hairstyle.tufts;
  vtkPointData* pointData = hairData_->GetPointData();
  auto floats = [](vtkDataArray* array) { return static_cast<float*>(array->GetVoidPointer(0)); };
  auto ints = [](vtkDataArray* array) {
    return static_cast<std::int32_t*>(array->GetVoidPointer(0));
  };
  vtkDataArray* points = hairData_->GetPoints()->GetData();
  vtkDataArray* normals = pointData->GetArray(vtk::arrays::kNormals);
  vtkDataArray* texCoords = pointData->GetArray(vtk::arrays::kTCoords);
  vtkDataArray* radius = pointData->GetArray(vtk::arrays::kRadius);
  vtkDataArray* arcFraction = pointData->GetArray(vtk::arrays::kArcFraction);
  vtkDataArray* vertexTuft = pointData->GetArray(vtk::arrays::kTuftId);
  vtkDataArray* colors = pointData->GetArray(vtk::arrays::kColors);
  vtkDataArray* triangleTuft = hairData_->GetCellData()->GetArray(vtk::arrays::kTuftId);
  vtkDataArray* connectivity = hairData_->GetPolys()->GetConnectivityArray();
  for (std::size_t i : state.changedTufts) {
    const HairMesh& piece = state.swept[i]->mesh;
    TuftRange& range = mesh.tufts[i];
    range.tuftId = tufts[i].id;
    range.color = tufts[i].color;
    const std::size_t v = range.firstVertex;
    const std::size_t n = piece.positions.size();
    std::copy(piece.positions.begin(), piece.positions.end(), mesh.positions.begin() + v);
    std::copy(piece.normals.begin(), piece.normals.end(), mesh.normals.begin() + v);
    std::copy(piece.texCoords.begin(), piece.texCoords.end(), mesh.texCoords.begin() + v);
    std::copy(piece.radius.begin(), piece.radius.end(), mesh.radius.begin() + v);
    std::copy(piece.arcFraction.begin(), piece.arcFraction.end(), mesh.arcFraction.begin() + v);
    std::fill_n(mesh.vertexTuft.begin() + v, n, range.tuftId);
    const std::size_t t = range.firstTriangle;
    for (std::size_t k = 0; k < piece.triangles.size(); ++k)
      mesh.triangles[3 * t + k] = piece.triangles[k] + range.firstVertex;
    std::fill_n(mesh.triangleTuft.begin() + t, piece.triangleCount(), range.tuftId);

    // The same ranges of the VTK arrays, which hairToPolyData laid out like the mesh.
    std::memcpy(floats(points) + 3 * v, mesh.positions.data() + v, n * sizeof(glm::vec3));
    std::memcpy(floats(normals) + 3 * v, mesh.normals.data() + v, n * sizeof(glm::vec3));
    std::memcpy(floats(texCoords) + 2 * v, mesh.texCoords.data() + v, n * sizeof(glm::vec2));
    std::memcpy(floats(radius) + v, mesh.radius.data() + v, n * sizeof(float));
    std::memcpy(floats(arcFraction) + v, mesh.arcFraction.data() + v, n * sizeof(float));
    std::fill_n(ints(vertexTuft) + v, n, range.tuftId);
    auto* rgb = static_cast<unsigned char*>(colors->GetVoidPointer(0)) + 3 * v;
    for (std::size_t k = 0; k < n; ++k) {
      rgb[3 * k] = range.color.r;
      rgb[3 * k + 1] = range.color.g;
      rgb[3 * k + 2] = range.color.b;
    }
    std::fill_n(ints(triangleTuft) + t, piece.triangleCount(), range.tuftId);
    std::memcpy(ints(connectivity) + 3 * t, mesh.triangles.data() + 3 * t,
                piece.triangles.size() * sizeof(std::uint32_t));
  }
  for (vtkDataArray* array : {points, normals, texCoords, radius, arcFraction, vertexTuft, colors,
                              triangleTuft, connectivity})
    array->Modified();
  hairData_->GetPoints()->Modified();
  hairData_->GetPolys()->Modified();
  state.timing.merge = millisecondsSince(start);
  state.timing.convert = 0;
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
  Project project = state_->project;
  if (!project.head.path.empty() && !folder.empty()) {
    std::error_code error;
    const fs::path base = fs::absolute(folder, error);
    const fs::path relative = fs::path(project.head.path).lexically_relative(base);
    if (!error && !relative.empty()) project.head.path = relative.generic_string();
  }
  return project;
}

void Document::save(const QString& path) {
  const std::string file = path.toStdString();
  saveProject(projectForFolder(projectFolder(path)), file);
  path_ = path;
  undo_->setClean();
  emit pathChanged();
}

} // namespace tuft::modeler
