#include "tuft/sweep.h"

#include "bezier.h"
#include "styled_sweep.h"
#include "tuft/error.h"
#include "tuft/memory.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__linux__)
#endif

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Any unit vector perpendicular to the unit vector t.
Vec3 anyPerpendicular(const Vec3& t) {
  const Vec3 axis = std::abs(t.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return glm::normalize(axis - glm::dot(axis, t) * t);
}

// The first frame of a run: `firstNormal` made perpendicular to the unit tangent.
Frame startFrame(const Vec3& tangent, const Vec3& firstNormal) {
  Frame f;
  f.tangent = tangent;
  const Vec3 n = firstNormal - glm::dot(firstNormal, f.tangent) * f.tangent;
  f.normal = glm::length(n) > 1e-9 * (1.0 + glm::length(firstNormal)) ? glm::normalize(n)
                                                                      : anyPerpendicular(f.tangent);
  f.binormal = glm::cross(f.tangent, f.normal);
  return f;
}

// Double reflection (Wang, Juttler, Zheng, Liu 2008): carries `f` from point(0) along
// point(1..count-1) with unit tangents tangent(i), handing every frame to store(i, frame).
// Reflect the frame in the bisecting plane of the chord, then in the plane that takes the
// reflected tangent onto the next one. Accessors instead of arrays, so that the sweep runs it
// forwards and backwards over its samples without copying them.
template <class PointAt, class TangentAt, class Store>
void carryFrames(std::size_t count, const PointAt& point, const TangentAt& tangent, Frame f,
                 const Store& store) {
  if (count == 0) return;
  store(std::size_t(0), f);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const Vec3 v1 = point(i + 1) - point(i);
    const double c1 = glm::dot(v1, v1);
    Vec3 r = f.normal, t = f.tangent;
    if (c1 > 0.0) {
      r = r - (2.0 / c1) * glm::dot(v1, r) * v1;
      t = t - (2.0 / c1) * glm::dot(v1, t) * v1;
    }
    const Vec3 next = tangent(i + 1);
    const Vec3 v2 = next - t;
    const double c2 = glm::dot(v2, v2);
    if (c2 > 0.0) r = r - (2.0 / c2) * glm::dot(v2, r) * v2;
    f.tangent = next;
    // Re-orthonormalise against rounding drift over long curves.
    f.normal = glm::normalize(r - glm::dot(r, f.tangent) * f.tangent);
    f.binormal = glm::cross(f.tangent, f.normal);
    store(i + 1, f);
  }
}

// --- adaptive sampling ----------------------------------------------------------------------

// A sample while the sampler runs: s is the arc length from the start (not yet a fraction),
// and the profile diameter at s is remembered once computed (negative: not yet).
struct Node {
  double t = 0, s = 0, diameter = -1;
  Vec3 point{0.0}, tangent{0.0};
};

// Bisects the starting intervals of one stroke where the tangent turns too much or the
// diameter leaves its linear interpolation. Every interval lies inside one Bezier segment,
// so points, tangents and arc lengths are evaluated on that segment directly, with the
// formulas of strokePoint, strokeTangent and strokeLength (the same values to rounding: the
// local parameter comes from a reciprocal here); and the arc length of every piece is
// integrated once (a piece's end is known from its parent's split).
class Sampler {
public:
  Sampler(const Stroke& stroke, ProfileShape profile, const std::vector<double>& curve,
          double maxDiameter, double peak, double length, const SweepOptions& options,
          std::vector<StrokeSample>& out)
      : stroke_(stroke), profile_(profile), curve_(curve), maxDiameter_(maxDiameter), peak_(peak),
        perLength_(1.0 / length), cosMaxAngle_(std::cos(options.maxAngleDegrees * kPi / 180.0)),
        diameterTolerance_(options.radiusTolerance * maxDiameter), maxDepth_(options.maxDepth),
        maxSamples_(kMaxHairTriangles / (2 * static_cast<std::size_t>(options.sides)) + 2),
        out_(out) {}

