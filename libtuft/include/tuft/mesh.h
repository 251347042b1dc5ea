#pragma once
//! \file mesh.h
//! The swept hair: every tuft of a hairstyle in one set of flat arrays, ready to be handed to
//! VTK or a file writer without conversion. Compact on purpose: float positions and normals,
//! 32-bit indices.

#include "tuft/types.h"

#include <cstdint>
#include <vector>

namespace tuft {

//! Where one tuft's vertices and triangles lie in a HairMesh.
struct TuftRange {
  std::int32_t tuftId = 0;          //!< the tuft's id in the project
  std::uint32_t firstVertex = 0;    //!< index of its first vertex
  std::uint32_t vertexCount = 0;    //!< number of its vertices
  std::uint32_t firstTriangle = 0;  //!< index of its first triangle
  std::uint32_t triangleCount = 0;  //!< number of its triangles
  Color color;                      //!< the tuft's colour
};

//! Triangle meshes of many tufts, one vertex layout for all. Each tuft is a closed,
//! 2-manifold, outward-oriented triangle mesh: rings of `sides` vertices between a root apex
//! (its first vertex) and a tip apex (its last vertex).
struct HairMesh {
  std::vector<glm::vec3> positions;      //!< vertex positions
  std::vector<glm::vec3> normals;        //!< unit outward normals
  std::vector<glm::vec2> texCoords;      //!< u around the tuft in [0,1), v from root (0) to tip (1)
  std::vector<float> radius;             //!< tube radius at the vertex's ring
  std::vector<float> arcFraction;        //!< arc-length fraction s of the vertex's ring
  std::vector<std::int32_t> vertexTuft;  //!< tuft id per vertex
  std::vector<std::uint32_t> triangles;  //!< three vertex indices per triangle
  std::vector<std::int32_t> triangleTuft;//!< tuft id per triangle
  std::vector<TuftRange> tufts;          //!< one entry per tuft, in order

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size() / 3; }
  //! Bytes held by the arrays above (their sizes, not capacities).
  std::size_t byteSize() const;
  //! Bounds of all positions.
  Bounds bounds() const;
  //! Empties every array, keeping the allocations for reuse.
  void clear();
};

} // namespace tuft
