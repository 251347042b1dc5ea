// Re-sweeping one tuft of a swept hairstyle (incremental.h): the result must be the mesh a
// full sweep of the edited hairstyle gives.
#include "mesh_checks.h"
#include "same_mesh.h"
#include "tuft/error.h"
#include "tuft/incremental.h"
#include "tufts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

using namespace tuft;
using tuft::test::curlAt;
using tuft::test::expectSameMesh;
using tuft::test::lockAt;

namespace {

const Vec3 kH{0, 0, 0};

std::vector<TuftGeometry> hairstyle() {
  return {lockAt(1, 0), lockAt(2, 4), lockAt(3, 8), lockAt(4, 12)};
}

} // namespace

TEST(Resweep, SameCountsRewriteOnlyTheTuftsRanges) {
  std::vector<TuftGeometry> tufts = hairstyle();
  const SweepOptions options;
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, options), scratch;
  const HairMesh before = mesh;
  // A small move of the tip keeps the number of samples (checked below) but moves vertices.
  tufts[2].controlPoints.back() += Vec3(0.01, 0, 0);
  tufts[2].color = {1, 2, 3};
  EXPECT_EQ(resweepTuft(tufts[2], 2, kH, 1.0, options, mesh, scratch), ResweepChange::InPlace);
  const HairMesh expected = sweepHairstyle(tufts, kH, 1.0, options);
  ASSERT_EQ(expected.tufts[2].vertexCount, before.tufts[2].vertexCount);
  expectSameMesh(mesh, expected);
  EXPECT_EQ(mesh.tufts[2].color, (Color{1, 2, 3}));
  // The other tufts' vertices are untouched, the edited one's moved.
  const TuftRange& r = mesh.tufts[2];
  for (std::uint32_t v = 0; v < r.firstVertex; ++v)
    ASSERT_EQ(mesh.positions[v], before.positions[v]);
  EXPECT_NE(mesh.positions[r.firstVertex + r.vertexCount - 1],
            before.positions[r.firstVertex + r.vertexCount - 1]);
}

TEST(Resweep, MoreSamplesMoveTheLaterTufts) {
  std::vector<TuftGeometry> tufts = hairstyle();
  const SweepOptions options;
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, options), scratch;
  const std::uint32_t oldCount = mesh.tufts[1].vertexCount;
  tufts[1] = curlAt(2, 4);
  EXPECT_EQ(resweepTuft(tufts[1], 1, kH, 1.0, options, mesh, scratch), ResweepChange::Resized);
  const HairMesh expected = sweepHairstyle(tufts, kH, 1.0, options);
  EXPECT_GT(expected.tufts[1].vertexCount, oldCount);
  expectSameMesh(mesh, expected);
  for (const TuftRange& range : mesh.tufts)
    EXPECT_TRUE(test::checkTopology(mesh, range).closedManifold()) << range.tuftId;
}

TEST(Resweep, FewerSamplesAtTheFirstAndLastTuft) {
  std::vector<TuftGeometry> tufts = {curlAt(1, 0), lockAt(2, 4), curlAt(3, 8)};
  SweepOptions options;
  options.sides = 7;
  HairMesh mesh = sweepHairstyle(tufts, kH, 0.5, options), scratch;
  tufts[0] = lockAt(9, 0); // a new id too
  EXPECT_EQ(resweepTuft(tufts[0], 0, kH, 0.5, options, mesh, scratch), ResweepChange::Resized);
  tufts[2] = lockAt(3, 8);
  EXPECT_EQ(resweepTuft(tufts[2], 2, kH, 0.5, options, mesh, scratch), ResweepChange::Resized);
  expectSameMesh(mesh, sweepHairstyle(tufts, kH, 0.5, options));
  EXPECT_EQ(mesh.tufts[0].tuftId, 9);
  EXPECT_EQ(mesh.vertexTuft[0], 9);
  EXPECT_EQ(mesh.triangleTuft[0], 9);
}

TEST(Resweep, RejectsABadIndexAndLeavesTheMeshAsItWas) {
  const std::vector<TuftGeometry> tufts = hairstyle();
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, {}), scratch;
  const HairMesh before = mesh;
  try {
    resweepTuft(tufts[0], 4, kH, 1.0, {}, mesh, scratch);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "resweepTuft: tuft index 4 is outside a mesh of 4 tufts");
  }
  expectSameMesh(mesh, before);
}

TEST(Resweep, ATuftThatCannotBeSweptLeavesTheMeshAsItWas) {
  std::vector<TuftGeometry> tufts = hairstyle();
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, {}), scratch;
  const HairMesh before = mesh;
  tufts[1].controlPoints[2] = tufts[1].controlPoints[1];
  try {
    resweepTuft(tufts[1], 1, kH, 1.0, {}, mesh, scratch);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "tuft 2: point 3 coincides with the previous point");
  }
  expectSameMesh(mesh, before);
}

TEST(Resweep, RejectsRangesWithGaps) {
  const std::vector<TuftGeometry> tufts = hairstyle();
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, {}), scratch;
  mesh.tufts[2].firstVertex += 1;
  try {
    resweepTuft(tufts[0], 0, kH, 1.0, {}, mesh, scratch);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "resweepTuft: tufts[2] (id 3) does not start where the tuft before it ends");
  }
}

TEST(Resweep, RepeatedGrowingAndShrinkingEditsMatchAFullSweepEveryTime) {
  // Twelve tufts, edited one after the other between two shapes of different sizes: the
  // tails after the edited tuft move both ways, by different amounts, past the arrays'
  // capacity and back, and the later triangles' indices shift as they move.
  std::vector<TuftGeometry> tufts;
  for (int i = 0; i < 12; ++i) tufts.push_back(lockAt(i + 1, 4.0 * i));
  const SweepOptions options;
  HairMesh mesh = sweepHairstyle(tufts, kH, 1.0, options), scratch;
  const std::size_t edits[] = {5, 0, 11, 5, 3, 7, 0, 11, 6};
  for (std::size_t step = 0; step < std::size(edits); ++step) {
    const std::size_t i = edits[step];
    const bool curled = tufts[i].controlPoints.size() == 5;
    tufts[i] = curled ? lockAt(int(i) + 1, 4.0 * double(i)) : curlAt(int(i) + 1, 4.0 * double(i));
    ASSERT_EQ(resweepTuft(tufts[i], i, kH, 1.0, options, mesh, scratch), ResweepChange::Resized)
        << "step " << step;
    const HairMesh expected = sweepHairstyle(tufts, kH, 1.0, options);
    expectSameMesh(mesh, expected);
    if (::testing::Test::HasFailure()) FAIL() << "after step " << step << " (tuft " << i << ")";
  }
}