  void run(int minSamplesPerSegment) {
    push(knotNode(stroke_.parameterBegin()));
    for (std::size_t i = 0; i < stroke_.segments.size(); ++i) {
      segment_ = &stroke_.segments[i];
      squaredSpeed_ = detail::squaredSpeed(*segment_);
      t0_ = stroke_.knots[i];
      t1_ = stroke_.knots[i + 1];
      span_ = t1_ - t0_;
      perSpan_ = 1.0 / span_;
      for (int k = 1; k <= minSamplesPerSegment; ++k) {
        const double t = k == minSamplesPerSegment ? t1_ : t0_ + span_ * k / minSamplesPerSegment;
        // Interior starting samples lie inside the segment; the one on the knot is evaluated
        // the way strokeTangent does there (on the next segment).
        Node a = last_; // push() moves last_ on while a is in use
        Node b = k == minSamplesPerSegment ? knotNode(t) : node(t);
        refine(a, b, 0);
      }
    }
  }

private:
  // Products with reciprocals: these sit on the chain of dependent steps the sampler is.
  double u(double t) const { return (t - t0_) * perSpan_; }

  // Arc length between ta <= tb of the current segment (strokeLength's value, to rounding).
  double length(double ta, double tb) const {
    return detail::segmentLength(squaredSpeed_, u(ta), u(tb));
  }

  Node segmentNode(double t) const {
    Node n;
    n.t = t;
    const double local = u(t);
    n.point = detail::bezierPoint(*segment_, local);
    n.tangent = glm::normalize(detail::bezierDerivative(*segment_, local)); // span_ > 0
    return n;
  }

  // A sample inside the current segment, or on its end knot.
  Node node(double t) const { return t < t1_ ? segmentNode(t) : knotNode(t); }

  Node knotNode(double t) const {
    Node n;
    n.t = t;
    n.point = strokePoint(stroke_, t);
    n.tangent = strokeTangent(stroke_, t);
    return n;
  }

  // The profile at arc fraction x; the curve's branch is the only addition to the paper's.
  double diameterAt(double x) const {
    return profile_ == ProfileShape::Curve ? curveDiameter(curve_, x, maxDiameter_)
                                           : profileDiameter(profile_, x, maxDiameter_, peak_);
  }

  double diameter(Node& n) const {
    if (n.diameter < 0.0) n.diameter = diameterAt(n.s * perLength_);
    return n.diameter;
  }

  void push(const Node& n) {
    // The sampling settings allow up to 2^12 pieces per starting interval: bounded here so
    // that the samples, and the mesh made of them, stay within kMaxHairTriangles.
    if (out_.size() >= maxSamples_)
      throw LimitExceeded("the sampling settings (settings.sides, settings.sampling) would make "
                          "more than " +
                          std::to_string(kMaxHairTriangles) + " triangles, at most " +
                          std::to_string(kMaxHairTriangles) + " are allowed");
    last_ = n;
    StrokeSample sample;
    sample.t = n.t;
    sample.s = n.s;
    sample.point = n.point;
    sample.tangent = n.tangent;
    out_.push_back(sample);
  }

  // Depth-first bisection of [a, b]; appends the samples after a, up to and including b.
  // A starting sample b (depth 0) gets its arc length here, as the lengths of the two halves
  // (which a split needs anyway); below, its parent's split set it.
  void refine(Node& a, Node b, int depth) {
    const double mid = 0.5 * (a.t + b.t);
    double toMid = -1.0, fromMid = -1.0; // the lengths of the two halves, once known
    if (depth == 0) {
      toMid = length(a.t, mid);
      fromMid = length(mid, b.t);
      b.s = a.s + (toMid + fromMid);
      b.diameter = -1.0;
    }
    if (depth < maxDepth_) {
      const bool bends = glm::dot(a.tangent, b.tangent) < cosMaxAngle_;
      if (toMid < 0.0) toMid = length(a.t, mid);
      double midDiameter = -1.0;
      bool widthChanges = false;
      if (!bends) {
        midDiameter = diameterAt((a.s + toMid) * perLength_);
        widthChanges =
            std::abs(midDiameter - 0.5 * (diameter(a) + diameter(b))) > diameterTolerance_;
      }
      if (bends || widthChanges) {
        Node m = node(mid);
        m.s = a.s + toMid;
        m.diameter = midDiameter;
        refine(a, m, depth + 1);
        b.s = m.s + (fromMid < 0.0 ? length(mid, b.t) : fromMid);
        b.diameter = -1.0;
        refine(m, b, depth + 1);
        return;
      }
    }
    push(b);
  }

