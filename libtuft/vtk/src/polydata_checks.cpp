//! \file polydata_checks.cpp
//! What the conversions of polydata.h check of a hair mesh before they touch VTK
//! (validateHairMesh and the range checks of updateHairPolyDataRanges).

#include "polydata_checks.h"

#include "tuft/error.h"
#include "tuft/vtk/polydata.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tuft::vtk {

namespace detail {

void requireSize(std::size_t actual, std::size_t expected, const char* what,
                 const std::string& source) {
  if (actual != expected) {
    throw InvalidInput(source + ": " + what + " has " + std::to_string(actual) +
                       " entries, expected " + std::to_string(expected));
  }
}

// Whether any of the n floats is an infinity or a NaN (all exponent bits set), four at a
// time where SSE2 is there; no early exit, so that the loop stays a plain pass over memory.
bool anyNotFinite(const float* v, std::size_t n) {
  constexpr std::uint32_t kExponent = 0x7f800000u;
  std::size_t i = 0;
  std::uint32_t found = 0;
#if defined(__SSE2__)
  const __m128i exponent = _mm_set1_epi32(static_cast<int>(kExponent));
  __m128i any = _mm_setzero_si128();
  for (; i + 4 <= n; i += 4) {
    const __m128i bits = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i));
    any = _mm_or_si128(any, _mm_cmpeq_epi32(_mm_and_si128(bits, exponent), exponent));
  }
  found = static_cast<std::uint32_t>(_mm_movemask_epi8(any));
#endif
  for (; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, v + i, sizeof bits);
    found |= (bits & kExponent) == kExponent;
  }
  return found != 0;
}

// Whether any of the n indices is limit or more (limit < 2^31, checked before), four at a
// time where SSE2 is there (which compares signed only: both sides are offset by 2^31).
bool anyAtLeast(const std::uint32_t* v, std::size_t n, std::size_t limit) {
  if (n == 0) return false;
  if (limit == 0) return true;
  const auto last = static_cast<std::uint32_t>(limit - 1);
  std::size_t i = 0;
  std::uint32_t found = 0;
#if defined(__SSE2__)
  const __m128i flip = _mm_set1_epi32(static_cast<int>(0x80000000u));
  const __m128i bound = _mm_xor_si128(_mm_set1_epi32(static_cast<int>(last)), flip);
  __m128i any = _mm_setzero_si128();
  for (; i + 4 <= n; i += 4) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i));
    any = _mm_or_si128(any, _mm_cmpgt_epi32(_mm_xor_si128(x, flip), bound));
  }
  found = static_cast<std::uint32_t>(_mm_movemask_epi8(any));
#endif
  for (; i < n; ++i) found |= v[i] > last;
  return found != 0;
}

void validateTuftRange(const HairMesh& mesh, std::size_t index, const std::string& source) {
  const TuftRange& r = mesh.tufts[index];
  const std::size_t vertices = mesh.vertexCount();
  if (std::size_t(r.firstVertex) + r.vertexCount > vertices ||
      std::size_t(r.firstTriangle) + r.triangleCount > mesh.triangleCount()) {
    throw InvalidInput(source + ": tufts[" + std::to_string(index) + "] (id " +
                       std::to_string(r.tuftId) + ") lies outside the mesh arrays");
  }
  const float* positions = reinterpret_cast<const float*>(mesh.positions.data() + r.firstVertex);
  if (anyNotFinite(positions, 3 * std::size_t(r.vertexCount))) {
    for (std::size_t i = r.firstVertex; i < std::size_t(r.firstVertex) + r.vertexCount; ++i) {
      const glm::vec3& p = mesh.positions[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw InvalidInput(source + ": position " + std::to_string(i) + " is not finite");
      }
    }
  }
  const std::size_t first = 3 * std::size_t(r.firstTriangle),
                    count = 3 * std::size_t(r.triangleCount);
  if (anyAtLeast(mesh.triangles.data() + first, count, vertices)) {
    for (std::size_t i = first; i < first + count; ++i) {
      if (mesh.triangles[i] >= vertices) {
        throw InvalidInput(source + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                           std::to_string(mesh.triangles[i]) + " of " + std::to_string(vertices));
      }
    }
  }
}

// One entry per vertex in every per-vertex array, whole triangles, one tuft id per triangle.
void requireArraySizes(const HairMesh& mesh, const std::string& source) {
  const std::size_t vertices = mesh.positions.size();
  requireSize(mesh.normals.size(), vertices, "normals", source);
  requireSize(mesh.texCoords.size(), vertices, "texCoords", source);
  requireSize(mesh.radius.size(), vertices, "radius", source);
  requireSize(mesh.arcFraction.size(), vertices, "arcFraction", source);
  requireSize(mesh.vertexTuft.size(), vertices, "vertexTuft", source);
  if (mesh.triangles.size() % 3 != 0) {
    throw InvalidInput(source + ": triangles has " + std::to_string(mesh.triangles.size()) +
                       " indices, not a multiple of 3");
  }
  requireSize(mesh.triangleTuft.size(), mesh.triangleCount(), "triangleTuft", source);
}

} // namespace detail

using namespace detail;

void validateHairMesh(const HairMesh& mesh, const std::string& source) {
  const std::size_t vertices = mesh.positions.size();
  requireArraySizes(mesh, source);
  // vtkTypeInt32Array offsets reach 3 * triangles; both must stay below 2^31.
  constexpr std::size_t limit = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (vertices > limit || mesh.triangles.size() > limit) {
    throw InvalidInput(source + ": " + std::to_string(vertices) + " vertices and " +
                       std::to_string(mesh.triangleCount()) +
                       " triangles exceed the 32-bit index range");
  }
  // A quick pass first over the positions and the indices (they are checked on every
  // conversion, so this pass is part of every frame's cost); the first offender is looked for
  // only when there is one.
  if (anyNotFinite(reinterpret_cast<const float*>(mesh.positions.data()), 3 * vertices)) {
    for (std::size_t i = 0; i < vertices; ++i) {
      const glm::vec3& p = mesh.positions[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw InvalidInput(source + ": position " + std::to_string(i) + " is not finite");
      }
    }
  }
  if (anyAtLeast(mesh.triangles.data(), mesh.triangles.size(), vertices)) {
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      if (mesh.triangles[i] >= vertices) {
        throw InvalidInput(source + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                           std::to_string(mesh.triangles[i]) + " of " + std::to_string(vertices));
      }
    }
  }
  for (std::size_t i = 0; i < mesh.tufts.size(); ++i) {
    const TuftRange& r = mesh.tufts[i];
    if (std::size_t(r.firstVertex) + r.vertexCount > vertices ||
        std::size_t(r.firstTriangle) + r.triangleCount > mesh.triangleCount()) {
      throw InvalidInput(source + ": tufts[" + std::to_string(i) + "] (id " +
                         std::to_string(r.tuftId) + ") lies outside the mesh arrays");
    }
  }
}

} // namespace tuft::vtk
