#pragma once
//! \file same_mesh.h
//! Whether two hair meshes are the same to the bit: for the incremental sweeps, whose result
//! must be the mesh a full sweep of the same tufts gives (docs/architecture.md).

#include "tuft/mesh.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace tuft::test {

//! Expects every array of `a` and `b` equal element for element, and the same tuft ranges
//! (ids, first vertex and triangle, counts, colours). A failure names the array or the range.
inline void expectSameMesh(const HairMesh& a, const HairMesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.texCoords, b.texCoords);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.arcFraction, b.arcFraction);
  EXPECT_EQ(a.vertexTuft, b.vertexTuft);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangleTuft, b.triangleTuft);
  ASSERT_EQ(a.tufts.size(), b.tufts.size());
  for (std::size_t i = 0; i < a.tufts.size(); ++i) {
    EXPECT_EQ(a.tufts[i].tuftId, b.tufts[i].tuftId) << i;
    EXPECT_EQ(a.tufts[i].firstVertex, b.tufts[i].firstVertex) << i;
    EXPECT_EQ(a.tufts[i].vertexCount, b.tufts[i].vertexCount) << i;
    EXPECT_EQ(a.tufts[i].firstTriangle, b.tufts[i].firstTriangle) << i;
    EXPECT_EQ(a.tufts[i].triangleCount, b.tufts[i].triangleCount) << i;
    EXPECT_EQ(a.tufts[i].color, b.tufts[i].color) << i;
  }
}

} // namespace tuft::test