  const Stroke& stroke_;
  ProfileShape profile_;
  const std::vector<double>& curve_;
  double maxDiameter_, peak_, perLength_, cosMaxAngle_, diameterTolerance_;
  int maxDepth_;
  std::size_t maxSamples_;
  std::vector<StrokeSample>& out_;
  const std::array<Vec3, 4>* segment_ = nullptr;
  std::array<double, 5> squaredSpeed_{};
  double t0_ = 0, t1_ = 0, span_ = 1, perSpan_ = 1;
  Node last_;
};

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

// sampleStroke without the option check, into `out` (emptied first).
void sampleInto(const Stroke& stroke, ProfileShape profile, const std::vector<double>& curve,
                double maxDiameter, double peak, const SweepOptions& options,
                std::vector<StrokeSample>& out) {
  const double length = strokeLength(stroke);
  if (!(length > 0.0) || !std::isfinite(length)) throw InvalidInput("the stroke has no length");
  out.clear();
  out.reserve(stroke.segments.size() * options.minSamplesPerSegment * 4 + 2);
  Sampler(stroke, profile, curve, maxDiameter, peak, length, options, out)
      .run(options.minSamplesPerSegment);
  // Arc length fractions from the accumulated lengths (exactly 0 and 1 at the ends), then the
  // profile at each.
  const double total = out.back().s;
  const double slopeScale = 0.5 / total; // d(radius)/dl = (dD/ds) / 2 / L
  const double perTotal = 1.0 / total;
  for (StrokeSample& sample : out) {
    sample.s = sample.s * perTotal;
    const ProfileValue value = profileValue(profile, curve, sample.s, maxDiameter, peak);
    sample.radius = 0.5 * value.diameter;
    sample.radiusSlope = slopeScale * value.slope;
  }
  out.front().s = 0.0;
  out.back().s = 1.0;
  out.front().radius = out.back().radius = 0.0;
}

// --- one tuft ------------------------------------------------------------------------------

// What sweeping one tuft needs before anything is written: its samples. The frames are
// computed from them while the tuft is written, into a buffer each thread reuses, so that a
// hairstyle's frames never sit in memory all at once.
struct TuftPlan {
  std::vector<StrokeSample> samples;
  std::size_t root = 0;      //!< the first sample at or after S_1
  Vec3 away{0.0};            //!< S_1 - H
  detail::StyledPlan styled; //!< cross-section, twist and curl; inactive for a plain tuft
  std::uint32_t vertexCount = 0, triangleCount = 0;
};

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
    sampleInto(stroke, tuft.profile, tuft.profileCurve, tuft.maxDiameter, tuft.peak, options,
               plan.samples);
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

// The frame starts at the root S_1 (the first point of the second segment), its normal the
// direction away from H made perpendicular to the tangent there, and is carried by
// rotation-minimising frames towards the tip and back towards the buried P_0. A
// cross-section that is not round can then lie against the scalp.
void planFrames(const TuftPlan& plan, std::vector<Frame>& frames) {
  const std::vector<StrokeSample>& s = plan.samples;
  const std::size_t root = plan.root;
  frames.resize(s.size());
  carryFrames(
      s.size() - root, [&](std::size_t i) -> const Vec3& { return s[root + i].point; },
      [&](std::size_t i) -> const Vec3& { return s[root + i].tangent; },
      startFrame(s[root].tangent, plan.away),
      [&](std::size_t i, const Frame& fr) { frames[root + i] = fr; });
  // Backwards with reversed tangents; each frame is turned back to the curve's direction
  // (binormal = tangent x normal) as it is stored. The root's own frame stays the forward one.
  carryFrames(
      root + 1, [&](std::size_t i) -> const Vec3& { return s[root - i].point; },
      [&](std::size_t i) { return -s[root - i].tangent; },
      startFrame(-s[root].tangent, frames[root].normal),
      [&](std::size_t i, const Frame& fr) {
        if (i == 0) return;
        Frame& out = frames[root - i];
        out.tangent = -fr.tangent;
        out.normal = fr.normal;
        out.binormal = glm::cross(out.tangent, out.normal);
      });
}

