// Keeping strokes outside the head (tuft/keep_outside.h): on the sphere head of
// tests/support/fills.h, strokes whose curve or points dip into the head come out clear of
// it by the margin, the points that were out stay exactly where they were, and the option is
// read, written and checked in project files.

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/inside.h"
#include "tuft/keep_outside.h"
#include "tuft/project.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"

#include "../support/fills.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>

namespace tuft {
namespace {

constexpr double kMargin = 0.2;

// The least clearance of the stroke through `points` from the arc length `from` after its
// root S_1 on (where the margin has reached its full value: 10 margins), sampled finely.
double leastClearanceFrom(const std::vector<Vec3>& points, const HeadSurface& head, double from) {
  const Stroke stroke = makeStroke(points, head.center(), 1.0);
  double least = 1e300, arc = 0;
  Vec3 previous = stroke.points[1];
  for (std::size_t k = 1; k < stroke.segments.size(); ++k)
    for (int j = 1; j <= 64; ++j) {
      const Vec3 p =
          strokePoint(stroke, stroke.knots[k] + (stroke.knots[k + 1] - stroke.knots[k]) * j / 64.0);
      arc += glm::length(p - previous);
      previous = p;
      if (arc >= from) least = std::min(least, head.nearest(p).signedDistance);
    }
  return least;
}

constexpr double kFullMargin = 10 * kMargin; // where the margin's ramp ends

// Whether `sub` appears in `all` in order, each point bit for bit.
bool keptInOrder(const std::vector<Vec3>& sub, const std::vector<Vec3>& all) {
  std::size_t at = 0;
  for (const Vec3& p : all)
    if (at < sub.size() && p == sub[at]) ++at;
  return at == sub.size();
}

// From the top of the head straight to a point beside it: the chord between them passes
// through the head (the case of a stroke drawn on the camera plane behind the head).
std::vector<Vec3> chordThroughTheHead() {
  const HeadSurface& head = test::sphereHead();
  const Vec3 root = head.scalpPoint({0, 0, 1})->point;
  return {root, {13.0, 0.0, 2.0}, {13.0, 0.0, -6.0}};
}

TEST(KeepOutside, AChordThroughTheHeadIsLiftedOutAndThePointsOutsideStay) {
  const HeadSurface& head = test::sphereHead();
  const std::vector<Vec3> drawn = chordThroughTheHead();
  // The midpoint of the first chord lies inside the head.
  ASSERT_LT(head.nearest(0.5 * (drawn[0] + drawn[1])).signedDistance, -0.5);
  const std::vector<Vec3> kept = keepOutside(drawn, head, 1.0, {kMargin});
  // Every point of the stroke as drawn lay outside: each is still there, in order, and the
  // root first; points were added between the root and the second.
  EXPECT_TRUE(keptInOrder(drawn, kept));
  EXPECT_EQ(kept.front(), drawn.front());
  EXPECT_EQ(kept.back(), drawn.back());
  EXPECT_GT(kept.size(), drawn.size());
  EXPECT_LT(kept.size(), 12u);
  // The curve clears the head by the margin (less its tolerance, a quarter) once the margin's ramp
  // from the root is over, and is nowhere inside, even next to the root.
  EXPECT_GE(leastClearanceFrom(kept, head, 0.0), -1e-9);
  EXPECT_GE(leastClearanceFrom(kept, head, kFullMargin), kMargin * 0.75 - 1e-9);
}

TEST(KeepOutside, AControlPointInsideIsPushedOutAlongTheNormal) {
  const HeadSurface& head = test::sphereHead();
  const Vec3 root = head.scalpPoint(test::dir(0.0, 1.2))->point;
  const Vec3 inside = 8.0 * test::dir(0.1, 0.6); // 1.5 under the scalp
  const Vec3 tip = 12.0 * test::dir(0.2, 0.0);
  ASSERT_LT(head.nearest(inside).signedDistance, -1.4);
  const std::vector<Vec3> kept = keepOutside({root, inside, tip}, head, 1.0, {kMargin});
  ASSERT_GE(kept.size(), 3u);
  EXPECT_EQ(kept.front(), root);
  EXPECT_EQ(kept.back(), tip);
  // The moved point: on the sphere's normal through it (a radial line), the margin out.
  const auto moved = std::find_if(kept.begin(), kept.end(), [&](const Vec3& p) {
    return glm::length(glm::normalize(p) - glm::normalize(inside)) < 0.02;
  });
  ASSERT_NE(moved, kept.end());
  EXPECT_NEAR(head.nearest(*moved).signedDistance, kMargin, 1e-9);
  EXPECT_GE(leastClearanceFrom(kept, head, kFullMargin), kMargin * 0.75 - 1e-9);
}

TEST(KeepOutside, AStrokeClearOfTheHeadIsLeftAsItIs) {
  const HeadSurface& head = test::sphereHead();
  const Tuft hanging = test::hangingTuft(1, 0.3, 0.4);
  EXPECT_EQ(keepOutside(hanging.points, head, 1.0, {kMargin}), hanging.points);
  EXPECT_THROW(keepOutside(hanging.points, head, 1.0, {10.5}), InvalidInput);
  EXPECT_THROW(keepOutside({hanging.points[0]}, head, 1.0, {kMargin}), InvalidInput);
}

// Through the project: the tuft as swept lies outside (measureInside finds nothing), the
// project keeps the stroke as drawn, and without the option nothing changes.
TEST(KeepOutside, ThroughTheHairstyle) {
  const HeadSurface& head = test::sphereHead();
  Project project;
  Tuft tuft;
  tuft.id = 1;
  tuft.points = chordThroughTheHead();
  tuft.d = 40;
  project.tufts.push_back(tuft);
  const Hairstyle asDrawn = expandHairstyle(project, head);
  EXPECT_EQ(asDrawn.tufts[0].points, tuft.points);
  const HairMesh drawnMesh = sweepHairstyle(hairGeometry(asDrawn.tufts, project.settings),
                                            head.center(), project.settings.f);
  EXPECT_GT(measureInside(drawnMesh, head).inside, 0u);

  project.tufts[0].keepOutside = kMargin;
  const Hairstyle kept = expandHairstyle(project, head);
  EXPECT_EQ(kept.tufts[0].points, keepOutside(tuft.points, head, 1.0, {kMargin}));
  const HairMesh keptMesh =
      sweepHairstyle(hairGeometry(kept.tufts, project.settings), head.center(), project.settings.f);
  const InsideReport report = measureInside(keptMesh, head);
  EXPECT_EQ(report.inside, 0u);
  EXPECT_EQ(report.worstDepth, 0.0);
}

// A fill's option goes to every tuft it makes; the user tufts and other fills keep theirs.
TEST(KeepOutside, AFillsOptionGoesToTheTuftsItMakes) {
  const HeadSurface& head = test::sphereHead();
  Project project = test::twoFillProject();
  const Hairstyle plain = expandHairstyle(project, head);
  project.fills[0].keepOutside = 0.5;
  const Hairstyle kept = expandHairstyle(project, head);
  ASSERT_EQ(kept.tufts.size(), plain.tufts.size());
  for (std::size_t i = 0; i < kept.tufts.size(); ++i) {
    const bool ofFill1 = kept.generatingFill(i) == 1;
    EXPECT_EQ(kept.tufts[i].keepOutside.has_value(), ofFill1) << i;
    if (!ofFill1) EXPECT_EQ(kept.tufts[i].points, plain.tufts[i].points) << i;
    if (ofFill1) {
      EXPECT_EQ(*kept.tufts[i].keepOutside, 0.5);
      EXPECT_EQ(kept.tufts[i].points.front(), plain.tufts[i].points.front()) << i;
      // The points that were out by the margin are all still there, in order.
      std::vector<Vec3> clear;
      for (const Vec3& p : plain.tufts[i].points)
        if (head.nearest(p).signedDistance >= 0.5 * 1.25) clear.push_back(p);
      EXPECT_TRUE(keptInOrder(clear, kept.tufts[i].points)) << i;
    }
  }
}

// Baking keeps a user tuft's stroke as drawn, with its option (the same hair again), and
// makes the generated tufts as kept outside.
TEST(KeepOutside, BakingKeepsTheStrokeAsDrawn) {
  const HeadSurface& head = test::sphereHead();
  Project project = test::twoFillProject();
  project.tufts[0].points = chordThroughTheHead();
  project.tufts[0].points.push_back({12.0, 0.0, -10.0}); // as many as T_B of its fill
  project.tufts[0].keepOutside = kMargin;
  project.fills[1].keepOutside = kMargin;
  const Hairstyle before = expandHairstyle(project, head);
  const Project baked = bakeAllFills(project, head);
  EXPECT_EQ(baked.tufts[0], project.tufts[0]);
  const Hairstyle after = expandHairstyle(baked, head);
  ASSERT_EQ(after.tufts.size(), before.tufts.size());
  for (std::size_t i = 0; i < after.tufts.size(); ++i)
    EXPECT_EQ(after.tufts[i].points, before.tufts[i].points) << i;
}

TEST(KeepOutside, ProjectKeys) {
  Project project = test::twoFillProject();
  project.tufts[1].keepOutside = 0.25;
  project.fills[1].keepOutside = 0.0;
  const std::string text = serializeProject(project);
  EXPECT_NE(text.find("\"keepOutside\": 0.25"), std::string::npos);
  EXPECT_NE(text.find("\"keepOutside\": 0.0"), std::string::npos);
  const Project back = parseProject(text, "p");
  EXPECT_EQ(back, project);
  EXPECT_EQ(back.tufts[1].keepOutside, 0.25);
  EXPECT_FALSE(back.tufts[0].keepOutside.has_value());
  // Absent: not written, so a file without the option is exactly what it was.
  EXPECT_EQ(serializeProject(test::twoFillProject()).find("keepOutside"), std::string::npos);
  project.tufts[0].keepOutside = 10.5;
  try {
    validateProject(project, "p");
    ADD_FAILURE() << "a margin of 10.5 was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "p: tufts[0].keepOutside: 10.5 is outside 0..10");
  }
  project.tufts[0].keepOutside.reset();
  project.fills[0].keepOutside = -1.0;
  EXPECT_THROW(validateProject(project, "p"), InvalidInput);
}

} // namespace
} // namespace tuft
