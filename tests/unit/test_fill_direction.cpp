// Tests of a fill's direction (docs/generator.md, "Direction"): the span of eq. 1-3 measured
// counter-clockwise (the paper's rule, the default), clockwise or the shorter way; the roots
// of 4.1 it gives on a box head, worked out by hand; the face check of the span (eq. 8's face
// side); the preview of the span; and the project file's "direction" key.

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/fill.h"
#include "tuft/fill_span.h"
#include "tuft/head.h"
#include "tuft/project.h"

#include "fills.h"
#include "projects.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using tuft::FaceCrossing;
using tuft::Fill;
using tuft::FillDirection;
using tuft::FillSpan;
using tuft::HeadSurface;
using tuft::Project;
using tuft::ProjectSettings;
using tuft::Tuft;
using tuft::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A box head of half-size 10 around H = 0: the ray from H in direction v leaves it at
// 10 v / max(|v_x|, |v_y|, |v_z|), which gives every root by hand.
const HeadSurface& boxHead() {
  static const HeadSurface head(tuft::test::box(Vec3(-10.0), Vec3(10.0)));
  return head;
}
Vec3 boxExit(const Vec3& v) {
  return 10.0 * v / std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// A three-point tuft from `root` (on the box), straight out along x and y and down.
Tuft boxTuft(std::int32_t id, const Vec3& root) {
  Tuft t;
  t.id = id;
  t.points = {root, root * 1.1 - Vec3(0, 0, 1), root * 1.2 - Vec3(0, 0, 3)};
  return t;
}

Fill fillBetween(std::int32_t start, std::int32_t end, int mW, FillDirection direction) {
  Fill f;
  f.id = 1;
  f.start = start;
  f.end = end;
  f.mW = mW;
  f.direction = direction;
  return f;
}

FillSpan span(double alpha, double beta) {
  FillSpan s;
  s.alpha = alpha;
  s.beta = beta;
  return s;
}

} // namespace

// --- eq. 1-3 in each direction ------------------------------------------------------------

TEST(FillDirection, SpanOfAQuarterEachWay) {
  // A = (10,0,0), B = (0,-10,0): counter-clockwise 3/2 pi (test_fill.cpp's case), clockwise
  // -pi/2 with gamma = arccos(cos 0 cos(pi/2)) = pi/2, e = 10 pi/2 = 15.7079633,
  // N = floor(0.4 e) = floor(6.2832) = 6 at mW = 100.
  const FillSpan ccw = tuft::fillSpan({10, 0, 0}, {0, -10, 0}, false, 100, 0.4);
  const FillSpan cw =
      tuft::fillSpan({10, 0, 0}, {0, -10, 0}, false, 100, 0.4, FillDirection::Clockwise);
  const FillSpan shorter =
      tuft::fillSpan({10, 0, 0}, {0, -10, 0}, false, 100, 0.4, FillDirection::Shorter);
  EXPECT_NEAR(ccw.alpha, 3 * kPi / 2, 1e-12);
  EXPECT_EQ(ccw.count, 18);
  EXPECT_NEAR(cw.alpha, -kPi / 2, 1e-12);
  EXPECT_NEAR(cw.gamma, kPi / 2, 1e-12);
  EXPECT_NEAR(cw.e, 15.7079632679, 1e-9);
  EXPECT_EQ(cw.count, 6);
  // The shorter way is the clockwise quarter, to the last bit.
  EXPECT_EQ(shorter.alpha, cw.alpha);
  EXPECT_EQ(shorter.gamma, cw.gamma);
  EXPECT_EQ(shorter.count, cw.count);

  // A = (10,0,0), B = (0,10,0): counter-clockwise pi/2 is already the shorter way; clockwise
  // is -3/2 pi with gamma = 2 pi - arccos(cos(3/2 pi)) = 3/2 pi, e = 47.1238898, N = 18.
  const FillSpan up =
      tuft::fillSpan({10, 0, 0}, {0, 10, 0}, false, 100, 0.4, FillDirection::Shorter);
  EXPECT_NEAR(up.alpha, kPi / 2, 1e-12);
  EXPECT_EQ(up.count, 6);
  const FillSpan round =
      tuft::fillSpan({10, 0, 0}, {0, 10, 0}, false, 100, 0.4, FillDirection::Clockwise);
  EXPECT_NEAR(round.alpha, -3 * kPi / 2, 1e-12);
  EXPECT_NEAR(round.gamma, 3 * kPi / 2, 1e-12);
  EXPECT_EQ(round.count, 18);
}

