// The sweep of tufts and hairstyles (paper section 3; docs/architecture.md, "The sweep",
// step 5): the checks, the plan of one tuft (validated, its stroke made and sampled, styled,
// counted), and the driver: plans in parallel, the output sized once from the counts, every
// tuft written into its own range in parallel (tuft/parallel.h). The sampler is
// sweep_sampler.cpp, the tube writer sweep_tube.cpp (sweep_internal.h).

#include "sweep_internal.h"
#include "tuft/error.h"
#include "tuft/memory.h"
#include "tuft/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>

namespace tuft {

namespace detail {

void checkSweepOptions(const SweepOptions& o) {
  if (o.sides < 3 || o.sides > 64)
    throw InvalidInput("sweep: sides " + std::to_string(o.sides) + " is outside 3..64");
  if (!(o.maxAngleDegrees > 0.0 && o.maxAngleDegrees <= 90.0))
    throw InvalidInput("sweep: maxAngleDegrees must be in (0, 90]");
  if (!(o.radiusTolerance > 0.0 && o.radiusTolerance <= 1.0))
    throw InvalidInput("sweep: radiusTolerance must be in (0, 1]");
  if (o.minSamplesPerSegment < 1 || o.minSamplesPerSegment > 64)
    throw InvalidInput("sweep: minSamplesPerSegment must be in 1..64");
  if (o.maxDepth < 0 || o.maxDepth > 12) throw InvalidInput("sweep: maxDepth must be in 0..12");
}

} // namespace detail

namespace {

using detail::RingTables;
using detail::TuftPlan;

// The rules of tuft/profile.h for a profile curve (the project file gives the same with paths).
void checkProfileCurve(const std::vector<double>& curve, const std::string& who) {
  if (curve.size() < kMinProfileCurveValues || curve.size() > kMaxProfileCurveValues)
    throw InvalidInput(who + ": the profile curve has " + std::to_string(curve.size()) +
                       " values, it needs 1 to 16");
  for (double v : curve)
    if (!(v > 0.0 && v <= 1.0))
      throw InvalidInput(who + ": a profile curve value is outside (0, 1]");
}

void planTuft(const TuftGeometry& tuft, const Vec3& headCenter, double f,
              const SweepOptions& options, TuftPlan& plan) {
  const std::string who = "tuft " + std::to_string(tuft.id);
  if (!(tuft.maxDiameter > 0.0) || !std::isfinite(tuft.maxDiameter))
    throw InvalidInput(who + ": the diameter must be positive and finite");
  if (!(tuft.peak > 0.0 && tuft.peak < 1.0))
    throw InvalidInput(who + ": the peak position must be inside (0, 1)");
  for (const Vec3& p : tuft.controlPoints)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InvalidInput(who + ": a control point is not finite");
  checkStyle(tuft.style, who);
  if (tuft.profile == ProfileShape::Curve) checkProfileCurve(tuft.profileCurve, who);
  Stroke stroke;
  try {
    stroke = makeStroke(tuft.controlPoints, headCenter, f);
  } catch (const InvalidInput& e) {
    throw InvalidInput(who + ": " + e.what());
  }
  try {
    detail::sampleInto(stroke, tuft.profile, tuft.profileCurve, tuft.maxDiameter, tuft.peak,
                       options, plan.samples);
  } catch (const LimitExceeded& e) {
    throw LimitExceeded(who + ": " + e.what());
  } catch (const InvalidInput& e) {
    throw InvalidInput(who + ": " + e.what());
  }
  const std::vector<StrokeSample>& s = plan.samples;
  plan.root = 0;
  while (plan.root + 1 < s.size() && s[plan.root].t < stroke.knots[1]) ++plan.root;
  plan.away = tuft.controlPoints.front() - headCenter;
  detail::styleSamples(
      stroke, {tuft.style, tuft.profile, tuft.profileCurve, tuft.maxDiameter, tuft.peak, plan.away},
      options, plan.samples, plan.root, plan.styled);
  // In 64 bits: the limit below is what keeps the 32-bit counts from wrapping.
  const std::uint64_t rings = s.size() - 2;
  const std::uint64_t sides = static_cast<std::uint64_t>(options.sides);
  if (2 * rings * sides > kMaxHairTriangles)
    throw LimitExceeded(who + ": " + std::to_string(2 * rings * sides) + " triangles, at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed");
  plan.vertexCount = static_cast<std::uint32_t>(rings * sides + 2);
  plan.triangleCount = static_cast<std::uint32_t>(2 * rings * sides);
}

// Tufts per worker below which a hairstyle is swept on fewer threads: starting a thread costs
// more than sweeping a few tufts.
constexpr std::size_t kMinTuftsPerWorker = 32;

// Resizes an array whose every element is about to be overwritten. Growing past the capacity
// drops the old content first, so that it is not copied into the new allocation, and advises
// huge pages for a large one; nothing is initialised (MeshArray). Returns true when the
// array was allocated anew (its pages are not in memory yet).
template <class T> bool resizeForOverwrite(MeshArray<T>& v, std::size_t n) {
  const bool grows = n > v.capacity();
  if (grows) {
    v.clear();
    v.reserve(n);
    if (n * sizeof(T) >= kHugePageBytes) adviseHugePages(v.data(), n * sizeof(T));
  }
  v.resize(n);
  return grows;
}

// Touches every memory page of [begin, end) once, writing a zero byte at the first address
// of the range and at each page boundary inside it: a freshly allocated array then takes its
// page faults (the kernel clearing each page) in one tight pass, before the sweep's writes
// start, instead of in the middle of them, where every cleared page evicts the tuft being
// written from the caches. Only bytes inside the range are written, so threads touching
// neighbouring ranges never write the same byte; the range is overwritten afterwards.
void touchPages(void* begin, void* end) {
  constexpr std::uintptr_t page = 4096;
  auto* first = static_cast<volatile unsigned char*>(begin);
  auto* last = static_cast<volatile unsigned char*>(end);
  if (first >= last) return;
  *first = 0;
  const std::uintptr_t start = (reinterpret_cast<std::uintptr_t>(begin) + page) & ~(page - 1);
  for (std::uintptr_t p = start; p < reinterpret_cast<std::uintptr_t>(end); p += page)
    *reinterpret_cast<volatile unsigned char*>(p) = 0;
}

// touchPages for the parts of every output array that tufts [begin, end) will write.
void touchPages(HairMesh& m, std::size_t begin, std::size_t end) {
  if (begin >= end) return;
  const TuftRange &a = m.tufts[begin], &b = m.tufts[end - 1];
  const std::size_t v0 = a.firstVertex, v1 = std::size_t(b.firstVertex) + b.vertexCount;
  const std::size_t t0 = a.firstTriangle, t1 = std::size_t(b.firstTriangle) + b.triangleCount;
  const auto touch = [](auto& v, std::size_t from, std::size_t to) {
    touchPages(v.data() + from, v.data() + to);
  };
  touch(m.positions, v0, v1);
  touch(m.normals, v0, v1);
  touch(m.texCoords, v0, v1);
  touch(m.radius, v0, v1);
  touch(m.arcFraction, v0, v1);
  touch(m.vertexTuft, v0, v1);
  touch(m.triangles, 3 * t0, 3 * t1);
  touch(m.triangleTuft, t0, t1);
}

// Returns true when any array had to be allocated anew.
bool resizeForOverwrite(HairMesh& out, std::size_t vertices, std::size_t triangles) {
  bool fresh = resizeForOverwrite(out.positions, vertices);
  fresh |= resizeForOverwrite(out.normals, vertices);
  fresh |= resizeForOverwrite(out.texCoords, vertices);
  fresh |= resizeForOverwrite(out.radius, vertices);
  fresh |= resizeForOverwrite(out.arcFraction, vertices);
  fresh |= resizeForOverwrite(out.vertexTuft, vertices);
  fresh |= resizeForOverwrite(out.triangles, 3 * triangles);
  fresh |= resizeForOverwrite(out.triangleTuft, triangles);
  return fresh;
}

} // namespace

std::uint64_t minimumTuftTriangles(std::size_t controlPoints, const SweepOptions& options) {
  if (controlPoints < 2) return 0;
  // Samples: the root knot, then minSamplesPerSegment per segment (n control points and P_0
  // make n segments); rings are the samples less the two apexes.
  const std::uint64_t samples =
      1 + std::uint64_t(controlPoints) * std::uint64_t(std::max(options.minSamplesPerSegment, 1));
  return 2 * (samples - 2) * std::uint64_t(std::max(options.sides, 0));
}

void sweepTuft(const TuftGeometry& tuft, const Vec3& headCenter, double f,
               const SweepOptions& options, HairMesh& out) {
  detail::checkSweepOptions(options);
  TuftPlan plan;
  planTuft(tuft, headCenter, f, options, plan);
  const auto firstVertex = static_cast<std::uint32_t>(out.vertexCount());
  const auto firstTriangle = static_cast<std::uint32_t>(out.triangleCount());
  out.resize(out.vertexCount() + plan.vertexCount, out.triangleCount() + plan.triangleCount);
  std::vector<Frame> frames;
  detail::writeTuft(tuft, plan, RingTables(options.sides), firstVertex,
                    detail::arraysAt(out, firstVertex, firstTriangle), frames);
  out.tufts.push_back(
      {tuft.id, firstVertex, plan.vertexCount, firstTriangle, plan.triangleCount, tuft.color});
}

double sweptCurlAmplitude(const TuftGeometry& tuft, const Vec3& headCenter, double f,
                          const SweepOptions& options) {
  detail::checkSweepOptions(options);
  TuftPlan plan;
  planTuft(tuft, headCenter, f, options, plan);
  return plan.styled.curlAmplitude / tuft.maxDiameter;
}

void sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                    const SweepOptions& options, HairMesh& out) {
  detail::checkSweepOptions(options);
  // `out` is not cleared before the work: every element is overwritten, so arrays that keep
  // their size are not written twice. On an error it is left empty, as if it had been.
  // From the counts alone, before any tuft is sampled: the fewest triangles each tuft can
  // make (minimumTuftTriangles); the samples of a hairstyle far beyond the limit would take
  // gigabytes before the exact count below refuses it.
  std::uint64_t fewest = 0;
  for (const TuftGeometry& t : tufts)
    fewest += minimumTuftTriangles(t.controlPoints.size(), options);
  if (fewest > kMaxHairTriangles) {
    out.clear();
    throw LimitExceeded("the hairstyle would have at least " + std::to_string(fewest) +
                        " triangles (settings.sides, settings.sampling), at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed");
  }
  // And while they are sampled: refinement can make each tuft far more than its fewest, so no
  // more tufts are planned once those planned have twice the limit (the plans so far then hold
  // at most about that many samples' worth of memory, and a hairstyle within twice the limit
  // still gets its exact count below).
  constexpr std::uint64_t kPlanningStop = 2 * std::uint64_t(kMaxHairTriangles);
  std::atomic<std::uint64_t> planned{0};
  std::vector<TuftPlan> plans(tufts.size());
  try {
    parallelChunks(
        tufts.size(), options.threads,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) {
            if (planned.load(std::memory_order_relaxed) > kPlanningStop)
              throw LimitExceeded("the hairstyle would have more than " +
                                  std::to_string(kPlanningStop) +
                                  " triangles (settings.sides, settings.sampling), at most " +
                                  std::to_string(kMaxHairTriangles) + " are allowed");
            planTuft(tufts[i], headCenter, f, options, plans[i]);
            planned.fetch_add(plans[i].triangleCount, std::memory_order_relaxed);
          }
        },
        kMinTuftsPerWorker);
  } catch (...) {
    out.clear();
    throw;
  }
  std::size_t vertices = 0, triangles = 0;
  out.tufts.resize(tufts.size());
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    out.tufts[i] = {tufts[i].id,
                    std::uint32_t(vertices),
                    plans[i].vertexCount,
                    std::uint32_t(triangles),
                    plans[i].triangleCount,
                    tufts[i].color};
    vertices += plans[i].vertexCount;
    triangles += plans[i].triangleCount;
  }
  // Checked before any memory is taken for the mesh (about 40 bytes per triangle).
  if (triangles > kMaxHairTriangles) {
    out.clear();
    throw LimitExceeded("the hairstyle would have " + std::to_string(triangles) +
                        " triangles (settings.sides, settings.sampling), at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed");
  }
  const bool fresh = resizeForOverwrite(out, vertices, triangles);
  const RingTables tables(options.sides);
  parallelChunks(
      tufts.size(), options.threads,
      [&](std::size_t begin, std::size_t end) {
        if (fresh) touchPages(out, begin, end);
        std::vector<Frame> frames;
        for (std::size_t i = begin; i < end; ++i) {
          const TuftRange& range = out.tufts[i];
          detail::writeTuft(tufts[i], plans[i], tables, range.firstVertex,
                            detail::arraysAt(out, range.firstVertex, range.firstTriangle), frames);
        }
      },
      kMinTuftsPerWorker);
}

HairMesh sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                        const SweepOptions& options) {
  HairMesh mesh;
  sweepHairstyle(tufts, headCenter, f, options, mesh);
  return mesh;
}

} // namespace tuft
