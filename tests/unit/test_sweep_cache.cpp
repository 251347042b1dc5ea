// The incremental sweep of a whole hairstyle (sweep_cache.h) and the one way a tuft goes into
// a merged mesh (writeTuftRange, appendTuft in mesh.h): whatever was reused, the merged mesh
// must be the one sweepHairstyle makes of the same tufts, to the bit.
#include "messages.h"
#include "same_mesh.h"
#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/sweep_cache.h"
#include "tufts.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace tuft;
using tuft::test::curlAt;
using tuft::test::expectSameMesh;
using tuft::test::invalidInputMessage;
using tuft::test::lockAt;

namespace {

const Vec3 kH{0, 0, 0};

SweepContext context(int threads = 1) {
  SweepContext c;
  c.headCenter = kH;
  c.f = 1.0;
  c.options.threads = threads;
  return c;
}

// `count` tufts side by side, every third one curled, ids from 1.
std::vector<TuftGeometry> many(int count) {
  std::vector<TuftGeometry> tufts;
  for (int i = 0; i < count; ++i)
    tufts.push_back(i % 3 == 2 ? curlAt(i + 1, 4.0 * i) : lockAt(i + 1, 4.0 * i));
  return tufts;
}

HairMesh fullSweep(const std::vector<TuftGeometry>& tufts, const SweepContext& c = context()) {
  return sweepHairstyle(tufts, c.headCenter, c.f, c.options);
}

} // namespace

TEST(SweepCache, AFirstBuildSweepsEveryTuftAndMergesLikeSweepHairstyle) {
  const std::vector<TuftGeometry> tufts = many(40);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  EXPECT_EQ(first.swept.size(), 40u);
  EXPECT_EQ(first.swept.front(), 0u);
  EXPECT_EQ(first.swept.back(), 39u);
  EXPECT_EQ(first.reused, 0u);
  EXPECT_FALSE(first.sameLayout);
  EXPECT_TRUE(first.changed.empty());
  const HairMesh expected = fullSweep(tufts);
  expectSameMesh(mergeSweepCache(first.cache), expected);
  EXPECT_EQ(first.cache.vertexCount(), expected.vertexCount());
  EXPECT_EQ(first.cache.triangleCount(), expected.triangleCount());
  // Two threads sweep and merge the same mesh.
  expectSameMesh(mergeSweepCache(rebuildSweepCache(nullptr, tufts, context(2)).cache), expected);
}

TEST(SweepCache, EditingOneTuftOfManySweepsItAloneAndPatchesItsRanges) {
  std::vector<TuftGeometry> tufts = many(40);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  HairMesh mesh = mergeSweepCache(first.cache);
  const HairMesh before = mesh;
  // A small move of the tip keeps the counts (sameLayout says so) but moves vertices.
  tufts[16].controlPoints.back() += Vec3(0.01, 0, 0);
  const SweepRebuild second = rebuildSweepCache(&first.cache, tufts, context());
  EXPECT_EQ(second.swept, std::vector<std::size_t>{16});
  EXPECT_EQ(second.reused, 39u);
  ASSERT_TRUE(second.sameLayout);
  EXPECT_EQ(second.changed, std::vector<std::size_t>{16});
  // The other tufts' sweeps are the previous cache's own.
  EXPECT_EQ(second.cache.tufts[15].sweep, first.cache.tufts[15].sweep);
  EXPECT_NE(second.cache.tufts[16].sweep, first.cache.tufts[16].sweep);

  patchSweepCache(second.cache, second.changed, mesh);
  const HairMesh expected = fullSweep(tufts);
  expectSameMesh(mesh, expected);
  expectSameMesh(mergeSweepCache(second.cache), expected);
  const TuftRange& r = mesh.tufts[16];
  EXPECT_NE(mesh.positions[r.firstVertex + r.vertexCount - 1],
            before.positions[r.firstVertex + r.vertexCount - 1]);
  for (std::uint32_t v = 0; v < r.firstVertex; ++v)
    ASSERT_EQ(mesh.positions[v], before.positions[v]);
}

