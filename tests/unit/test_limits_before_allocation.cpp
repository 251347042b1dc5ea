// Count limits checked before the allocations they guard (docs/reliability.md, "Limits"): the
// fewest triangles a tuft can be swept into (minimumTuftTriangles), checked by a fill before
// it makes its tufts and by the hairstyle after each fill.

#include "tuft/error.h"
#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/sweep.h"

#include "fills.h"

#include <gtest/gtest.h>

#include <string>

using namespace tuft;
using tuft::test::hangingTuft;
using tuft::test::makeFill;
using tuft::test::sphereHead;

namespace {

// A tuft of `n` points climbing away from H = 0, a little bent.
TuftGeometry climbingTuft(int n) {
  TuftGeometry t;
  t.id = 1;
  t.maxDiameter = 0.5;
  for (int i = 0; i < n; ++i) t.controlPoints.push_back({10.0 + i, 0.3 * (i % 2), 0.1 * i});
  return t;
}

// The message a call throws as LimitExceeded, or "no limit".
template <class F> std::string limitMessage(F&& f) {
  try {
    f();
  } catch (const LimitExceeded& e) {
    return e.what();
  }
  return "no limit";
}

} // namespace

TEST(MinimumTuftTriangles, HandWorkedCounts) {
  // 2 control points and P_0: 2 segments, 1 + 2 x 4 samples, 9 - 2 apexes = 7 rings of 12
  // sides, 2 x 12 x 7 triangles.
  EXPECT_EQ(minimumTuftTriangles(2, SweepOptions{}), 168u);
  // 1000 points: 1 + 4000 samples, 3999 rings.
  EXPECT_EQ(minimumTuftTriangles(1000, SweepOptions{}), 2u * 12u * 3999u);
  SweepOptions coarse;
  coarse.sides = 3;
  coarse.minSamplesPerSegment = 1;
  EXPECT_EQ(minimumTuftTriangles(2, coarse), 6u); // 3 samples, 1 ring of 3
  EXPECT_EQ(minimumTuftTriangles(1, SweepOptions{}), 0u);
  EXPECT_EQ(minimumTuftTriangles(0, SweepOptions{}), 0u);
}

TEST(MinimumTuftTriangles, IsWhatTheSweepMakesWithoutRefinement) {
  // maxDepth 0 refines nothing: the sweep makes exactly the bound.
  for (const int sides : {3, 12, 64})
    for (const int samples : {1, 4, 64})
      for (const int n : {2, 3, 7}) {
        SweepOptions o;
        o.sides = sides;
        o.minSamplesPerSegment = samples;
        o.maxDepth = 0;
        HairMesh mesh;
        sweepTuft(climbingTuft(n), Vec3(0.0), 1.0, o, mesh);
        EXPECT_EQ(mesh.triangleCount(), minimumTuftTriangles(std::size_t(n), o))
            << sides << " sides, " << samples << " samples, " << n << " points";
      }
}

TEST(MinimumTuftTriangles, NeverMoreThanTheSweepMakes) {
  for (const int n : {2, 5, 40}) {
    HairMesh mesh;
    TuftGeometry t = climbingTuft(n);
    t.style.twist = 720; // twist adds samples, never removes any
    sweepTuft(t, Vec3(0.0), 1.0, SweepOptions{}, mesh);
    EXPECT_LE(minimumTuftTriangles(std::size_t(n), SweepOptions{}), mesh.triangleCount());
  }
}

namespace {

// One tuft of 1000 control points and a fill once around it with the given k: a small
// project whose fill asks for many long tufts.
Project longTuftFill(double k) {
  Project project;
  project.tufts.push_back(hangingTuft(1, 0.0, 0.3, 50, 50, 1000));
  project.fills.push_back(makeFill(1, 1, 100));
  project.settings.k = k;
  return project;
}

} // namespace

TEST(FillTriangleLimit, AFillOfLongTuftsIsRefusedBeforeItsTuftsAreMade) {
  // With 3 sides and 1 sample per segment the fill is within every limit; its tuft counts are
  // what it makes with any sweep settings.
  const auto counts = [](Project project) {
    project.settings.sweep.sides = 3;
    project.settings.sweep.minSamplesPerSegment = 1;
    return generateFill(project.fills[0], project.tufts[0], project.tufts[0], sphereHead(),
                        project.settings);
  };
  const auto refusal = [](const Project& project) {
    return limitMessage([&] {
      generateFill(project.fills[0], project.tufts[0], project.tufts[0], sphereHead(),
                   project.settings);
    });
  };
  // The paper's sweep settings make each tuft of 1000 points at least 2 x 12 x 3999 = 95976
  // triangles; 521 of them are just under 50 million.
  // k = 6.7, m_U = 100: the tufts around the head are within the limit, with those towards the
  // crown not.
  Project some = longTuftFill(6.7);
  some.fills[0].mU = 100;
  const FillResult made = counts(some);
  const std::size_t total = made.around.size() + made.crown.size() + made.neck.size();
  ASSERT_LT(made.around.size(), 521u);
  ASSERT_GT(total, 521u);
  EXPECT_EQ(refusal(some), "the fill would make " + std::to_string(total) +
                               " tufts of 1000 control points, at least " +
                               std::to_string(total * 95976) +
                               " triangles (settings.sides, settings.sampling), at most "
                               "50000000 are allowed; lower mW, mU or mD");
  // k = 10: those around the head alone are not, refused before 4.1 builds their strokes.
  const Project more = longTuftFill(10.0);
  const std::size_t around = counts(more).around.size();
  ASSERT_GT(around, 521u);
  EXPECT_EQ(refusal(more), "the fill would make " + std::to_string(around) +
                               " tufts of 1000 control points around the head alone, at least " +
                               std::to_string(around * 95976) +
                               " triangles (settings.sides, settings.sampling), at most "
                               "50000000 are allowed; lower mW");
  // expandHairstyle says which fill, and keeps it a LimitExceeded (budget.h's search).
  EXPECT_EQ(limitMessage([&] {
              expandHairstyle(more, sphereHead());
            }).rfind("fills[0]: the fill would make ", 0),
            0u);
}

TEST(FillTriangleLimit, FillsTogetherAreRefusedAfterTheFillThatPassesTheLimit) {
  // Two fills of about 300 long tufts each: each is within the limit, both are not.
  Project project = longTuftFill(5.0);
  Fill second = project.fills[0];
  second.id = 3;
  project.fills.push_back(second);
  project.settings.sweep.sides = 3;
  project.settings.sweep.minSamplesPerSegment = 1;
  const Hairstyle coarse = expandHairstyle(project, sphereHead());
  const std::size_t tufts = coarse.tufts.size(); // every one of 1000 points
  ASSERT_EQ(coarse.fills.size(), 2u);
  const std::size_t first =
      1 + std::size_t(coarse.fills[0].around + coarse.fills[0].crown + coarse.fills[0].neck);
  ASSERT_LT(first * 95976, kMaxHairTriangles);
  ASSERT_GT(tufts * 95976, kMaxHairTriangles);
  project.settings.sweep = SweepOptions{};
  EXPECT_EQ(limitMessage([&] { expandHairstyle(project, sphereHead()); }),
            "fills[1]: the hairstyle would have at least " + std::to_string(tufts * 95976) +
                " triangles (settings.sides, settings.sampling), at most 50000000 are allowed");
}
