#include "tuft/sweep_cache.h"

#include "tuft/error.h"
#include "tuft/memory.h"
#include "tuft/parallel.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>

namespace tuft {

namespace {

// Tufts per thread below which a merge or patch stays on fewer threads: copying a small tuft
// costs less than starting a thread.
constexpr std::size_t kMinChunk = 32;

// A double's bits: the cache compares values to the bit, since a sweep of -0.0 need not be
// the sweep of 0.0 to the bit (and a NaN, which the sweep refuses, equals nothing).
std::uint64_t bitsOf(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

bool same(double a, double b) {
  return bitsOf(a) == bitsOf(b);
}

bool same(const Vec3& a, const Vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) { return same(x, y); });
}

bool same(const TuftStyle& a, const TuftStyle& b) {
  return a.shape == b.shape && same(a.flatness, b.flatness) && same(a.twist, b.twist) &&
         a.curl.kind == b.curl.kind && same(a.curl.amplitude, b.curl.amplitude) &&
         same(a.curl.turns, b.curl.turns) && same(a.curl.start, b.curl.start);
}

void combine(std::size_t& seed, std::uint64_t value) {
  seed ^= std::hash<std::uint64_t>()(value) + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
}

// The label of a generated tuft's sweep error: sweepTuft names a tuft "tuft <id>".
std::string generatedMessage(const char* what) {
  const std::string message = what;
  return message.rfind("tuft ", 0) == 0 ? "generated " + message : message;
}

// Resizes an array whose every element is about to be overwritten: growing past the capacity
// drops the old content first (so that it is not copied) and takes an eighth more room than
// needed, so that a mesh merged again into the same arrays after a few tufts were added still
// fits (new pages cost more than writing them, docs/performance.md), with huge pages advised
// for a large allocation (tuft/memory.h); nothing is initialised (MeshArray).
template <class T> void resizeForOverwrite(MeshArray<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    v.clear();
    const std::size_t room = n + n / 8;
    v.reserve(room);
    if (room * sizeof(T) >= kHugePageBytes) adviseHugePages(v.data(), room * sizeof(T));
  }
  v.resize(n);
}

// Throws LimitExceeded when a merged mesh of `triangles` would be larger than a sweep may
// make (sweep.h), with sweepHairstyle's message.
void checkTriangles(std::size_t triangles) {
  if (triangles > kMaxHairTriangles)
    throw LimitExceeded("the hairstyle would have " + std::to_string(triangles) +
                        " triangles (settings.sides, settings.sampling), at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed");
}

// rebuildSweepCache; tufts from `firstGenerated` on are a fill's (their errors say so).
SweepRebuild rebuild(const SweepCache* previous, const std::vector<TuftGeometry>& tufts,
                     const SweepContext& context, std::size_t firstGenerated) {
  SweepRebuild out;
  out.cache.context = context;
  out.cache.tufts.resize(tufts.size());

  // The previous sweeps by key: a tuft is found wherever it was (a generated tuft's index
  // and id shift when a user tuft is added before it).
  std::unordered_multimap<std::size_t, const std::shared_ptr<const SweptTuft>*> earlier;
  if (previous && sameSweepContext(previous->context, context)) {
    earlier.reserve(previous->tufts.size());
    for (const CachedTuft& t : previous->tufts)
      if (t.sweep) earlier.emplace(t.sweep->key, &t.sweep);
  }
  std::vector<std::size_t> keys(tufts.size());
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    CachedTuft& entry = out.cache.tufts[i];
    entry.id = tufts[i].id;
    entry.color = tufts[i].color;
    keys[i] = sweepKey(tufts[i]);
    const auto range = earlier.equal_range(keys[i]);
    for (auto it = range.first; it != range.second; ++it) {
      if (sameSweepInput((*it->second)->geometry, tufts[i])) {
        entry.sweep = *it->second;
        break;
      }
    }
    if (!entry.sweep) out.swept.push_back(i);
  }
  out.reused = tufts.size() - out.swept.size();

  parallelFor(out.swept.size(), context.options.threads, [&](std::size_t m) {
    const std::size_t i = out.swept[m];
    auto swept = std::make_shared<SweptTuft>();
    swept->geometry = tufts[i];
    swept->key = keys[i];
    try {
      sweepTuft(tufts[i], context.headCenter, context.f, context.options, swept->mesh);
    } catch (const LimitExceeded& e) {
      if (i < firstGenerated) throw;
      throw LimitExceeded(generatedMessage(e.what()));
    } catch (const InvalidInput& e) {
      if (i < firstGenerated) throw;
      throw InvalidInput(generatedMessage(e.what()));
    }
    out.cache.tufts[i].sweep = std::move(swept);
  });

  // Before anything is merged (the merge would throw the same, later).
  checkTriangles(out.cache.triangleCount());

  // The same layout: every tuft keeps the previous one's counts at its index.
  if (!previous || previous->tufts.size() != tufts.size()) return out;
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    const CachedTuft& before = previous->tufts[i];
    const CachedTuft& now = out.cache.tufts[i];
    if (!before.sweep || before.sweep->mesh.vertexCount() != now.sweep->mesh.vertexCount() ||
        before.sweep->mesh.triangleCount() != now.sweep->mesh.triangleCount()) {
      out.changed.clear();
      return out;
    }
    if (before.sweep != now.sweep || before.id != now.id || before.color != now.color)
      out.changed.push_back(i);
  }
  out.sameLayout = true;
  return out;
}

} // namespace

