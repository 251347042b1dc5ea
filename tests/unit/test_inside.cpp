// The signed distance to the head (HeadSurface::nearest) and the measure of the hair inside
// it (tuft/inside.h), on the exact shapes of tests/support/shapes.h.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/inside.h"
#include "tuft/mesh.h"

#include "../support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tuft {
namespace {

void expectVec(const Vec3& a, const Vec3& b) {
  EXPECT_DOUBLE_EQ(a.x, b.x);
  EXPECT_DOUBLE_EQ(a.y, b.y);
  EXPECT_DOUBLE_EQ(a.z, b.z);
}

// The box [-1, 1]^3: every nearest point and distance is exact.
TEST(HeadDistance, BoxFaceOutsideAndInside) {
  const HeadSurface box(test::box());
  const NearestSurfacePoint out = box.nearest({0.25, 0.5, 3.0});
  expectVec(out.point, {0.25, 0.5, 1.0});
  expectVec(out.normal, {0, 0, 1});
  EXPECT_DOUBLE_EQ(out.signedDistance, 2.0);
  // Inside, 0.25 below the top and 0.5 from the back: the top is nearer.
  const NearestSurfacePoint in = box.nearest({0.25, 0.5, 0.75});
  expectVec(in.point, {0.25, 0.5, 1.0});
  EXPECT_DOUBLE_EQ(in.signedDistance, -0.25);
  EXPECT_DOUBLE_EQ(box.nearest({0, 0, 0}).signedDistance, -1.0);
  // On the surface: distance 0, counted as outside.
  EXPECT_DOUBLE_EQ(box.nearest({1.0, 0.25, 0.5}).signedDistance, 0.0);
}

// Beyond an edge or a corner the nearest point is the edge's or the corner's, and the normal
// is its pseudo-normal: the mean of the faces' (edge) or their angle-weighted sum (corner,
// three right angles), so the side is right where no single face normal would say.
TEST(HeadDistance, BoxEdgeAndCorner) {
  const HeadSurface box(test::box());
  const NearestSurfacePoint edge = box.nearest({2.0, 2.0, 0.5});
  expectVec(edge.point, {1, 1, 0.5});
  EXPECT_DOUBLE_EQ(edge.signedDistance, std::sqrt(2.0));
  expectVec(edge.normal, Vec3(1, 1, 0) / std::sqrt(2.0));
  const NearestSurfacePoint corner = box.nearest({2.0, 3.0, 4.0});
  expectVec(corner.point, {1, 1, 1});
  EXPECT_DOUBLE_EQ(corner.signedDistance, std::sqrt(14.0));
  expectVec(corner.normal, Vec3(1, 1, 1) / std::sqrt(3.0));
  // Just inside the corner.
  EXPECT_DOUBLE_EQ(box.nearest({0.875, 0.75, 0.5}).signedDistance, -0.125);
}

// The icosahedron (an icosphere without subdivision): seen along a vertex's direction, the
// vertex is the nearest point, its five equal faces make its normal the direction itself.
TEST(HeadDistance, SphereVertexDirection) {
  const HeadMesh mesh = test::icosphere(0, 1.0);
  const HeadSurface sphere(mesh);
  const Vec3 v = mesh.vertices[0];
  const NearestSurfacePoint n = sphere.nearest(3.0 * v);
  expectVec(n.point, v);
  EXPECT_NEAR(n.signedDistance, 2.0, 1e-14);
  EXPECT_NEAR(glm::length(n.normal - v), 0.0, 1e-14);
  // The centre lies at the inradius of the icosahedron, sqrt((5 + 2 sqrt 5) / 15) times
  // the circumradius 1, from each face.
  EXPECT_NEAR(sphere.nearest(Vec3(0.0)).signedDistance,
              -std::sqrt((5.0 + 2.0 * std::sqrt(5.0)) / 15.0), 1e-14);
}

TEST(HeadDistance, RefusesAPointNotFinite) {
  const HeadSurface box(test::box());
  EXPECT_THROW(box.nearest({std::numeric_limits<double>::quiet_NaN(), 0, 0}), InvalidInput);
}

// A hair mesh made by hand: two tufts in the box [-1, 1]^3 with the distances chosen.
HairMesh handMadeHair() {
  HairMesh hair;
  const auto vertex = [&](Vec3 p, float radius, float s, std::int32_t id) {
    hair.positions.push_back(glm::vec3(p));
    hair.normals.push_back({0, 0, 1});
    hair.texCoords.push_back({0, s});
    hair.radius.push_back(radius);
    hair.arcFraction.push_back(s);
    hair.vertexTuft.push_back(id);
  };
  vertex({0, 0, 0}, 0.125f, 0.0f, 7);    // the root, at depth 1: not counted (s < 0.05)
  vertex({0, 0, 0.5}, 0.25f, 0.5f, 7);   // depth 0.5, radius 0.25: inside by 0.25
  vertex({0, 0, 0.875}, 0.25f, 0.5f, 7); // depth 0.125 < radius: a tube lying on the scalp
  vertex({0, 0, 2}, 0.25f, 0.75f, 7);    // outside
  vertex({0, 0, -0.375}, 0.0f, 1.0f, 9); // the tip, depth 0.625: inside by 0.625
  vertex({0, 0, 3}, 0.0f, 0.5f, 9);      // outside
  hair.tufts.push_back({7, 0, 4, 0, 0, {}});
  hair.tufts.push_back({9, 4, 2, 0, 0, {}});
  return hair;
}

TEST(Inside, CountsVerticesDeeperThanTheirRadiusPastTheRoot) {
  const HeadSurface box(test::box());
  const InsideReport report = measureInside(handMadeHair(), box);
  EXPECT_EQ(report.vertices, 6u);
  EXPECT_EQ(report.inside, 2u);
  EXPECT_DOUBLE_EQ(report.fraction(), 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(report.worstDepth, 0.625);
  ASSERT_EQ(report.tufts.size(), 2u);
  EXPECT_EQ(report.tufts[0].tuftId, 7);
  EXPECT_EQ(report.tufts[0].inside, 1u);
  EXPECT_DOUBLE_EQ(report.tufts[0].worstDepth, 0.25);
  EXPECT_FLOAT_EQ(report.tufts[0].worstArcFraction, 0.5f);
  EXPECT_EQ(report.tufts[1].tuftId, 9);
  EXPECT_DOUBLE_EQ(report.tufts[1].worstDepth, 0.625);
  // With no root left out, the root vertex (depth 1, radius 0.125) counts too.
  InsideOptions all;
  all.rootFraction = 0.0;
  const InsideReport withRoot = measureInside(handMadeHair(), box, all);
  EXPECT_EQ(withRoot.inside, 3u);
  EXPECT_DOUBLE_EQ(withRoot.worstDepth, 0.875);
}

TEST(Inside, NothingInsideAndNoHair) {
  const HeadSurface box(test::box());
  HairMesh outside = handMadeHair();
  for (glm::vec3& p : outside.positions) p.z += 4.0f;
  const InsideReport none = measureInside(outside, box);
  EXPECT_EQ(none.vertices, 6u);
  EXPECT_EQ(none.inside, 0u);
  EXPECT_EQ(none.worstDepth, 0.0);
  EXPECT_TRUE(none.tufts.empty());
  const InsideReport empty = measureInside(HairMesh(), box);
  EXPECT_EQ(empty.vertices, 0u);
  EXPECT_EQ(empty.fraction(), 0.0);
  InsideOptions bad;
  bad.rootFraction = 1.5;
  EXPECT_THROW(measureInside(outside, box, bad), InvalidInput);
}

// The pieces of a stroke that enter the box: from the root on its top across to the right and
// back through the box to the left, only the second piece goes in.
TEST(Inside, StrokeEntries) {
  const HeadSurface box(test::box());
  const std::vector<StrokeEntry> entries =
      strokeEntries({{0, 0, 1}, {3, 0, 1.5}, {-3, 0, 0}}, box, 0.5);
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].segment, 1u);
  EXPECT_GT(entries[0].depth, 0.25);
  EXPECT_LE(entries[0].depth, 1.0); // the box's centre is 1 deep
  EXPECT_TRUE(strokeEntries({{0, 0, 1}, {0, 0.5, 2}, {0, 1, 3}}, box, 0.5).empty());
  // A tip inside: the last piece.
  const std::vector<StrokeEntry> tip =
      strokeEntries({{0, 0, 1}, {0, 2, 1.5}, {0, 0.5, 0}}, box, 0.5);
  ASSERT_FALSE(tip.empty());
  EXPECT_EQ(tip.back().segment, 1u);
  EXPECT_DOUBLE_EQ(tip.back().depth, 0.5); // the tip itself, 0.5 from the back face y = 1
}

} // namespace
} // namespace tuft