// Per ring vertex j: the direction cos/sin of its angle and its texture coordinate u; and
// the vertex indices of the band of 2M triangles between ring 0 and ring 1, relative to
// ring 0's first vertex (band k is the same plus k M).
struct RingTables {
  std::vector<float> cos, sin; // single precision: the ring is computed in the output's floats
  std::vector<float> u;
  std::vector<std::uint32_t> band;
  explicit RingTables(int sides) : cos(sides), sin(sides), u(sides), band(6 * sides) {
    const auto M = static_cast<std::uint32_t>(sides);
    for (std::uint32_t j = 0; j < M; ++j) {
      cos[j] = float(std::cos(2.0 * kPi * j / sides));
      sin[j] = float(std::sin(2.0 * kPi * j / sides));
      u[j] = float(double(j) / sides);
      const std::uint32_t j1 = j + 1 == M ? 0 : j + 1;
      const std::uint32_t quad[6] = {j, j1, M + j1, j, M + j1, M + j};
      std::copy(quad, quad + 6, band.begin() + 6 * j);
    }
  }
};

// out[i] = pattern[i] + offset for i < n, four at a time where SSE2 is there (the compiler's
// default optimisation level leaves this loop scalar, and it writes a third of the mesh).
void addOffset(std::uint32_t* out, const std::uint32_t* pattern, std::size_t n,
               std::uint32_t offset) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i add = _mm_set1_epi32(static_cast<int>(offset));
  for (; i + 4 <= n; i += 4)
    _mm_storeu_si128(
        reinterpret_cast<__m128i*>(out + i),
        _mm_add_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(pattern + i)), add));
#endif
  for (; i < n; ++i) out[i] = pattern[i] + offset;
}

// out[i] = value for i < n, four at a time where SSE2 is there.
void fillInt32(std::int32_t* out, std::size_t n, std::int32_t value) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi32(value);
  for (; i + 4 <= n; i += 4) _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), v);
#endif
  for (; i < n; ++i) out[i] = value;
}

// One ring of a plain (round) tuft in single precision: vertex j at
// centre + cos_j radialN + sin_j radialB, its normal cos_j normalN + sin_j normalB - tilt.
struct PlainRing {
  glm::vec3 centre, radialN, radialB, normalN, normalB, tilt;
  float v, r; // arc fraction (texture v) and radius of the ring
};

// Writes one plain ring's `sides` vertices.
void writePlainRing(const PlainRing& ring, const RingTables& tables, glm::vec3* position,
                    glm::vec3* normal, glm::vec2* texCoord, float* radius, float* arcFraction) {
  const std::size_t sides = tables.cos.size();
  const float* cosine = tables.cos.data();
  const float* sine = tables.sin.data();
  const float* u = tables.u.data();
  for (std::size_t j = 0; j < sides; ++j) {
    position[j] = ring.centre + (cosine[j] * ring.radialN + sine[j] * ring.radialB);
    normal[j] = cosine[j] * ring.normalN + sine[j] * ring.normalB - ring.tilt;
    texCoord[j] = glm::vec2(u[j], ring.v);
    radius[j] = ring.r;
    arcFraction[j] = ring.v;
  }
}

// Where one tuft's vertices and triangles are written: its part of every output array.
struct TuftArrays {
  glm::vec3* positions;
  glm::vec3* normals;
  glm::vec2* texCoords;
  float* radius;
  float* arcFraction;
  std::int32_t* vertexTuft;
  std::uint32_t* triangles; // three per triangle
  std::int32_t* triangleTuft;
};