TEST(SweepCache, AnEditThatChangesTheCountsIsANewLayout) {
  std::vector<TuftGeometry> tufts = many(12);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  tufts[4] = curlAt(5, 16.0); // lockAt before: more samples now
  const SweepRebuild second = rebuildSweepCache(&first.cache, tufts, context());
  EXPECT_EQ(second.swept, std::vector<std::size_t>{4});
  EXPECT_FALSE(second.sameLayout);
  EXPECT_TRUE(second.changed.empty());
  HairMesh mesh = mergeSweepCache(first.cache);
  // The previous merged mesh is no layout for it.
  const HairMesh before = mesh;
  EXPECT_EQ(invalidInputMessage([&] { patchSweepCache(second.cache, {4}, mesh); }),
            "patchSweepCache: tufts[4] (id 5) of the mesh is not laid out as the cache's");
  expectSameMesh(mesh, before);
  // Merged into the arrays of the previous mesh.
  mergeSweepCache(second.cache, mesh);
  expectSameMesh(mesh, fullSweep(tufts));
}

TEST(SweepCache, ShiftedIdsAndNewColoursSweepNothing) {
  // A user tuft added before a fill's tufts renumbers them all: the same tufts under ids one
  // larger, and one of them in a new colour.
  std::vector<TuftGeometry> tufts = many(30);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  HairMesh mesh = mergeSweepCache(first.cache);
  for (TuftGeometry& t : tufts) t.id += 1;
  tufts[7].color = {1, 2, 3};
  const SweepRebuild second = rebuildSweepCache(&first.cache, tufts, context());
  EXPECT_TRUE(second.swept.empty());
  EXPECT_EQ(second.reused, 30u);
  ASSERT_TRUE(second.sameLayout);
  EXPECT_EQ(second.changed.size(), 30u);
  patchSweepCache(second.cache, second.changed, mesh);
  expectSameMesh(mesh, fullSweep(tufts));
  EXPECT_EQ(mesh.tufts[7].color, (Color{1, 2, 3}));
  EXPECT_EQ(mesh.vertexTuft[0], 2);

  // Only the colour of one tuft: nothing swept, one tuft changed.
  tufts[3].color = {9, 9, 9};
  const SweepRebuild third = rebuildSweepCache(&second.cache, tufts, context());
  EXPECT_TRUE(third.swept.empty());
  EXPECT_EQ(third.changed, std::vector<std::size_t>{3});
}

TEST(SweepCache, ATuftAddedInFrontMovesTheOthersWithoutSweepingThem) {
  std::vector<TuftGeometry> tufts = many(20);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  std::vector<TuftGeometry> more = {lockAt(100, -4.0)};
  for (TuftGeometry t : tufts) {
    t.id += 1;
    more.push_back(t);
  }
  const SweepRebuild second = rebuildSweepCache(&first.cache, more, context());
  EXPECT_EQ(second.swept, std::vector<std::size_t>{0});
  EXPECT_EQ(second.reused, 20u);
  EXPECT_FALSE(second.sameLayout);
  EXPECT_EQ(second.cache.tufts[1].sweep, first.cache.tufts[0].sweep);
  expectSameMesh(mergeSweepCache(second.cache), fullSweep(more));
  // And removed again: nothing to sweep either.
  const SweepRebuild third = rebuildSweepCache(&second.cache, tufts, context());
  EXPECT_TRUE(third.swept.empty());
  expectSameMesh(mergeSweepCache(third.cache), fullSweep(tufts));
}

