// The tube writer (docs/architecture.md, "The sweep", steps 3 and 4): rotation-minimising
// frames along a tuft's samples, then its rings of `sides` vertices, the apex at each end, and
// the triangles between them, written straight into the tuft's range of the output arrays.
// These are the per-vertex loops of the sweep, compiled at -O3 (libtuft/CMakeLists.txt).

#include "sweep_internal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tuft {

namespace detail {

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

} // namespace

RingTables::RingTables(int sides) : cos(sides), sin(sides), u(sides), band(6 * sides) {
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

} // namespace detail

std::vector<Frame> rotationMinimizingFrames(const std::vector<Vec3>& points,
                                            const std::vector<Vec3>& tangents,
                                            const Vec3& firstNormal) {
  std::vector<Frame> frames(points.size());
  if (points.empty()) return frames;
  detail::carryFrames(
      points.size(), [&](std::size_t i) -> const Vec3& { return points[i]; },
      [&](std::size_t i) -> const Vec3& { return tangents[i]; },
      detail::startFrame(tangents[0], firstNormal),
      [&](std::size_t i, const Frame& f) { frames[i] = f; });
  return frames;
}

} // namespace tuft
