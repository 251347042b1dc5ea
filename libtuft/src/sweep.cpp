#include "tuft/sweep.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Any unit vector perpendicular to the unit vector t.
Vec3 anyPerpendicular(const Vec3& t) {
  const Vec3 axis = std::abs(t.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return glm::normalize(axis - glm::dot(axis, t) * t);
}

struct SampleContext {
  const Stroke& stroke;
  ProfileShape profile;
  double maxDiameter, peak, length;
  double cosMaxAngle, diameterTolerance;
  int maxDepth;
  std::vector<StrokeSample>& out;
};

StrokeSample makeSample(const Stroke& stroke, double t) {
  StrokeSample sample;
  sample.t = t;
  sample.point = strokePoint(stroke, t);
  sample.tangent = strokeTangent(stroke, t);
  return sample;
}

// Depth-first bisection of [a, b]; appends the samples after a, up to and including b.
// Arc length is accumulated in s (as a length; normalised by the caller).
void refine(SampleContext& c, const StrokeSample& a, StrokeSample b, int depth) {
  const double mid = 0.5 * (a.t + b.t);
  if (depth < c.maxDepth) {
    const bool bends = glm::dot(a.tangent, b.tangent) < c.cosMaxAngle;
    bool widthChanges = false;
    if (!bends) {
      const double sMid = (a.s + strokeLength(c.stroke, a.t, mid)) / c.length;
      const double dMid = profileDiameter(c.profile, sMid, c.maxDiameter, c.peak);
      const double dA = profileDiameter(c.profile, a.s / c.length, c.maxDiameter, c.peak);
      const double dB = profileDiameter(c.profile, b.s / c.length, c.maxDiameter, c.peak);
      widthChanges = std::abs(dMid - 0.5 * (dA + dB)) > c.diameterTolerance;
    }
    if (bends || widthChanges) {
      StrokeSample m = makeSample(c.stroke, mid);
      m.s = a.s + strokeLength(c.stroke, a.t, mid);
      refine(c, a, m, depth + 1);
      b.s = m.s + strokeLength(c.stroke, mid, b.t);
      refine(c, m, b, depth + 1);
      return;
    }
  }
  b.s = a.s + strokeLength(c.stroke, a.t, b.t);
  c.out.push_back(b);
}

void checkOptions(const SweepOptions& o) {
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

// What sweeping one tuft needs before anything is written: its samples and frames.
struct TuftPlan {
  std::vector<StrokeSample> samples;
  std::vector<Frame> frames;
  std::uint32_t vertexCount = 0, triangleCount = 0;
};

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
  Stroke stroke;
  try {
    stroke = makeStroke(tuft.controlPoints, headCenter, f);
  } catch (const InvalidInput& e) {
    throw InvalidInput(who + ": " + e.what());
  }
  plan.samples = sampleStroke(stroke, tuft.profile, tuft.maxDiameter, tuft.peak, options);

  // The frame starts at the root S_1 (the first point of the second segment), its normal the
  // direction away from H made perpendicular to the tangent there, and is carried by
  // rotation-minimising frames towards the tip and back towards the buried P_0. A
  // cross-section that is not round can then lie against the scalp.
  const std::vector<StrokeSample>& s = plan.samples;
  std::size_t root = 0;
  while (root + 1 < s.size() && s[root].t < stroke.knots[1]) ++root;
  std::vector<Vec3> points(s.size()), tangents(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) points[i] = s[i].point, tangents[i] = s[i].tangent;
  const Vec3 away = tuft.controlPoints.front() - headCenter;
  std::vector<Frame> forward(rotationMinimizingFrames(
      std::vector<Vec3>(points.begin() + root, points.end()),
      std::vector<Vec3>(tangents.begin() + root, tangents.end()), away));
  std::vector<Vec3> backPoints(points.rbegin() + (s.size() - 1 - root), points.rend());
  std::vector<Vec3> backTangents(tangents.rbegin() + (s.size() - 1 - root), tangents.rend());
  for (Vec3& t : backTangents) t = -t;
  const std::vector<Frame> backward =
      rotationMinimizingFrames(backPoints, backTangents, forward.front().normal);
  plan.frames.resize(s.size());
  for (std::size_t i = 0; i < backward.size(); ++i) {
    // Undo the reversal: tangent back to the curve's direction; binormal = tangent x normal.
    Frame fr = backward[i];
    fr.tangent = -fr.tangent;
    fr.binormal = glm::cross(fr.tangent, fr.normal);
    plan.frames[root - i] = fr;
  }
  for (std::size_t i = 0; i < forward.size(); ++i) plan.frames[root + i] = forward[i];

  const auto rings = static_cast<std::uint32_t>(s.size() - 2);
  const auto sides = static_cast<std::uint32_t>(options.sides);
  plan.vertexCount = rings * sides + 2;
  plan.triangleCount = 2 * rings * sides;
}

// Writes one planned tuft at the given offsets of arrays already sized for it.
void writeTuft(const TuftGeometry& tuft, const TuftPlan& plan, const SweepOptions& options,
               const std::vector<double>& cosTable, const std::vector<double>& sinTable,
               std::uint32_t firstVertex, std::uint32_t firstTriangle, HairMesh& out) {
  const std::vector<StrokeSample>& s = plan.samples;
  const std::size_t last = s.size() - 1;
  const int sides = options.sides;
  std::uint32_t v = firstVertex;
  auto put = [&](const Vec3& position, const Vec3& normal, double u, const StrokeSample& sample) {
    out.positions[v] = glm::vec3(position);
    out.normals[v] = glm::vec3(normal);
    out.texCoords[v] = glm::vec2(float(u), float(sample.s));
    out.radius[v] = float(sample.radius);
    out.arcFraction[v] = float(sample.s);
    out.vertexTuft[v] = tuft.id;
    ++v;
  };
  put(s[0].point, -plan.frames[0].tangent, 0.5, s[0]); // root apex
  for (std::size_t k = 1; k < last; ++k) {
    const Frame& fr = plan.frames[k];
    for (int j = 0; j < sides; ++j) {
      const Vec3 radial = cosTable[j] * fr.normal + sinTable[j] * fr.binormal;
      // Outward normal of a tube whose radius changes along it: tilted against the tangent
      // by the slope dr/dl.
      const Vec3 normal = glm::normalize(radial - s[k].radiusSlope * fr.tangent);
      put(s[k].point + s[k].radius * radial, normal, double(j) / sides, s[k]);
    }
  }
  put(s[last].point, plan.frames[last].tangent, 0.5, s[last]); // tip apex

  const auto M = static_cast<std::uint32_t>(sides);
  const auto rings = static_cast<std::uint32_t>(last - 1);
  const std::uint32_t rootApex = firstVertex, tipApex = firstVertex + 1 + rings * M;
  auto ring = [&](std::uint32_t k, std::uint32_t j) { return firstVertex + 1 + k * M + (j % M); };
  std::uint32_t* tri = out.triangles.data() + 3 * std::size_t(firstTriangle);
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    tri[0] = a, tri[1] = b, tri[2] = c;
    tri += 3;
  };
  for (std::uint32_t j = 0; j < M; ++j) emit(rootApex, ring(0, j + 1), ring(0, j));
  for (std::uint32_t k = 0; k + 1 < rings; ++k)
    for (std::uint32_t j = 0; j < M; ++j) {
      emit(ring(k, j), ring(k, j + 1), ring(k + 1, j + 1));
      emit(ring(k, j), ring(k + 1, j + 1), ring(k + 1, j));
    }
  for (std::uint32_t j = 0; j < M; ++j) emit(ring(rings - 1, j), ring(rings - 1, j + 1), tipApex);
  std::fill_n(out.triangleTuft.begin() + firstTriangle, plan.triangleCount, tuft.id);
}