TuftArrays arraysAt(HairMesh& m, std::uint32_t firstVertex, std::uint32_t firstTriangle) {
  return {m.positions.data() + firstVertex,
          m.normals.data() + firstVertex,
          m.texCoords.data() + firstVertex,
          m.radius.data() + firstVertex,
          m.arcFraction.data() + firstVertex,
          m.vertexTuft.data() + firstVertex,
          m.triangles.data() + 3 * std::size_t(firstTriangle),
          m.triangleTuft.data() + firstTriangle};
}

// Writes one planned tuft into `out`; its vertex indices count from firstVertex. `frames`
// is scratch space.
void writeTuft(const TuftGeometry& tuft, const TuftPlan& plan, const RingTables& tables,
               std::uint32_t firstVertex, const TuftArrays& out, std::vector<Frame>& frames) {
  planFrames(plan, frames);
  const std::vector<StrokeSample>& s = plan.samples;
  const std::size_t last = s.size() - 1;
  const auto sides = static_cast<std::uint32_t>(tables.cos.size());
  glm::vec3* position = out.positions;
  glm::vec3* normal = out.normals;
  glm::vec2* texCoord = out.texCoords;
  float* radius = out.radius;
  float* arcFraction = out.arcFraction;

  auto apex = [&](const StrokeSample& sample, const Vec3& direction) {
    *position++ = glm::vec3(sample.point);
    *normal++ = glm::vec3(direction);
    *texCoord++ = glm::vec2(0.5f, float(sample.s));
    *radius++ = float(sample.radius);
    *arcFraction++ = float(sample.s);
  };
  apex(s[0], -frames[0].tangent);
  for (std::size_t k = 1; k < last; ++k) {
    const Frame& fr = frames[k];
    const StrokeSample& sample = s[k];
    const float v = float(sample.s), r = float(sample.radius);
    if (plan.styled.active) {
      detail::writeStyledRing(plan.styled, k, sample, fr, position, normal);
      for (std::uint32_t j = 0; j < sides; ++j) {
        texCoord[j] = glm::vec2(tables.u[j], v);
        radius[j] = r;
        arcFraction[j] = v;
      }
      position += sides, normal += sides, texCoord += sides, radius += sides, arcFraction += sides;
      continue;
    }
    // Outward normal of a tube whose radius changes along it: the radial direction tilted
    // against the tangent by the slope dr/dl. The radial direction is a unit vector
    // perpendicular to the tangent, so every normal of the ring has the same length
    // sqrt(1 + slope^2): one square root per ring.
    // The ring's vectors are scaled in double precision once; each vertex is then two
    // single-precision combinations of them (the output is single precision anyway: this
    // adds about one float rounding to each coordinate).
    const double unit = 1.0 / std::sqrt(1.0 + sample.radiusSlope * sample.radiusSlope);
    const PlainRing ring{glm::vec3(sample.point),
                         glm::vec3(sample.radius * fr.normal),
                         glm::vec3(sample.radius * fr.binormal),
                         glm::vec3(unit * fr.normal),
                         glm::vec3(unit * fr.binormal),
                         glm::vec3(unit * sample.radiusSlope * fr.tangent),
                         v,
                         r};
    writePlainRing(ring, tables, position, normal, texCoord, radius, arcFraction);
    position += sides, normal += sides, texCoord += sides, radius += sides, arcFraction += sides;
  }
  apex(s[last], frames[last].tangent);
  fillInt32(out.vertexTuft, plan.vertexCount, tuft.id);

  // Rings k = 0..rings-1 start at firstVertex + 1 + k M; the index after j wraps to 0.
  const std::uint32_t M = sides;
  const auto rings = static_cast<std::uint32_t>(last - 1);
  const std::uint32_t rootApex = firstVertex, tipApex = firstVertex + 1 + rings * M;
  const std::uint32_t firstRing = firstVertex + 1, lastRing = firstRing + (rings - 1) * M;
  std::uint32_t* tri = out.triangles;
  for (std::uint32_t j = 0; j < M; ++j, tri += 3) {
    tri[0] = rootApex;
    tri[1] = firstRing + (j + 1 == M ? 0 : j + 1);
    tri[2] = firstRing + j;
  }
  const std::uint32_t* band = tables.band.data();
  for (std::uint32_t k = 0; k + 1 < rings; ++k, tri += 6 * M) {
    const std::uint32_t here = firstRing + k * M;
    addOffset(tri, band, 6 * M, here);
  }
  for (std::uint32_t j = 0; j < M; ++j, tri += 3) {
    tri[0] = lastRing + j;
    tri[1] = lastRing + (j + 1 == M ? 0 : j + 1);
    tri[2] = tipApex;
  }
  fillInt32(out.triangleTuft, plan.triangleCount, tuft.id);
}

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
  std::vector<StrokeSample> out;
  sampleInto(stroke, profile, {}, maxDiameter, peak, options, out);
  return out;
}