TEST(SweepCache, EveryFieldOfTheSweepInputIsPartOfTheKey) {
  const TuftGeometry base = lockAt(1, 0);
  std::vector<TuftGeometry> edits(11, base);
  edits[0].controlPoints[1].y = 1e-9;
  edits[1].maxDiameter = 1.6;
  edits[2].peak = 0.5;
  edits[3].profile = ProfileShape::Linear;
  edits[4].profileCurve = {0.5};
  edits[5].style.shape = CrossSectionShape::Ellipse;
  edits[6].style.flatness = 0.5;
  edits[7].style.twist = 10;
  edits[8].style.curl.kind = CurlKind::Wave;
  edits[9].style.curl.amplitude = 0.5;
  edits[10].style.curl.turns = 2;
  const SweepRebuild first = rebuildSweepCache(nullptr, {base}, context());
  for (std::size_t k = 0; k < edits.size(); ++k) {
    EXPECT_FALSE(sameSweepInput(base, edits[k])) << k;
    EXPECT_EQ(rebuildSweepCache(&first.cache, {edits[k]}, context()).swept.size(), 1u) << k;
  }
  TuftGeometry start = base;
  start.style.curl.start = 0.25;
  EXPECT_FALSE(sameSweepInput(base, start));
  // A zero of the other sign is another input: the cache compares to the bit.
  TuftGeometry negativeZero = base;
  negativeZero.controlPoints[0].y = -0.0;
  EXPECT_FALSE(sameSweepInput(base, negativeZero));
  // Id and colour are not.
  TuftGeometry other = base;
  other.id = 77;
  other.color = {4, 5, 6};
  EXPECT_TRUE(sameSweepInput(base, other));
  EXPECT_EQ(sweepKey(base), sweepKey(other));
  EXPECT_TRUE(rebuildSweepCache(&first.cache, {other}, context()).swept.empty());
}

TEST(SweepCache, AnotherContextSweepsEverythingAgainButNotAnotherThreadCount) {
  const std::vector<TuftGeometry> tufts = many(6);
  const SweepRebuild first = rebuildSweepCache(nullptr, tufts, context());
  EXPECT_TRUE(rebuildSweepCache(&first.cache, tufts, context(2)).swept.empty());
  SweepContext f = context(), sides = context(), h = context(), angle = context();
  f.f = 0.5;
  sides.options.sides = 7;
  h.headCenter.z = 0.25;
  angle.options.maxAngleDegrees = 5.0;
  for (const SweepContext& c : {f, sides, h, angle}) {
    EXPECT_FALSE(sameSweepContext(context(), c));
    const SweepRebuild again = rebuildSweepCache(&first.cache, tufts, c);
    EXPECT_EQ(again.swept.size(), 6u);
    expectSameMesh(mergeSweepCache(again.cache), fullSweep(tufts, c));
  }
  SweepContext depth = context(), minimum = context(), tolerance = context();
  depth.options.maxDepth = 5;
  minimum.options.minSamplesPerSegment = 3;
  tolerance.options.radiusTolerance = 0.03;
  for (const SweepContext& c : {depth, minimum, tolerance})
    EXPECT_FALSE(sameSweepContext(context(), c));
}

TEST(SweepCache, ATuftThatCannotBeSweptThrowsItsMessage) {
  std::vector<TuftGeometry> tufts = many(4);
  tufts[1].controlPoints[2] = tufts[1].controlPoints[1];
  EXPECT_EQ(invalidInputMessage([&] { rebuildSweepCache(nullptr, tufts, context(2)); }),
            "tuft 2: point 3 coincides with the previous point");
}

TEST(SweepCache, AHairstylesTuftsUnderItsSettings) {
  // Two user tufts and a fill's two: the fill's are "generated" in a message.
  ProjectSettings settings;
  settings.f = 0.5;
  settings.sweep.sides = 8;
  Hairstyle style;
  for (int i = 0; i < 4; ++i) {
    Tuft t;
    t.id = i + 1;
    t.points = {{4.0 * i, 0, 10}, {4.0 * i + 1, 0, 13}, {4.0 * i + 1.5, 0.5, 16}};
    t.d = 30 + i;
    style.tufts.push_back(t);
  }
  FillSummary fill;
  fill.fillId = 7;
  fill.around = 2;
  style.fills.push_back(fill);
  const SweepRebuild built = rebuildSweepCache(nullptr, style, settings, kH);
  EXPECT_EQ(built.swept.size(), 4u);
  expectSameMesh(mergeSweepCache(built.cache),
                 sweepHairstyle(hairGeometry(style.tufts, settings), kH, 0.5, settings.sweep));

  Hairstyle bad = style;
  bad.tufts[3].points[2] = bad.tufts[3].points[1];
  EXPECT_EQ(invalidInputMessage([&] { rebuildSweepCache(&built.cache, bad, settings, kH); }),
            "generated tuft 4: point 3 coincides with the previous point");
  bad = style;
  bad.tufts[1].points[2] = bad.tufts[1].points[1];
  EXPECT_EQ(invalidInputMessage([&] { rebuildSweepCache(&built.cache, bad, settings, kH); }),
            "tuft 2: point 3 coincides with the previous point");
}

