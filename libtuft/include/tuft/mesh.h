#pragma once
//! \file mesh.h
//! The swept hair: every tuft of a hairstyle in one set of flat arrays, ready to be handed to
//! VTK or a file writer without conversion. Compact on purpose: float positions and normals,
//! 32-bit indices.

#include "tuft/types.h"

#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace tuft {

//! std::allocator, except that a value-less construct() default-initialises: resize() of a
//! vector of floats, ints or GLM vectors then leaves the new elements as the memory had them
//! instead of writing zeros first. The sweep overwrites every element it sizes, so zeroing a
//! fresh mesh would only add a pass over its bytes (about 3 ms per million vertices).
template <class T> struct NoInitAllocator : std::allocator<T> {
  template <class U> struct rebind { using other = NoInitAllocator<U>; };
  NoInitAllocator() = default;
  template <class U> NoInitAllocator(const NoInitAllocator<U>&) noexcept {}
  template <class U> void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args> void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

//! The arrays of a HairMesh: a std::vector whose resize() does not zero what it adds
//! (assign(), insert() and the value-taking resize() still write their values).
template <class T> using MeshArray = std::vector<T, NoInitAllocator<T>>;

//! Where one tuft's vertices and triangles lie in a HairMesh.
struct TuftRange {
  std::int32_t tuftId = 0;         //!< the tuft's id in the project
  std::uint32_t firstVertex = 0;   //!< index of its first vertex
  std::uint32_t vertexCount = 0;   //!< number of its vertices
  std::uint32_t firstTriangle = 0; //!< index of its first triangle
  std::uint32_t triangleCount = 0; //!< number of its triangles
  Color color;                     //!< the tuft's colour
};

//! Triangle meshes of many tufts, one vertex layout for all. Each tuft is a closed,
//! 2-manifold, outward-oriented triangle mesh: rings of `sides` vertices between a root apex
//! (its first vertex) and a tip apex (its last vertex).
struct HairMesh {
  MeshArray<glm::vec3> positions;       //!< vertex positions
  MeshArray<glm::vec3> normals;         //!< unit outward normals
  MeshArray<glm::vec2> texCoords;       //!< u around the tuft in [0,1), v from root (0) to tip (1)
  MeshArray<float> radius;              //!< tube radius at the vertex's ring
  MeshArray<float> arcFraction;         //!< arc-length fraction s of the vertex's ring
  MeshArray<std::int32_t> vertexTuft;   //!< tuft id per vertex
  MeshArray<std::uint32_t> triangles;   //!< three vertex indices per triangle
  MeshArray<std::int32_t> triangleTuft; //!< tuft id per triangle
  std::vector<TuftRange> tufts;         //!< one entry per tuft, in order

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size() / 3; }
  //! Bytes held by the arrays above (their sizes, not capacities).
  std::size_t byteSize() const;
  //! Bounds of all positions.
  Bounds bounds() const;
  //! Empties every array, keeping the allocations for reuse.
  void clear();
  //! Every per-vertex array to `vertices` entries and the triangle arrays to `triangleCount`
  //! triangles (new entries are not zeroed, see MeshArray); the tuft ranges are left as they are.
  void resize(std::size_t vertices, std::size_t triangleCount);
};

//! Writes `piece`, the mesh of one tuft whose triangles index its own vertices from 0 (what
//! sweepTuft makes in an empty mesh), over tuft `index` of `mesh`: its ranges of the vertex
//! arrays and of the triangles (indices shifted to the range's first vertex), the TuftId
//! arrays and the range itself under `id` and `color`. The one way a tuft's sweep goes into a
//! merged mesh (appendTuft, the merge and patch of sweep_cache.h, resweepTuft). Throws
//! InvalidInput, `mesh` unchanged, when there is no tuft `index`, when its range does not
//! have piece's vertex and triangle counts, or when it lies outside the arrays.
void writeTuftRange(HairMesh& mesh, std::size_t index, const HairMesh& piece, std::int32_t id,
                    const Color& color);

//! Appends `piece` (as for writeTuftRange) to `out` as a new last tuft, under `id` and `color`.
void appendTuft(HairMesh& out, const HairMesh& piece, std::int32_t id, const Color& color);

} // namespace tuft