SweepContext sweepContext(const ProjectSettings& settings, const Vec3& headCenter) {
  SweepContext context;
  context.headCenter = headCenter;
  context.f = settings.f;
  context.options = settings.sweep;
  return context;
}

bool sameSweepContext(const SweepContext& a, const SweepContext& b) {
  const SweepOptions &s = a.options, &t = b.options;
  return same(a.headCenter, b.headCenter) && same(a.f, b.f) && s.sides == t.sides &&
         same(s.maxAngleDegrees, t.maxAngleDegrees) && same(s.radiusTolerance, t.radiusTolerance) &&
         s.minSamplesPerSegment == t.minSamplesPerSegment && s.maxDepth == t.maxDepth;
}

std::size_t sweepKey(const TuftGeometry& g) {
  std::size_t seed = g.controlPoints.size();
  for (const Vec3& p : g.controlPoints) {
    combine(seed, bitsOf(p.x));
    combine(seed, bitsOf(p.y));
    combine(seed, bitsOf(p.z));
  }
  combine(seed, bitsOf(g.maxDiameter));
  combine(seed, bitsOf(g.peak));
  combine(seed, static_cast<std::uint64_t>(g.profile));
  combine(seed, g.profileCurve.size());
  for (double v : g.profileCurve) combine(seed, bitsOf(v));
  const TuftStyle& style = g.style;
  combine(seed, static_cast<std::uint64_t>(style.shape));
  combine(seed, bitsOf(style.flatness));
  combine(seed, bitsOf(style.twist));
  combine(seed, static_cast<std::uint64_t>(style.curl.kind));
  combine(seed, bitsOf(style.curl.amplitude));
  combine(seed, bitsOf(style.curl.turns));
  combine(seed, bitsOf(style.curl.start));
  return seed;
}

bool sameSweepInput(const TuftGeometry& a, const TuftGeometry& b) {
  return same(a.maxDiameter, b.maxDiameter) && same(a.peak, b.peak) && a.profile == b.profile &&
         same(a.style, b.style) && same(a.profileCurve, b.profileCurve) &&
         a.controlPoints.size() == b.controlPoints.size() &&
         std::equal(a.controlPoints.begin(), a.controlPoints.end(), b.controlPoints.begin(),
                    [](const Vec3& p, const Vec3& q) { return same(p, q); });
}

std::size_t SweepCache::vertexCount() const {
  std::size_t n = 0;
  for (const CachedTuft& t : tufts) n += t.sweep ? t.sweep->mesh.vertexCount() : 0;
  return n;
}

std::size_t SweepCache::triangleCount() const {
  std::size_t n = 0;
  for (const CachedTuft& t : tufts) n += t.sweep ? t.sweep->mesh.triangleCount() : 0;
  return n;
}

SweepRebuild rebuildSweepCache(const SweepCache* previous, const std::vector<TuftGeometry>& tufts,
                               const SweepContext& context) {
  return rebuild(previous, tufts, context, tufts.size());
}

SweepRebuild rebuildSweepCache(const SweepCache* previous, const Hairstyle& hairstyle,
                               const ProjectSettings& settings, const Vec3& headCenter) {
  // The fills' tufts come last (hairstyle.h).
  std::size_t generated = 0;
  for (const FillSummary& fill : hairstyle.fills)
    generated += static_cast<std::size_t>(fill.around + fill.crown + fill.neck);
  const std::size_t count = hairstyle.tufts.size();
  return rebuild(previous, hairGeometry(hairstyle.tufts, settings),
                 sweepContext(settings, headCenter), count - std::min(generated, count));
}