TEST(FillDirection, CounterClockwiseIsThePapersSpanBitForBit) {
  const Vec3 a(9.5 * std::cos(0.3), 9.5 * std::sin(0.3), 1.2), b(-3.0, -8.0, -2.5);
  for (int mW : {1, 42, 100}) {
    const FillSpan paper = tuft::fillSpan(a, b, false, mW, 0.4);
    const FillSpan ccw = tuft::fillSpan(a, b, false, mW, 0.4, FillDirection::CounterClockwise);
    EXPECT_EQ(paper.alpha, ccw.alpha);
    EXPECT_EQ(paper.beta, ccw.beta);
    EXPECT_EQ(paper.gamma, ccw.gamma);
    EXPECT_EQ(paper.e, ccw.e);
    EXPECT_EQ(paper.count, ccw.count);
  }
}

TEST(FillDirection, TiesSameAzimuthAndFullCircles) {
  // Half way round both ways: the shorter way keeps the paper's counter-clockwise.
  EXPECT_NEAR(
      tuft::fillSpan({10, 0, 0}, {-10, 0, 0}, false, 100, 0.4, FillDirection::Shorter).alpha, kPi,
      1e-12);
  // The same azimuth (one root above the other) does not go round either way.
  for (FillDirection d :
       {FillDirection::CounterClockwise, FillDirection::Clockwise, FillDirection::Shorter})
    EXPECT_EQ(tuft::fillSpan({10, 0, 0}, {8, 0, 6}, false, 100, 0.4, d).alpha, 0.0);
  // The same tuft: once around, clockwise the other way, the same count (2 pi 9.5 0.4 = 23.9).
  const Vec3 a(9.5, 0, 0);
  EXPECT_EQ(tuft::fillSpan(a, a, true, 100, 0.4, FillDirection::Clockwise).alpha, -2 * kPi);
  EXPECT_EQ(tuft::fillSpan(a, a, true, 100, 0.4, FillDirection::Clockwise).count, 23);
  EXPECT_EQ(tuft::fillSpan(a, a, true, 100, 0.4, FillDirection::Shorter).alpha, 2 * kPi);
}

// --- the roots of 4.1 on a box head ---------------------------------------------------------

TEST(FillDirection, ClockwiseRootsOnABox) {
  // A_1 = (10, 0, 2), B_1 = (0, 10, 2): both at elevation asin(2/sqrt(104)), beta = 0.
  // Clockwise alpha = -3/2 pi, gamma = 3/2 pi, e = sqrt(104) 3/2 pi = 48.0569, at mW = 15
  // N = floor(0.15 0.4 e) = floor(2.883) = 2; equal d: t = 1/3, 2/3, so the roots have
  // azimuths -pi/2 and -pi: on the faces y = -10 and x = -10 at height 2.
  const Tuft a = boxTuft(1, {10, 0, 2}), b = boxTuft(2, {0, 10, 2});
  const ProjectSettings settings;
  const tuft::FillResult cw = tuft::generateFill(fillBetween(1, 2, 15, FillDirection::Clockwise), a,
                                                 b, boxHead(), settings);
  ASSERT_EQ(cw.around.size(), 2u);
  EXPECT_NEAR(cw.span.alpha, -3 * kPi / 2, 1e-12);
  const Vec3 expected[] = {{0, -10, 2}, {-10, 0, 2}};
  for (int l = 0; l < 2; ++l) {
    const Vec3 root = cw.around[l].points[0];
    EXPECT_NEAR(root.x, expected[l].x, 1e-9) << "W" << l + 1;
    EXPECT_NEAR(root.y, expected[l].y, 1e-9) << "W" << l + 1;
    EXPECT_NEAR(root.z, expected[l].z, 1e-9) << "W" << l + 1;
  }
  // The paper's counter-clockwise quarter has e = sqrt(104) pi/2 = 16.019: N = floor(0.961) = 0.
  EXPECT_TRUE(tuft::generateFill(fillBetween(1, 2, 15, FillDirection::CounterClockwise), a, b,
                                 boxHead(), settings)
                  .around.empty());
}