TEST(SweepCache, PatchRejectsAMeshOfAnotherLayoutAndABadIndex) {
  const std::vector<TuftGeometry> tufts = many(5);
  const SweepRebuild built = rebuildSweepCache(nullptr, tufts, context());
  HairMesh mesh = mergeSweepCache(built.cache);
  const HairMesh before = mesh;
  EXPECT_EQ(invalidInputMessage([&] { patchSweepCache(built.cache, {5}, mesh); }),
            "patchSweepCache: tuft index 5 is outside a cache of 5 tufts");
  HairMesh fewer = mesh;
  fewer.tufts.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { patchSweepCache(built.cache, {0}, fewer); }),
            "patchSweepCache: a mesh of 4 tufts is not the layout of a cache of 5");
  HairMesh shorter = mesh;
  shorter.radius.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { patchSweepCache(built.cache, {0}, shorter); }),
            "patchSweepCache: the mesh arrays do not have the sizes of its tuft ranges");
  expectSameMesh(mesh, before);
  // Repeated and unordered indices write each tuft once.
  patchSweepCache(built.cache, {3, 1, 3}, mesh);
  expectSameMesh(mesh, before);
}

TEST(AppendTuft, PiecesAppendedInOrderAreTheFullSweep) {
  const std::vector<TuftGeometry> tufts = many(7);
  HairMesh mesh;
  for (const TuftGeometry& t : tufts) {
    HairMesh piece;
    TuftGeometry other = t;
    other.id = 1000; // the id and colour come from appendTuft, not from the piece
    other.color = {0, 0, 0};
    sweepTuft(other, kH, 1.0, {}, piece);
    appendTuft(mesh, piece, t.id, t.color);
  }
  expectSameMesh(mesh, fullSweep(tufts));
}

TEST(WriteTuftRange, RefusesAPieceOfOtherCountsAndLeavesTheMeshAsItWas) {
  const std::vector<TuftGeometry> tufts = many(3);
  HairMesh mesh = fullSweep(tufts);
  const HairMesh before = mesh;
  HairMesh piece;
  sweepTuft(tufts[2], kH, 1.0, {}, piece); // the curled one: more vertices than tuft 0
  EXPECT_EQ(invalidInputMessage([&] { writeTuftRange(mesh, 0, piece, 1, {}); }),
            "writeTuftRange: a tuft of " + std::to_string(piece.vertexCount()) + " vertices and " +
                std::to_string(piece.triangleCount()) +
                " triangles does not fit tufts[0] (id 1) of " +
                std::to_string(before.tufts[0].vertexCount) + " and " +
                std::to_string(before.tufts[0].triangleCount));
  EXPECT_EQ(invalidInputMessage([&] { writeTuftRange(mesh, 3, piece, 1, {}); }),
            "writeTuftRange: tuft index 3 is outside a mesh of 3 tufts");
  HairMesh cut = mesh;
  cut.triangleTuft.pop_back();
  EXPECT_EQ(invalidInputMessage([&] { writeTuftRange(cut, 2, piece, 3, {}); }),
            "writeTuftRange: tufts[2] (id 3) lies outside the mesh arrays");
  expectSameMesh(mesh, before);
  // The right piece under another id: the TuftId arrays follow.
  writeTuftRange(mesh, 2, piece, 42, {7, 8, 9});
  EXPECT_EQ(mesh.tufts[2].tuftId, 42);
  EXPECT_EQ(mesh.vertexTuft.back(), 42);
  EXPECT_EQ(mesh.triangleTuft.back(), 42);
  EXPECT_EQ(mesh.tufts[2].color, (Color{7, 8, 9}));
  EXPECT_EQ(mesh.positions, before.positions);
  EXPECT_EQ(mesh.triangles, before.triangles);
}
