#include "tuft/incremental.h"

#include "tuft/error.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tuft {

namespace {

// Checks that the tuft ranges tile the arrays in order, which the moves below rely on.
void checkRanges(const HairMesh& mesh) {
  std::size_t vertex = 0, triangle = 0;
  for (std::size_t i = 0; i < mesh.tufts.size(); ++i) {
    const TuftRange& r = mesh.tufts[i];
    if (r.firstVertex != vertex || r.firstTriangle != triangle)
      throw InvalidInput("resweepTuft: tufts[" + std::to_string(i) + "] (id " +
                         std::to_string(r.tuftId) +
                         ") does not start where the tuft before it ends");
    vertex += r.vertexCount;
    triangle += r.triangleCount;
  }
  if (vertex != mesh.vertexCount() || triangle != mesh.triangleCount() ||
      mesh.triangleTuft.size() != mesh.triangleCount() ||
      mesh.vertexTuft.size() != mesh.vertexCount())
    throw InvalidInput("resweepTuft: the tuft ranges cover " + std::to_string(vertex) +
                       " vertices and " + std::to_string(triangle) + " triangles of a mesh of " +
                       std::to_string(mesh.vertexCount()) + " and " +
                       std::to_string(mesh.triangleCount()));
}

// dst[i] = src[i] + shift for i < n, where the two ranges may overlap (a tail of one array
// moving by a few elements): from the end when dst lies after src, from the start
// otherwise, so that every element is read before it is overwritten. One pass instead of a
// memmove followed by a second pass that adds the shift (both are bound by the memory
// bandwidth over half of the hairstyle's triangles); four at a time where SSE2 is there (the
// compiler's default optimisation level leaves the loop scalar).
void moveAdding(const std::uint32_t* src, std::uint32_t* dst, std::size_t n, std::uint32_t shift) {
  if (dst > src) {
    std::size_t i = n;
#if defined(__SSE2__)
    const __m128i add = _mm_set1_epi32(static_cast<int>(shift));
    for (; i >= 4; i -= 4) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i - 4));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i - 4), _mm_add_epi32(v, add));
    }
#endif
    while (i > 0) {
      --i;
      dst[i] = src[i] + shift;
    }
  } else {
    std::size_t i = 0;
#if defined(__SSE2__)
    const __m128i add = _mm_set1_epi32(static_cast<int>(shift));
    for (; i + 4 <= n; i += 4) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_add_epi32(v, add));
    }
#endif
    for (; i < n; ++i) dst[i] = src[i] + shift;
  }
}

// Moves the n elements at src to dst (the ranges may overlap), adding `shift` to each where
// T is a vertex index.
template <class T> void moveTail(const T* src, T* dst, std::size_t n, T shift) {
  if constexpr (std::is_same_v<T, std::uint32_t>) {
    if (shift != 0) {
      moveAdding(src, dst, n, shift);
      return;
    }
  }
  (void)shift;
  if (n > 0 && dst != src)
    std::memmove(static_cast<void*>(dst), static_cast<const void*>(src), n * sizeof(T));
}

// Replaces v[first, first + oldCount) by source[0, newCount): the tail after the old range
// moves once, straight to its new place (adding `shift` to each element on the way, for the
// triangles' vertex indices), and the new elements are copied in. The vector grows or
// shrinks at its end by the difference only, so nothing is value-initialised but the few
// elements at the end that the moved tail then covers.
template <class T>
void replaceRange(MeshArray<T>& v, std::size_t first, std::size_t oldCount,
                  const MeshArray<T>& source, T shift = T{}) {
  static_assert(std::is_trivially_copyable_v<T>, "the tail is moved with memmove");
  const std::size_t newCount = source.size();
  const std::size_t tailBegin = first + oldCount;
  const std::size_t tail = v.size() - tailBegin;
  if (newCount > oldCount) {
    const std::size_t grow = newCount - oldCount;
    // Growing past the capacity: an eighth more room than needed, so that the next edits that
    // add vertices fit, instead of the vector's doubling (a hairstyle's arrays are large).
    if (v.size() + grow > v.capacity()) v.reserve(v.size() + grow + v.size() / 8);
    v.resize(v.size() + grow);
    moveTail(v.data() + tailBegin, v.data() + tailBegin + grow, tail, shift);
  } else if (newCount < oldCount) {
    const std::size_t shrink = oldCount - newCount;
    moveTail(v.data() + tailBegin, v.data() + tailBegin - shrink, tail, shift);
    v.resize(v.size() - shrink);
  } else {
    moveTail(v.data() + tailBegin, v.data() + tailBegin, tail, shift);
  }
  std::copy(source.begin(), source.end(), v.begin() + std::ptrdiff_t(first));
}

} // namespace