std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       const std::vector<double>& curve, double maxDiameter,
                                       double peak, const SweepOptions& options) {
  checkOptions(options);
  std::vector<StrokeSample> out;
  sampleInto(stroke, profile, curve, maxDiameter, peak, options, out);
  return out;
}

std::vector<Frame> rotationMinimizingFrames(const std::vector<Vec3>& points,
                                            const std::vector<Vec3>& tangents,
                                            const Vec3& firstNormal) {
  std::vector<Frame> frames(points.size());
  if (points.empty()) return frames;
  carryFrames(
      points.size(), [&](std::size_t i) -> const Vec3& { return points[i]; },
      [&](std::size_t i) -> const Vec3& { return tangents[i]; },
      startFrame(tangents[0], firstNormal), [&](std::size_t i, const Frame& f) { frames[i] = f; });
  return frames;
}

void sweepTuft(const TuftGeometry& tuft, const Vec3& headCenter, double f,
               const SweepOptions& options, HairMesh& out) {
  checkOptions(options);
  TuftPlan plan;
  planTuft(tuft, headCenter, f, options, plan);
  const auto firstVertex = static_cast<std::uint32_t>(out.vertexCount());
  const auto firstTriangle = static_cast<std::uint32_t>(out.triangleCount());
  const std::size_t vertices = out.vertexCount() + plan.vertexCount;
  const std::size_t triangles = out.triangleCount() + plan.triangleCount;
  out.positions.resize(vertices);
  out.normals.resize(vertices);
  out.texCoords.resize(vertices);
  out.radius.resize(vertices);
  out.arcFraction.resize(vertices);
  out.vertexTuft.resize(vertices);
  out.triangles.resize(3 * triangles);
  out.triangleTuft.resize(triangles);
  std::vector<Frame> frames;
  writeTuft(tuft, plan, RingTables(options.sides), firstVertex,
            arraysAt(out, firstVertex, firstTriangle), frames);
  out.tufts.push_back(
      {tuft.id, firstVertex, plan.vertexCount, firstTriangle, plan.triangleCount, tuft.color});
}

double sweptCurlAmplitude(const TuftGeometry& tuft, const Vec3& headCenter, double f,
                          const SweepOptions& options) {
  checkOptions(options);
  TuftPlan plan;
  planTuft(tuft, headCenter, f, options, plan);
  return plan.styled.curlAmplitude / tuft.maxDiameter;
}

void sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                    const SweepOptions& options, HairMesh& out) {
  checkOptions(options);
  // `out` is not cleared before the work: every element is overwritten, so arrays that keep
  // their size are not written twice. On an error it is left empty, as if it had been.
  std::vector<TuftPlan> plans(tufts.size());
  try {
    parallelChunks(tufts.size(), options.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        planTuft(tufts[i], headCenter, f, options, plans[i]);
    });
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
  parallelChunks(tufts.size(), options.threads, [&](std::size_t begin, std::size_t end) {
    if (fresh) touchPages(out, begin, end);
    std::vector<Frame> frames;
    for (std::size_t i = begin; i < end; ++i) {
      const TuftRange& range = out.tufts[i];
      writeTuft(tufts[i], plans[i], tables, range.firstVertex,
                arraysAt(out, range.firstVertex, range.firstTriangle), frames);
    }
  });
}

HairMesh sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                        const SweepOptions& options) {
  HairMesh mesh;
  sweepHairstyle(tufts, headCenter, f, options, mesh);
  return mesh;
}

} // namespace tuft