TEST(FillDirection, ShorterWayRootsOnABox) {
  // A_1 = (10, 0, 2), B_1 = (0, -10, 2): counter-clockwise is 3/2 pi, so the shorter way is
  // clockwise, alpha = -pi/2: e = sqrt(104) pi/2 = 16.019, N = floor(0.4 e) = 6 at mW = 100,
  // t_l = l/7, azimuths -l pi/14; each root where the ray leaves the box.
  const Tuft a = boxTuft(1, {10, 0, 2}), b = boxTuft(2, {0, -10, 2});
  const tuft::FillResult made = tuft::generateFill(fillBetween(1, 2, 100, FillDirection::Shorter),
                                                   a, b, boxHead(), ProjectSettings());
  ASSERT_EQ(made.around.size(), 6u);
  const double phi = std::asin(2.0 / std::sqrt(104.0));
  for (int l = 1; l <= 6; ++l) {
    const Vec3 expected = boxExit(tuft::test::dir(-l * kPi / 14, phi));
    const Vec3 root = made.around[l - 1].points[0];
    EXPECT_NEAR(glm::length(root - expected), 0.0, 1e-9) << "W" << l;
  }
  // The first is on the face x = 10: (10, 10 tan(-pi/14), 2 / cos(pi/14)).
  EXPECT_NEAR(made.around[0].points[0].y, 10 * std::tan(-kPi / 14), 1e-9);
  EXPECT_NEAR(made.around[0].points[0].z, 2 / std::cos(kPi / 14), 1e-9);
  // Counter-clockwise the same two tufts fill the three quarters behind: N = 19.
  EXPECT_EQ(tuft::generateFill(fillBetween(1, 2, 100, FillDirection::CounterClockwise), a, b,
                               boxHead(), ProjectSettings())
                .around.size(),
            19u);
}

TEST(FillDirection, ClockwiseFromAToBCoversCounterClockwiseFromBToA) {
  // Equal d: t_l = l/(N+1), so W_l of the clockwise fill from A to B is W_(N+1-l) of the
  // counter-clockwise fill from B to A, root for root.
  const Tuft a = tuft::test::hangingTuft(1, 0.0, 0.3), b = tuft::test::hangingTuft(2, 1.2, 0.3);
  const ProjectSettings settings;
  const tuft::FillResult cw = tuft::generateFill(fillBetween(1, 2, 60, FillDirection::Clockwise), a,
                                                 b, tuft::test::sphereHead(), settings);
  const tuft::FillResult back =
      tuft::generateFill(fillBetween(2, 1, 60, FillDirection::CounterClockwise), b, a,
                         tuft::test::sphereHead(), settings);
  ASSERT_EQ(cw.around.size(), back.around.size());
  ASSERT_GE(cw.around.size(), 10u);
  const std::size_t n = cw.around.size();
  for (std::size_t l = 0; l < n; ++l)
    EXPECT_NEAR(glm::length(cw.around[l].points[0] - back.around[n - 1 - l].points[0]), 0.0, 1e-9)
        << "W" << l + 1;
}

// --- the face side of eq. 8 -----------------------------------------------------------------