ResweepChange resweepTuft(const TuftGeometry& tuft, std::size_t index, const Vec3& headCenter,
                          double f, const SweepOptions& options, HairMesh& mesh,
                          HairMesh& scratch) {
  if (index >= mesh.tufts.size())
    throw InvalidInput("resweepTuft: tuft index " + std::to_string(index) +
                       " is outside a mesh of " + std::to_string(mesh.tufts.size()) + " tufts");
  checkRanges(mesh);
  // Sweep first: a tuft that cannot be swept throws before the mesh is touched.
  scratch.clear();
  sweepTuft(tuft, headCenter, f, options, scratch);

  TuftRange& range = mesh.tufts[index];
  const auto vertices = static_cast<std::uint32_t>(scratch.vertexCount());
  const auto triangles = static_cast<std::uint32_t>(scratch.triangleCount());
  const bool inPlace = vertices == range.vertexCount && triangles == range.triangleCount;
  if (inPlace) {
    // The tuft's own ranges, written the way every merge writes a tuft.
    writeTuftRange(mesh, index, scratch, tuft.id, tuft.color);
  } else {
    const std::uint32_t firstVertex = range.firstVertex, firstTriangle = range.firstTriangle;
    const std::size_t totalVertices = mesh.vertexCount() - range.vertexCount + vertices;
    const std::size_t totalTriangles = mesh.triangleCount() - range.triangleCount + triangles;
    if (totalVertices > 0xffffffffu / 2 || 3 * totalTriangles > 0xffffffffu)
      throw InvalidInput("resweepTuft: the hairstyle would be too large for 32-bit indices");
    // The new tuft's triangles index its own vertices from 0.
    for (std::uint32_t& v : scratch.triangles) v += firstVertex;
    replaceRange(mesh.positions, firstVertex, range.vertexCount, scratch.positions);
    replaceRange(mesh.normals, firstVertex, range.vertexCount, scratch.normals);
    replaceRange(mesh.texCoords, firstVertex, range.vertexCount, scratch.texCoords);
    replaceRange(mesh.radius, firstVertex, range.vertexCount, scratch.radius);
    replaceRange(mesh.arcFraction, firstVertex, range.vertexCount, scratch.arcFraction);
    replaceRange(mesh.vertexTuft, firstVertex, range.vertexCount, scratch.vertexTuft);
    // The later tufts moved by the difference in vertices (unsigned arithmetic wraps, so
    // adding the difference works for a tuft that shrank as well); their triangles' indices
    // are shifted as they move.
    const std::uint32_t vertexShift = vertices - range.vertexCount;
    const std::uint32_t triangleShift = triangles - range.triangleCount;
    replaceRange(mesh.triangles, 3 * std::size_t(firstTriangle),
                 3 * std::size_t(range.triangleCount), scratch.triangles, vertexShift);
    replaceRange(mesh.triangleTuft, firstTriangle, range.triangleCount, scratch.triangleTuft);
    for (std::size_t i = index + 1; i < mesh.tufts.size(); ++i) {
      mesh.tufts[i].firstVertex += vertexShift;
      mesh.tufts[i].firstTriangle += triangleShift;
    }
    range = scratch.tufts.front();
    range.firstVertex = firstVertex;
    range.firstTriangle = firstTriangle;
  }
  return inPlace ? ResweepChange::InPlace : ResweepChange::Resized;
}

} // namespace tuft