void resizeMesh(HairMesh& out, std::size_t vertices, std::size_t triangles) {
  out.positions.resize(vertices);
  out.normals.resize(vertices);
  out.texCoords.resize(vertices);
  out.radius.resize(vertices);
  out.arcFraction.resize(vertices);
  out.vertexTuft.resize(vertices);
  out.triangles.resize(3 * triangles);
  out.triangleTuft.resize(triangles);
}

void angleTables(int sides, std::vector<double>& c, std::vector<double>& s) {
  c.resize(sides);
  s.resize(sides);
  for (int j = 0; j < sides; ++j) {
    c[j] = std::cos(2.0 * kPi * j / sides);
    s[j] = std::sin(2.0 * kPi * j / sides);
  }
}

// Runs body(begin, end) over [0, count) split into contiguous chunks, one per thread.
template <class Body> void parallelChunks(std::size_t count, int threads, Body body) {
  std::size_t workers = threads > 0 ? std::size_t(threads) : std::thread::hardware_concurrency();
  workers = std::max<std::size_t>(1, std::min(workers, count / 32)); // small jobs stay serial
  if (workers <= 1) {
    body(0, count);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(workers);
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      try {
        body(count * w / workers, count * (w + 1) / workers);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace

std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       double maxDiameter, double peak,
                                       const SweepOptions& options) {
  checkOptions(options);
  const double length = strokeLength(stroke);
  if (!(length > 0.0) || !std::isfinite(length))
    throw InvalidInput("the stroke has no length");
  std::vector<StrokeSample> out;
  out.reserve(stroke.segments.size() * options.minSamplesPerSegment * 4 + 2);
  SampleContext c{stroke,
                  profile,
                  maxDiameter,
                  peak,
                  length,
                  std::cos(options.maxAngleDegrees * kPi / 180.0),
                  options.radiusTolerance * maxDiameter,
                  options.maxDepth,
                  out};
  StrokeSample a = makeSample(stroke, stroke.parameterBegin());
  out.push_back(a);
  for (std::size_t i = 0; i < stroke.segments.size(); ++i) {
    const double t0 = stroke.knots[i], t1 = stroke.knots[i + 1];
    for (int k = 1; k <= options.minSamplesPerSegment; ++k) {
      const double t = k == options.minSamplesPerSegment
                           ? t1
                           : t0 + (t1 - t0) * k / options.minSamplesPerSegment;
      refine(c, out.back(), makeSample(stroke, t), 0);
    }
  }
  // Arc length fractions from the accumulated lengths (exactly 0 and 1 at the ends), then the
  // profile at each.
  const double total = out.back().s;
  const double slopeScale = 0.5 / total; // d(radius)/dl = (dD/ds) / 2 / L
  for (StrokeSample& sample : out) {
    sample.s = sample.s / total;
    sample.radius = 0.5 * profileDiameter(profile, sample.s, maxDiameter, peak);
    sample.radiusSlope = slopeScale * profileSlope(profile, sample.s, maxDiameter, peak);
  }
  out.front().s = 0.0;
  out.back().s = 1.0;
  out.front().radius = out.back().radius = 0.0;
  return out;
}

std::vector<Frame> rotationMinimizingFrames(const std::vector<Vec3>& points,
                                            const std::vector<Vec3>& tangents,
                                            const Vec3& firstNormal) {
  std::vector<Frame> frames(points.size());
  if (points.empty()) return frames;
  Frame f;
  f.tangent = tangents[0];
  Vec3 n = firstNormal - glm::dot(firstNormal, f.tangent) * f.tangent;
  f.normal = glm::length(n) > 1e-9 * (1.0 + glm::length(firstNormal)) ? glm::normalize(n)
                                                                      : anyPerpendicular(f.tangent);
  f.binormal = glm::cross(f.tangent, f.normal);
  frames[0] = f;
  // Double reflection (Wang, Juttler, Zheng, Liu 2008): reflect the frame in the bisecting
  // plane of the chord, then in the plane that takes the reflected tangent onto the next one.
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Frame& a = frames[i];
    const Vec3 v1 = points[i + 1] - points[i];
    const double c1 = glm::dot(v1, v1);
    Vec3 r = a.normal, t = a.tangent;
    if (c1 > 0.0) {
      r = r - (2.0 / c1) * glm::dot(v1, r) * v1;
      t = t - (2.0 / c1) * glm::dot(v1, t) * v1;
    }
    const Vec3 v2 = tangents[i + 1] - t;
    const double c2 = glm::dot(v2, v2);
    if (c2 > 0.0) r = r - (2.0 / c2) * glm::dot(v2, r) * v2;
    Frame b;
    b.tangent = tangents[i + 1];
    // Re-orthonormalise against rounding drift over long curves.
    b.normal = glm::normalize(r - glm::dot(r, b.tangent) * b.tangent);
    b.binormal = glm::cross(b.tangent, b.normal);
    frames[i + 1] = b;
  }
  return frames;
}

void sweepTuft(const TuftGeometry& tuft, const Vec3& headCenter, double f,
               const SweepOptions& options, HairMesh& out) {
  checkOptions(options);
  TuftPlan plan;
  planTuft(tuft, headCenter, f, options, plan);
  std::vector<double> cosTable, sinTable;
  angleTables(options.sides, cosTable, sinTable);
  const auto firstVertex = static_cast<std::uint32_t>(out.vertexCount());
  const auto firstTriangle = static_cast<std::uint32_t>(out.triangleCount());
  resizeMesh(out, out.vertexCount() + plan.vertexCount, out.triangleCount() + plan.triangleCount);
  writeTuft(tuft, plan, options, cosTable, sinTable, firstVertex, firstTriangle, out);
  out.tufts.push_back({tuft.id, firstVertex, plan.vertexCount, firstTriangle, plan.triangleCount,
                       tuft.color});
}

void sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                    const SweepOptions& options, HairMesh& out) {
  checkOptions(options);
  out.clear();
  std::vector<TuftPlan> plans(tufts.size());
  parallelChunks(tufts.size(), options.threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) planTuft(tufts[i], headCenter, f, options, plans[i]);
  });
  std::size_t vertices = 0, triangles = 0;
  out.tufts.resize(tufts.size());
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    out.tufts[i] = {tufts[i].id,         std::uint32_t(vertices), plans[i].vertexCount,
                    std::uint32_t(triangles), plans[i].triangleCount, tufts[i].color};
    vertices += plans[i].vertexCount;
    triangles += plans[i].triangleCount;
  }
  if (vertices > 0xffffffffu / 2 || 3 * triangles > 0xffffffffu)
    throw InvalidInput("the hairstyle is too large for 32-bit indices");
  resizeMesh(out, vertices, triangles);
  std::vector<double> cosTable, sinTable;
  angleTables(options.sides, cosTable, sinTable);
  parallelChunks(tufts.size(), options.threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      writeTuft(tufts[i], plans[i], options, cosTable, sinTable, out.tufts[i].firstVertex,
                out.tufts[i].firstTriangle, out);
  });
}

HairMesh sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                        const SweepOptions& options) {
  HairMesh mesh;
  sweepHairstyle(tufts, headCenter, f, options, mesh);
  return mesh;
}

} // namespace tuft