TEST(FillDirection, FaceCrossingOfSpans) {
  // A side lock (azimuth -25 deg, elevation 20) to the back (90 deg, 25): counter-clockwise
  // over the back, clockwise across the whole face side (-150..-30) at 20 to 25 degrees up.
  const double side = -25 * kDeg;
  FaceCrossing f = tuft::spanFaceCrossing(side, 20 * kDeg, span(115 * kDeg, 5 * kDeg), false);
  EXPECT_FALSE(f.any());
  f = tuft::spanFaceCrossing(side, 20 * kDeg, span(-245 * kDeg, 5 * kDeg), false);
  EXPECT_TRUE(f.acrossFace);
  EXPECT_FALSE(f.belowHairline);
  // The sample's side locks (-25 and -155 deg, the back counter-clockwise) miss the face side;
  // the fringe (-138 to -42 deg at 62 up) lies inside it, high above the hairline.
  EXPECT_FALSE(tuft::spanFaceCrossing(side, 20 * kDeg, span(230 * kDeg, 0), false).any());
  EXPECT_FALSE(tuft::spanFaceCrossing(-138 * kDeg, 62 * kDeg, span(96 * kDeg, 0), false).any());
  // Inside the face side, going down through phi = 0: below the hairline of eq. 8.
  f = tuft::spanFaceCrossing(-100 * kDeg, 10 * kDeg, span(20 * kDeg, -20 * kDeg), false);
  EXPECT_TRUE(f.belowHairline);
  EXPECT_FALSE(f.acrossFace);
  // Ending exactly on phi = 0 from above is not below it; a span at phi = 0 is.
  EXPECT_FALSE(
      tuft::spanFaceCrossing(-100 * kDeg, 10 * kDeg, span(20 * kDeg, -10 * kDeg), false).any());
  EXPECT_TRUE(tuft::spanFaceCrossing(-100 * kDeg, 0, span(20 * kDeg, 0), false).belowHairline);
  // Once around: never "across" (the user asked for it), but below the hairline when low.
  EXPECT_FALSE(tuft::spanFaceCrossing(90 * kDeg, 84 * kDeg, span(2 * kPi, 0), true).any());
  f = tuft::spanFaceCrossing(90 * kDeg, -0.2, span(-2 * kPi, 0), true);
  EXPECT_TRUE(f.belowHairline);
  EXPECT_FALSE(f.acrossFace);
  // The face side repeats every 2 pi: a span from 170 deg turning +200 deg passes it again
  // at 210..330 deg (-150..-30), at elevation -0.1 all along.
  EXPECT_TRUE(tuft::spanFaceCrossing(170 * kDeg, -0.1, span(200 * kDeg, 0), false).belowHairline);
  EXPECT_EQ(tuft::describeFaceCrossing(FaceCrossing{}), "");
}

TEST(FillDirection, PreviewOfTheSpanOnABox) {
  // The clockwise fill of ClockwiseRootsOnABox: its roots are generateFill's; the arc runs at
  // elevation asin(2/sqrt(104)) from azimuth 0 to -3/2 pi, at t = 0, 1/3, 2/3, 1 on the faces
  // x = 10, y = -10, x = -10, y = 10.
  const Tuft a = boxTuft(1, {10, 0, 2}), b = boxTuft(2, {0, 10, 2});
  const Fill fill = fillBetween(1, 2, 15, FillDirection::Clockwise);
  const tuft::FillSpanPreview preview =
      tuft::previewFillSpan(fill, a, b, boxHead(), ProjectSettings(), 4);
  EXPECT_EQ(preview.refused, "");
  const tuft::FillResult made = tuft::generateFill(fill, a, b, boxHead(), ProjectSettings());
  ASSERT_EQ(preview.roots.size(), made.around.size() + made.crown.size() + made.neck.size());
  EXPECT_EQ(preview.roots[0], made.around[0].points[0]);
  EXPECT_EQ(preview.roots[1], made.around[1].points[0]);
  const std::vector<Vec3> arc = {{10, 0, 2}, {0, -10, 2}, {-10, 0, 2}, {0, 10, 2}};
  ASSERT_EQ(preview.arc.size(), arc.size());
  for (std::size_t i = 0; i < arc.size(); ++i)
    EXPECT_NEAR(glm::length(preview.arc[i] - arc[i]), 0.0, 1e-9) << i;
  // The span runs at elevation 11 deg across the face side (-150..-30 deg): flagged.
  EXPECT_TRUE(preview.face.acrossFace);
  EXPECT_FALSE(preview.face.belowHairline);
  EXPECT_NE(tuft::describeFaceCrossing(preview.face), "");
  // Counter-clockwise (the back): nothing to flag.
  Fill ccw = fill;
  ccw.direction = FillDirection::CounterClockwise;
  EXPECT_FALSE(tuft::previewFillSpan(ccw, a, b, boxHead(), ProjectSettings()).face.any());
}

