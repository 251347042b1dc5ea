// Triangle budgets (tuft export --max-triangles): on the bundled samples, for budgets from a
// game character's few thousand triangles up to a hundred thousand, the chosen sweep never
// exceeds the budget, fills at least 75% of it, and the real sweep makes exactly the
// predicted number of triangles. Uniform sampling (--samples) gives K n - 1 rings per tuft.

#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/sweep.h"
#include "tuft/vtk/budget.h"
#include "tuft/vtk/scene.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using tuft::vtk::BudgetChoice;
using tuft::vtk::TriangleBudget;

struct Loaded {
  tuft::vtk::Scene scene;
  std::vector<tuft::TuftGeometry> geometry;
};

Loaded load(const std::string& name) {
  Loaded out{tuft::vtk::loadSceneUnswept(std::string(TUFT_TEST_DATA_DIR) + "/samples/" + name +
                                         ".tuft.json"),
             {}};
  out.geometry = tuft::hairGeometry(out.scene.hairstyle.tufts, out.scene.project.settings);
  return out;
}

BudgetChoice fit(const Loaded& l, const TriangleBudget& budget) {
  return tuft::vtk::fitTriangleBudget(l.geometry, l.scene.head.center, l.scene.project.settings.f,
                                      l.scene.project.settings.sweep, budget);
}

// The sweep itself, not the prediction.
std::size_t sweptTriangles(const Loaded& l, const tuft::SweepOptions& options) {
  return tuft::sweepHairstyle(l.geometry, l.scene.head.center, l.scene.project.settings.f, options)
      .triangleCount();
}

class Budget : public ::testing::TestWithParam<const char*> {};

TEST_P(Budget, NeverExceedsAndFillsThreeQuarters) {
  const Loaded l = load(GetParam());
  for (const std::size_t n : {2500u, 5000u, 12000u, 30000u, 100000u}) {
    TriangleBudget budget;
    budget.maxTriangles = n;
    const BudgetChoice choice = fit(l, budget);
    const std::size_t swept = sweptTriangles(l, choice.sweep);
    EXPECT_EQ(swept, choice.triangles) << GetParam() << ", N = " << n;
    EXPECT_LE(swept, n) << GetParam() << ": " << tuft::vtk::describeSweep(choice.sweep);
    EXPECT_GE(double(swept), 0.75 * double(n))
        << GetParam() << ": " << tuft::vtk::describeSweep(choice.sweep);
    EXPECT_EQ(choice.triangles, 2 * choice.rings * std::size_t(choice.sweep.sides));
  }
}