void mergeSweepCache(const SweepCache& cache, HairMesh& out) {
  const std::size_t count = cache.tufts.size();
  for (std::size_t i = 0; i < count; ++i)
    if (!cache.tufts[i].sweep)
      throw InvalidInput("mergeSweepCache: tuft " + std::to_string(cache.tufts[i].id) +
                         " has no sweep");
  // Laid out first, as sweepHairstyle lays out its tufts; checked before any memory is taken.
  std::size_t vertices = 0, triangles = 0;
  out.tufts.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const CachedTuft& t = cache.tufts[i];
    const HairMesh& piece = t.sweep->mesh;
    out.tufts[i] = {t.id,
                    std::uint32_t(vertices),
                    std::uint32_t(piece.vertexCount()),
                    std::uint32_t(triangles),
                    std::uint32_t(piece.triangleCount()),
                    t.color};
    vertices += piece.vertexCount();
    triangles += piece.triangleCount();
  }
  try {
    checkTriangles(triangles);
  } catch (...) {
    out.clear();
    throw;
  }
  resizeForOverwrite(out.positions, vertices);
  resizeForOverwrite(out.normals, vertices);
  resizeForOverwrite(out.texCoords, vertices);
  resizeForOverwrite(out.radius, vertices);
  resizeForOverwrite(out.arcFraction, vertices);
  resizeForOverwrite(out.vertexTuft, vertices);
  resizeForOverwrite(out.triangles, 3 * triangles);
  resizeForOverwrite(out.triangleTuft, triangles);
  // Each thread writes its own tufts' ranges, which do not overlap.
  parallelChunks(
      count, cache.context.options.threads,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          const CachedTuft& t = cache.tufts[i];
          writeTuftRange(out, i, t.sweep->mesh, t.id, t.color);
        }
      },
      kMinChunk);
}

HairMesh mergeSweepCache(const SweepCache& cache) {
  HairMesh mesh;
  mergeSweepCache(cache, mesh);
  return mesh;
}

void patchSweepCache(const SweepCache& cache, const std::vector<std::size_t>& changed,
                     HairMesh& mesh) {
  // Everything is checked before anything is written.
  const std::size_t count = cache.tufts.size();
  if (mesh.tufts.size() != count)
    throw InvalidInput("patchSweepCache: a mesh of " + std::to_string(mesh.tufts.size()) +
                       " tufts is not the layout of a cache of " + std::to_string(count));
  std::size_t vertices = 0, triangles = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const TuftRange& r = mesh.tufts[i];
    const HairMesh* piece = cache.tufts[i].sweep ? &cache.tufts[i].sweep->mesh : nullptr;
    if (!piece || r.firstVertex != vertices || r.firstTriangle != triangles ||
        r.vertexCount != piece->vertexCount() || r.triangleCount != piece->triangleCount())
      throw InvalidInput("patchSweepCache: tufts[" + std::to_string(i) + "] (id " +
                         std::to_string(r.tuftId) + ") of the mesh is not laid out as the cache's");
    vertices += r.vertexCount;
    triangles += r.triangleCount;
  }
  if (mesh.positions.size() != vertices || mesh.normals.size() != vertices ||
      mesh.texCoords.size() != vertices || mesh.radius.size() != vertices ||
      mesh.arcFraction.size() != vertices || mesh.vertexTuft.size() != vertices ||
      mesh.triangles.size() != 3 * triangles || mesh.triangleTuft.size() != triangles)
    throw InvalidInput("patchSweepCache: the mesh arrays do not have the sizes of its tuft ranges");
  for (std::size_t i : changed)
    if (i >= count)
      throw InvalidInput("patchSweepCache: tuft index " + std::to_string(i) +
                         " is outside a cache of " + std::to_string(count) + " tufts");
  // Each tuft once, so that no two threads write the same range.
  std::vector<std::size_t> tufts = changed;
  if (!std::is_sorted(tufts.begin(), tufts.end()) ||
      std::adjacent_find(tufts.begin(), tufts.end()) != tufts.end()) {
    std::sort(tufts.begin(), tufts.end());
    tufts.erase(std::unique(tufts.begin(), tufts.end()), tufts.end());
  }
  parallelChunks(
      tufts.size(), cache.context.options.threads,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const CachedTuft& t = cache.tufts[tufts[k]];
          writeTuftRange(mesh, tufts[k], t.sweep->mesh, t.id, t.color);
        }
      },
      kMinChunk);
}

} // namespace tuft