TEST(FillDirection, PreviewOfARefusedFillKeepsItsArc) {
  Tuft a = boxTuft(1, {10, 0, 2}), b = boxTuft(2, {0, 10, 2});
  b.points.pop_back(); // 3 and 2 points
  const tuft::FillSpanPreview preview = tuft::previewFillSpan(
      fillBetween(1, 2, 15, FillDirection::Clockwise), a, b, boxHead(), ProjectSettings(), 4);
  EXPECT_EQ(preview.refused, "T_A (tuft 1) has 3 control points, T_B (tuft 2) has 2; give them "
                             "the same number or set resample");
  EXPECT_TRUE(preview.roots.empty());
  ASSERT_EQ(preview.arc.size(), 4u);
  EXPECT_NEAR(glm::length(preview.arc[2] - Vec3(-10, 0, 2)), 0.0, 1e-9);
  EXPECT_TRUE(preview.face.acrossFace);
}

// --- the project file -----------------------------------------------------------------------

TEST(FillDirection, ProjectFileKey) {
  using tuft::test::message;
  using tuft::test::parseError;
  using tuft::test::validJson;
  // Absent: the paper's rule, and not written back, so existing files stay byte for byte.
  const Project plain = tuft::parseProject(validJson().dump(), "x.tuft.json");
  EXPECT_EQ(plain.fills[0].direction, FillDirection::CounterClockwise);
  EXPECT_EQ(tuft::serializeProject(plain).find("direction"), std::string::npos);
  for (const char* name : {"clockwise", "shorter", "counterclockwise"}) {
    tuft::test::Json json = validJson();
    json["fills"][0]["direction"] = name;
    const Project read = tuft::parseProject(json.dump(), "x.tuft.json");
    EXPECT_EQ(tuft::fillDirectionName(read.fills[0].direction), std::string(name));
    // Written back only away from the default; the round trip gives the same project.
    EXPECT_EQ(tuft::parseProject(tuft::serializeProject(read), "x.tuft.json"), read);
    EXPECT_EQ(tuft::serializeProject(read).find("\"direction\"") != std::string::npos,
              std::string(name) != "counterclockwise");
  }
  tuft::test::Json bad = validJson();
  bad["fills"][0]["direction"] = "widdershins";
  EXPECT_EQ(parseError(bad),
            message("fills[0].direction",
                    "expected \"counterclockwise\", \"clockwise\" or \"shorter\", got "
                    "\"widdershins\""));
  bad["fills"][0]["direction"] = 1;
  EXPECT_EQ(parseError(bad), message("fills[0].direction", "expected \"counterclockwise\", "
                                                           "\"clockwise\" or \"shorter\", got 1"));
  // In memory (an editor's project): the same rule, through validateProject.
  Project odd = tuft::test::validProject();
  odd.fills[0].direction = static_cast<FillDirection>(7);
  EXPECT_EQ(tuft::test::validateError(odd),
            message("fills[0].direction", "not a known fill direction"));
}

TEST(FillDirection, UpdateFillChangesOnlyTheDirection) {
  const Project project = tuft::test::twoFillProject();
  Fill changed = project.fills[0];
  changed.direction = FillDirection::Shorter;
  const Project edited = tuft::updateFill(project, changed);
  EXPECT_EQ(edited.fills[0].direction, FillDirection::Shorter);
  Project expected = project;
  expected.fills[0].direction = FillDirection::Shorter;
  EXPECT_EQ(edited, expected);
  EXPECT_FALSE(edited == project); // Fill's == sees the direction
}
