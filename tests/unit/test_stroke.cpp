// The stroke (paper 3.1, docs/method.md): P_0, interpolation of every point, C1 joints, arc length.
#include "tuft/error.h"
#include "tuft/stroke.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace tuft;

namespace {

constexpr double kPi = 3.14159265358979323846;

const std::vector<Vec3> kHairpin = {{0, 0, 10}, {3, 0, 9}, {4, 0, 5}, {3.2, 0, 2}, {2.8, 0, 2.05}};
const Vec3 kH{0, 0, 0};

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(Stroke, BuriedRootMovesDistanceFTowardsH) {
  // Root 10 above H, f = 1.5: P_0 is 8.5 above H.
  expectNear(buriedRoot({0, 0, 10}, kH, 1.5), {0, 0, 8.5}, 1e-15);
  // A 3-4-5 direction: P_0 = S_1 + f (H - S_1)/5.
  expectNear(buriedRoot({3, 4, 0}, {0, 0, 0}, 1.0), {3 - 0.6, 4 - 0.8, 0}, 1e-15);
  EXPECT_THROW(buriedRoot({1, 2, 3}, {1, 2, 3}, 1.0), InvalidInput);
}

TEST(Stroke, StartsAtP0AndPassesThroughEveryControlPoint) {
  const Stroke s = makeStroke(kHairpin, kH, 1.0);
  ASSERT_EQ(s.points.size(), kHairpin.size() + 1);
  ASSERT_EQ(s.segments.size(), kHairpin.size());
  expectNear(s.points[0], {0, 0, 9}, 1e-15);
  expectNear(strokePoint(s, s.parameterBegin()), {0, 0, 9}, 1e-12);
  for (std::size_t i = 0; i < kHairpin.size(); ++i)
    expectNear(strokePoint(s, s.knots[i + 1]), kHairpin[i], 1e-9);
}

TEST(Stroke, CentripetalKnots) {
  // Chords 1 and 4 from (0,0,0): knots 0, 1, 1 + 2.
  const Stroke s = makeCurve({{0, 0, 0}, {1, 0, 0}, {1, 4, 0}});
  ASSERT_EQ(s.knots.size(), 3u);
  EXPECT_DOUBLE_EQ(s.knots[0], 0.0);
  EXPECT_DOUBLE_EQ(s.knots[1], 1.0);
  EXPECT_DOUBLE_EQ(s.knots[2], 3.0);
}

TEST(Stroke, C1AtTheJoints) {
  const Stroke s = makeStroke(kHairpin, kH, 1.0);
  for (std::size_t i = 1; i + 1 < s.knots.size(); ++i) {
    const double t = s.knots[i];
    // Evaluate each side's own segment at its end: derivative of segment i-1 at u = 1 and of
    // segment i at u = 0, both with respect to the global parameter.
    const auto& left = s.segments[i - 1];
    const auto& right = s.segments[i];
    const Vec3 dl = 3.0 * (left[3] - left[2]) / (s.knots[i] - s.knots[i - 1]);
    const Vec3 dr = 3.0 * (right[1] - right[0]) / (s.knots[i + 1] - s.knots[i]);
    expectNear(dl, dr, 1e-12);
    expectNear(left[3], right[0], 0.0);
    // And just either side of the joint through the public evaluator.
    expectNear(strokeDerivative(s, t - 1e-9), strokeDerivative(s, t + 1e-9), 1e-6);
  }
}

TEST(Stroke, CatmullRomTangentOfEvenlySpacedCollinearPoints) {
  // Points on a line with equal chords: the tangent is the chord over the knot step, and the
  // curve is the straight line traversed at constant speed.
  const Stroke s = makeCurve({{0, 0, 0}, {4, 0, 0}, {8, 0, 0}, {12, 0, 0}});
  for (double t = 0; t <= s.parameterEnd(); t += 0.37) {
    const Vec3 p = strokePoint(s, t);
    EXPECT_NEAR(p.x, 2.0 * t, 1e-12); // sqrt(4) = 2 per knot step, 4 units per step
    EXPECT_NEAR(p.y, 0.0, 1e-15);
    expectNear(strokeDerivative(s, t), {2, 0, 0}, 1e-12);
  }
}

TEST(Stroke, BezierInnerPointsAreOneThirdOfTheScaledTangent) {
  const Stroke s = makeCurve({{0, 0, 0}, {1, 0, 0}, {1, 4, 0}});
  // Knots 0, 1, 3. Tangent at P_1: (h1 d0 + h0 d1)/(h0 + h1) with h0 = 1, h1 = 2,
  // d0 = (1,0,0)/1, d1 = (0,4,0)/2 = (0,2,0): (2*(1,0,0) + 1*(0,2,0))/3 = (2/3, 2/3, 0).
  // Segment 0 (h = 1): B2 = P_1 - T_1/3 = (1 - 2/9, -2/9, 0).
  expectNear(s.segments[0][2], {1 - 2.0 / 9, -2.0 / 9, 0}, 1e-15);
  // Segment 1 (h = 2): B1 = P_1 + 2 T_1/3 = (1 + 4/9, 4/9, 0).
  expectNear(s.segments[1][1], {1 + 4.0 / 9, 4.0 / 9, 0}, 1e-15);
  // End tangent at P_0: the quadratic's derivative d0 - h0 (d1 - d0)/(h0 + h1)
  // = (1,0,0) - ((0,2,0) - (1,0,0))/3 = (4/3, -2/3, 0), so B1 = P_0 + T_0/3 = (4/9, -2/9, 0).
  expectNear(s.segments[0][1], {4.0 / 9, -2.0 / 9, 0}, 1e-15);
  // At P_2: d1 + h1 (d1 - d0)/(h0 + h1) = (0,2,0) + 2((0,2,0) - (1,0,0))/3 = (-2/3, 10/3, 0);
  // B2 = P_2 - 2 T_2/3 = (1 + 4/9, 4 - 20/9, 0).
  expectNear(s.segments[1][2], {1 + 4.0 / 9, 4 - 20.0 / 9, 0}, 1e-15);
}

TEST(Stroke, ArcLengthOfAStraightStroke) {
  const Stroke s = makeCurve({{0, 0, 0}, {4, 0, 0}, {8, 0, 0}, {12, 0, 0}});
  EXPECT_NEAR(strokeLength(s), 12.0, 1e-12);
  EXPECT_NEAR(strokeLength(s, 1.0, 3.0), 4.0, 1e-12); // x = 2t
  EXPECT_NEAR(parameterAtLength(s, 5.0), 2.5, 1e-12);
}

TEST(Stroke, ArcLengthMatchesAFinePolyline) {
  const Stroke s = makeStroke(kHairpin, kH, 1.0);
  double polyline = 0.0;
  const int n = 200000;
  Vec3 previous = strokePoint(s, s.parameterBegin());
  for (int i = 1; i <= n; ++i) {
    const Vec3 p =
        strokePoint(s, s.parameterBegin() + (s.parameterEnd() - s.parameterBegin()) * i / n);
    polyline += glm::length(p - previous);
    previous = p;
  }
  // The polyline is shorter by O(1/n^2): within 1e-7 at n = 2e5 for this stroke.
  EXPECT_NEAR(strokeLength(s), polyline, 1e-7);
  // parameterAtLength inverts strokeLength.
  for (double fraction : {0.1, 0.33, 0.5, 0.9}) {
    const double target = fraction * strokeLength(s);
    EXPECT_NEAR(strokeLength(s, s.parameterBegin(), parameterAtLength(s, target)), target, 1e-10);
  }
}

TEST(Stroke, QuarterCircleIsCloseToTheCircle) {
  // Many points on a circle of radius 5: the curve stays within 1e-4 of it.
  std::vector<Vec3> points;
  for (int i = 0; i <= 12; ++i) {
    const double a = 0.5 * kPi * i / 12;
    points.push_back({5 * std::cos(a), 5 * std::sin(a), 0});
  }
  const Stroke s = makeCurve(points);
  for (double t = s.parameterBegin(); t <= s.parameterEnd(); t += 0.01)
    EXPECT_NEAR(glm::length(strokePoint(s, t)), 5.0, 2e-4);
  EXPECT_NEAR(strokeLength(s), 2.5 * kPi, 1e-4);
}

TEST(Stroke, RejectsTooFewAndCoincidentPoints) {
  EXPECT_THROW(makeStroke({{0, 0, 10}}, kH, 1.0), InvalidInput);
  try {
    makeCurve({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "point 2 coincides with the previous point");
  }
}