TEST_P(Budget, FixedSidesAreKept) {
  const Loaded l = load(GetParam());
  for (const int sides : {3, 5, 8}) {
    TriangleBudget budget;
    budget.maxTriangles = 12000;
    budget.sides = sides;
    const BudgetChoice choice = fit(l, budget);
    EXPECT_EQ(choice.sweep.sides, sides);
    const std::size_t swept = sweptTriangles(l, choice.sweep);
    EXPECT_EQ(swept, choice.triangles);
    EXPECT_LE(swept, 12000u);
    EXPECT_GE(swept, 9000u) << GetParam() << ": " << tuft::vtk::describeSweep(choice.sweep);
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, Budget, ::testing::Values("anime-bob", "anime-fill", "fig9"));

// tiny-like: every tuft of fig9 has its own number of control points n; K samples per segment
// give K n - 1 rings each.
TEST(BudgetSampling, UniformSamplingGivesKnMinusOneRings) {
  const Loaded l = load("fig9");
  std::size_t segments = 0;
  for (const tuft::TuftGeometry& t : l.geometry) segments += t.controlPoints.size();
  for (const int k : {1, 2, 5}) {
    const tuft::SweepOptions options =
        tuft::vtk::uniformSampling(l.scene.project.settings.sweep, k);
    EXPECT_EQ(options.maxDepth, 0);
    EXPECT_EQ(options.minSamplesPerSegment, k);
    const std::size_t rings =
        tuft::vtk::countRings(l.geometry, l.scene.head.center, l.scene.project.settings.f, options);
    EXPECT_EQ(rings, k * segments - l.geometry.size());
    EXPECT_EQ(sweptTriangles(l, options), 2 * rings * std::size_t(options.sides));
  }
  EXPECT_THROW(tuft::vtk::uniformSampling({}, 0), tuft::InvalidInput);
  EXPECT_THROW(tuft::vtk::uniformSampling({}, 65), tuft::InvalidInput);
}

TEST(BudgetSampling, CountRingsMatchesTheProjectsOwnSweep) {
  const Loaded l = load("anime-bob");
  const tuft::SweepOptions& base = l.scene.project.settings.sweep;
  const std::size_t rings =
      tuft::vtk::countRings(l.geometry, l.scene.head.center, l.scene.project.settings.f, base);
  EXPECT_EQ(2 * rings * std::size_t(base.sides), sweptTriangles(l, base));
}

TEST(BudgetSampling, FixedSamplesTakeTheMostSidesThatFit) {
  const Loaded l = load("fig9");
  TriangleBudget budget;
  budget.maxTriangles = 5000;
  budget.samplesPerSegment = 2;
  const BudgetChoice choice = fit(l, budget);
  EXPECT_EQ(choice.sweep.maxDepth, 0);
  EXPECT_LE(choice.triangles, 5000u);
  EXPECT_GT(2 * choice.rings * std::size_t(choice.sweep.sides + 1), 5000u); // one more is too many
}

TEST(BudgetSampling, WithoutABudgetTheOverridesApply) {
  const Loaded l = load("fig9");
  TriangleBudget budget;
  budget.sides = 7;
  const BudgetChoice choice = fit(l, budget);
  tuft::SweepOptions expected = l.scene.project.settings.sweep;
  expected.sides = 7;
  EXPECT_EQ(choice.sweep.sides, 7);
  EXPECT_EQ(choice.sweep.maxAngleDegrees, expected.maxAngleDegrees);
  EXPECT_EQ(choice.triangles, sweptTriangles(l, expected));
}

TEST(BudgetSampling, TooSmallABudgetNamesTheFewestTriangles) {
  const Loaded l = load("fig9");
  std::size_t segments = 0;
  for (const tuft::TuftGeometry& t : l.geometry) segments += t.controlPoints.size();
  const std::size_t fewest = 2 * 3 * (segments - l.geometry.size()); // 3 sides, n - 1 rings each
  TriangleBudget budget;
  budget.maxTriangles = fewest - 1;
  try {
    fit(l, budget);
    FAIL() << "no error";
  } catch (const tuft::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "a budget of " + std::to_string(fewest - 1) + " triangles is below the " +
                  std::to_string(fewest) +
                  " triangles of the coarsest sweep of this hairstyle (6 tufts, 3 sides, 1 sample "
                  "per segment)");
  }
  budget.maxTriangles = fewest;
  EXPECT_EQ(fit(l, budget).triangles, fewest);
  budget.sides = 65;
  EXPECT_THROW(fit(l, budget), tuft::InvalidInput);
}

TEST(BudgetSampling, DescribesTheChoice) {
  tuft::SweepOptions o;
  o.sides = 6;
  o.maxAngleDegrees = 14.24;
  o.radiusTolerance = 0.0475;
  o.minSamplesPerSegment = 1;
  o.maxDepth = 6;
  EXPECT_EQ(tuft::vtk::describeSweep(o),
            "6 sides, adaptive sampling (max angle 14.2 degrees, radius tolerance 0.0475, 1 "
            "sample per segment, up to 6 refinements)");
  EXPECT_EQ(tuft::vtk::describeSweep(tuft::vtk::uniformSampling(o, 2)),
            "6 sides, uniform sampling (2 samples per segment, no refinement)");
}

} // namespace
