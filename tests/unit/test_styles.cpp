// Tuft styles (docs/styles.md): the profile curve, the cross-section presets, twist and curl,
// their checks and their interpolation (eq. 4). On the swept mesh: test_styled_sweep.cpp;
// through the generator and the project: test_styled_fills.cpp.
#include "tuft/cross_section.h"
#include "tuft/curl.h"
#include "tuft/error.h"
#include "tuft/profile.h"
#include "tuft/style.h"

#include "messages.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace tuft;

using tuft::test::invalidInputMessage;

namespace {

constexpr double kPi = 3.14159265358979323846;

} // namespace

// --- the profile curve ---------------------------------------------------------------------

TEST(ProfileCurve, PassesThroughItsValuesAndIsZeroAtBothEnds) {
  const std::vector<double> values = {0.3, 1.0, 0.6, 0.65};
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_DOUBLE_EQ(curvePosition(i, values.size()), (i + 1) / 5.0);
    EXPECT_NEAR(curveDiameter(values, curvePosition(i, values.size()), 2.0), 2.0 * values[i],
                1e-15);
  }
  EXPECT_EQ(curveDiameter(values, 0.0, 2.0), 0.0);
  EXPECT_EQ(curveDiameter(values, 1.0, 2.0), 0.0);
  EXPECT_EQ(curveDiameter(values, -0.5, 2.0), 0.0);
  EXPECT_EQ(curveDiameter(values, std::nan(""), 2.0), 0.0);
  EXPECT_EQ(curveDiameter({}, 0.5, 2.0), 0.0);
  // Through the generic entry point, Curve reads the values and the others ignore them.
  EXPECT_NEAR(profileDiameter(ProfileShape::Curve, values, 0.4, 2.0, 0.5), 2.0, 1e-15);
  EXPECT_EQ(profileDiameter(ProfileShape::Smooth, values, 0.4, 2.0, 0.5),
            profileDiameter(ProfileShape::Smooth, 0.4, 2.0, 0.5));
}

TEST(ProfileCurve, HandComputedHermitePieces) {
  // One value v = 0.8 at s = 1/2. Knot tangents per piece (h = 1/2): the middle one is 0 (a
  // maximum); the root's three-point estimate (3 d0 - d1)/2 with secants d0 = 0.8, d1 = -0.8 is
  // 1.6. So on [0, 1/2] with t = 2s: y = (t^3 - 2t^2 + t) 1.6 + (-2t^3 + 3t^2) 0.8, and at
  // s = 1/4 (t = 1/2): 0.375 * 1.6 / 2 ... = 0.125 * 1.6 + 0.5 * 0.8 = 0.6.
  const std::vector<double> one = {0.8};
  EXPECT_NEAR(curveDiameter(one, 0.25, 1.0), 0.6, 1e-15);
  EXPECT_NEAR(curveDiameter(one, 0.75, 1.0), 0.6, 1e-15); // mirrored
  // Slope at the root: 1.6 per piece = 3.2 per unit s; at the top 0.
  EXPECT_NEAR(curveSlope(one, 0.0, 1.0), 3.2, 1e-14);
  EXPECT_NEAR(curveSlope(one, 0.5, 1.0), 0.0, 1e-14);
  EXPECT_NEAR(curveSlope(one, 1.0, 1.0), -3.2, 1e-14);
  // A steep first rise is limited: values 0.1, 1.0 give d0 = 0.1, d1 = 0.9, so the three-point
  // estimate (0.3 - 0.9)/2 < 0 is set to 0 (else the curve would dip below 0 at the root).
  EXPECT_NEAR(curveSlope({0.1, 1.0}, 0.0, 1.0), 0.0, 1e-15);
  // Inside, the harmonic mean of the neighbouring secants: values 0.2, 0.6, 1.0 (rising by
  // 0.2, 0.4, 0.4): at s = 1/4 the tangent is 2 * 0.2 * 0.4 / 0.6 = 0.2667 per piece.
  EXPECT_NEAR(curveSlope({0.2, 0.6, 1.0}, 0.25, 1.0), 4.0 * 2 * 0.2 * 0.4 / 0.6, 1e-14);
}

TEST(ProfileCurve, NeverOvershootsNorGoesNegativeAndIsC1) {
  const std::vector<std::vector<double>> curves = {{1.0},
                                                   {0.05, 1.0, 0.05},
                                                   {1.0, 0.1, 1.0},
                                                   {0.3, 1.0, 0.6, 0.65},
                                                   {1.0, 1.0, 1.0, 1.0},
                                                   {0.01, 0.02, 1.0, 0.02, 0.01, 0.5}};
  for (const auto& values : curves) {
    const std::size_t n = values.size();
    double largest = 0.0;
    for (double v : values) largest = std::max(largest, v);
    for (int i = 1; i < 4000; ++i) {
      const double s = i / 4000.0;
      const double y = curveDiameter(values, s, 1.0);
      EXPECT_GT(y, 0.0) << s;
      EXPECT_LE(y, largest + 1e-15) << s;
      // Between two knots the curve stays between their values (monotone pieces).
      const auto k = std::size_t(s * (n + 1));
      const double a = k == 0 ? 0.0 : values[k - 1], b = k >= n ? 0.0 : values[k];
      EXPECT_GE(y, std::min(a, b) - 1e-15) << s;
      EXPECT_LE(y, std::max(a, b) + 1e-15) << s;
      // The slope is the derivative.
      const double h = 1e-6;
      if (s > h && s < 1 - h) {
        const double numeric =
            (curveDiameter(values, s + h, 1.0) - curveDiameter(values, s - h, 1.0)) / (2 * h);
        EXPECT_NEAR(curveSlope(values, s, 1.0), numeric, 1e-5 * (n + 1) * (n + 1)) << s;
      }
    }
    // C1 at the knots: the slope from both sides agrees.
    for (std::size_t i = 0; i < n; ++i) {
      const double x = curvePosition(i, n);
      EXPECT_NEAR(curveSlope(values, x - 1e-12, 1.0), curveSlope(values, x + 1e-12, 1.0), 1e-7);
    }
  }
}

TEST(ProfileCurve, ResamplingKeepsTheShape) {
  const std::vector<double> values = {0.3, 1.0, 0.6};
  // The same count gives the same values.
  const std::vector<double> same = resampleProfileCurve(values, 3);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(same[i], values[i], 1e-15);
  // More values lie on the old curve.
  const std::vector<double> more = resampleProfileCurve(values, 7);
  ASSERT_EQ(more.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_NEAR(more[i], curveDiameter(values, (i + 1) / 8.0, 1.0), 1e-15);
  EXPECT_NEAR(more[3], 1.0, 1e-15); // s = 1/2 was a value
  EXPECT_EQ(invalidInputMessage([&] { resampleProfileCurve(values, 17); }),
            "profile curve: 17 values is outside 1..16");
  EXPECT_EQ(invalidInputMessage([&] { resampleProfileCurve({}, 3); }),
            "profile curve: there are no values to resample");
}

// --- cross-sections ------------------------------------------------------------------------

TEST(CrossSection, NamesRoundTrip) {
  for (CrossSectionShape shape :
       {CrossSectionShape::Round, CrossSectionShape::Ellipse, CrossSectionShape::Triangle,
        CrossSectionShape::Diamond, CrossSectionShape::Crescent})
    EXPECT_EQ(crossSectionFromName(crossSectionName(shape)), shape);
  EXPECT_STREQ(crossSectionName(CrossSectionShape::Crescent), "crescent");
  EXPECT_FALSE(crossSectionFromName("Round"));
  EXPECT_FALSE(crossSectionFromName("square"));
}

TEST(CrossSection, ThicknessRatio) {
  EXPECT_DOUBLE_EQ(thicknessRatio(0.0), 1.0);
  EXPECT_DOUBLE_EQ(thicknessRatio(0.5), 0.55);
  EXPECT_DOUBLE_EQ(thicknessRatio(1.0), 0.1);
  EXPECT_DOUBLE_EQ(thicknessRatio(2.0), 0.1); // clamped
}

// Ring vertices at theta_j = 30 j degrees (12 sides), worked out by hand from each shape's
// definition (x along the frame normal, y along the binormal, unit radius).
TEST(CrossSection, RingPointsMatchTheirDefinitions) {
  const double r3 = std::sqrt(3.0);
  struct Expect {
    CrossSectionShape shape;
    double flatness;
    int j;
    double x, y;
  };
  const Expect cases[] = {
      // Round ignores flatness.
      {CrossSectionShape::Round, 0.7, 1, r3 / 2, 0.5},
      // Ellipse, a = 0.55: (0.55 cos t, sin t).
      {CrossSectionShape::Ellipse, 0.5, 0, 0.55, 0.0},
      {CrossSectionShape::Ellipse, 0.5, 1, 0.55 * r3 / 2, 0.5},
      {CrossSectionShape::Ellipse, 0.5, 3, 0.0, 1.0},
      {CrossSectionShape::Ellipse, 1.0, 6, -0.1, 0.0},
      // Triangle with circumradius 1, corners at 0, 120, 240 degrees: the side from (1, 0) to
      // (-1/2, r3/2) is x + r3 y = 1, met at 30 degrees in (1/2, 1/(2 r3)) and at 90 degrees in
      // (0, 1/r3); the side facing the scalp is x = -1/2.
      {CrossSectionShape::Triangle, 0.0, 0, 1.0, 0.0},
      {CrossSectionShape::Triangle, 0.0, 1, 0.5, 0.5 / r3},
      {CrossSectionShape::Triangle, 0.0, 3, 0.0, 1.0 / r3},
      {CrossSectionShape::Triangle, 0.0, 4, -0.5, r3 / 2},
      {CrossSectionShape::Triangle, 0.0, 6, -0.5, 0.0},
      {CrossSectionShape::Triangle, 0.5, 1, 0.55 * 0.5, 0.5 / r3}, // squashed along x
      // Diamond |x| + |y| = 1: at 30 degrees rho = 1 / (r3/2 + 1/2).
      {CrossSectionShape::Diamond, 0.0, 0, 1.0, 0.0},
      {CrossSectionShape::Diamond, 0.0, 1, (r3 / 2) / (r3 / 2 + 0.5), 0.5 / (r3 / 2 + 0.5)},
      {CrossSectionShape::Diamond, 0.0, 3, 0.0, 1.0},
      {CrossSectionShape::Diamond, 1.0, 6, -0.1, 0.0},
      // Crescent (a/2 cos t + 1/4 cos 2t, sin t) with a = 1: top (3/4, 0), horns (-1/4, +-1),
      // bottom (-1/4, 0); at 60 degrees (1/4 - 1/8, r3/2).
      {CrossSectionShape::Crescent, 0.0, 0, 0.75, 0.0},
      {CrossSectionShape::Crescent, 0.0, 2, 0.125, r3 / 2},
      {CrossSectionShape::Crescent, 0.0, 3, -0.25, 1.0},
      {CrossSectionShape::Crescent, 0.0, 6, -0.25, 0.0},
      {CrossSectionShape::Crescent, 0.0, 9, -0.25, -1.0},
      {CrossSectionShape::Crescent, 1.0, 0, 0.3, 0.0}, // a = 0.1: 0.05 + 0.25
  };
  for (const Expect& e : cases) {
    const CrossSectionRing ring = crossSectionRing(e.shape, e.flatness, 12);
    ASSERT_EQ(ring.points.size(), 12u);
    const Vec2 p = ring.points[std::size_t(e.j)];
    EXPECT_NEAR(p.x, e.x, 1e-15) << crossSectionName(e.shape) << " j " << e.j;
    EXPECT_NEAR(p.y, e.y, 1e-15) << crossSectionName(e.shape) << " j " << e.j;
  }
}

TEST(CrossSection, EveryRingSpansTheWidthAndIsSimpleAndCounterClockwise) {
  for (CrossSectionShape shape :
       {CrossSectionShape::Round, CrossSectionShape::Ellipse, CrossSectionShape::Triangle,
        CrossSectionShape::Diamond, CrossSectionShape::Crescent})
    for (double flatness : {0.0, 0.3, 0.8, 1.0})
      for (int sides : {3, 4, 5, 8, 12, 13, 32, 64}) {
        const CrossSectionRing ring = crossSectionRing(shape, flatness, sides);
        const std::size_t m = ring.points.size();
        ASSERT_EQ(m, std::size_t(sides));
        double area = 0.0, reach = 0.0;
        for (std::size_t j = 0; j < m; ++j) {
          const Vec2 a = ring.points[j], b = ring.points[(j + 1) % m];
          area += 0.5 * (a.x * b.y - a.y * b.x);
          reach = std::max(reach, glm::length(a));
          EXPECT_NEAR(glm::length(ring.normals[j]), 1.0, 1e-12);
          // Outward: the normal points away from the inside next to the vertex, i.e. against
          // the inward turn of the two edges there.
          const Vec2 prev = ring.points[(j + m - 1) % m];
          const Vec2 edge = b - prev;
          EXPECT_GT(ring.normals[j].x * edge.y - ring.normals[j].y * edge.x, 0.0);
          // No two edges that do not share a vertex cross.
          for (std::size_t k = j + 2; k < m; ++k) {
            if ((k + 1) % m == j) continue;
            const Vec2 c = ring.points[k], d = ring.points[(k + 1) % m];
            const auto side = [](Vec2 o, Vec2 p, Vec2 q) {
              return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
            };
            const bool crosses =
                side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
            EXPECT_FALSE(crosses) << crossSectionName(shape) << " " << flatness << " " << sides;
          }
        }
        EXPECT_GT(area, 0.0) << crossSectionName(shape); // counter-clockwise, like the circle
        EXPECT_DOUBLE_EQ(ring.reach, reach);
      }
}

TEST(CrossSection, NormalsBisectTheSidesAndFollowTheCurve) {
  // Many sides: close to the smooth ellipse's normal (cos t / a, sin t).
  const CrossSectionRing ring = crossSectionRing(CrossSectionShape::Ellipse, 0.6, 64);
  const double a = thicknessRatio(0.6);
  for (int j = 0; j < 64; ++j) {
    const double t = 2 * kPi * j / 64;
    const Vec2 exact = glm::normalize(Vec2(std::cos(t) / a, std::sin(t)));
    EXPECT_GT(glm::dot(ring.normals[std::size_t(j)], exact), std::cos(0.01)) << j;
  }
  // Few sides of a flat ribbon: the corner at theta = 72 degrees faces the end of the ribbon,
  // the bisector of its two sides (the smooth curve's normal there would point across it).
  const CrossSectionRing coarse = crossSectionRing(CrossSectionShape::Ellipse, 1.0, 5);
  const Vec2 p0 = coarse.points[0], p1 = coarse.points[1], p2 = coarse.points[2];
  const Vec2 n01 = glm::normalize(Vec2((p1 - p0).y, -(p1 - p0).x));
  const Vec2 n12 = glm::normalize(Vec2((p2 - p1).y, -(p2 - p1).x));
  const Vec2 bisector = glm::normalize(n01 + n12);
  EXPECT_NEAR(coarse.normals[1].x, bisector.x, 1e-15);
  EXPECT_NEAR(coarse.normals[1].y, bisector.y, 1e-15);
  EXPECT_GT(coarse.normals[1].y, 0.99);
  // A triangle's normal in the middle of a side is the side's normal.
  const CrossSectionRing tri = crossSectionRing(CrossSectionShape::Triangle, 0.0, 12);
  EXPECT_NEAR(tri.normals[6].x, -1.0, 1e-14);
  EXPECT_NEAR(tri.normals[6].y, 0.0, 1e-14);
  EXPECT_NEAR(tri.normals[1].x, 0.5, 1e-14);
  EXPECT_NEAR(tri.normals[1].y, std::sqrt(3.0) / 2, 1e-14);
  EXPECT_EQ(invalidInputMessage([] { crossSectionRing(CrossSectionShape::Round, 0, 2); }),
            "cross-section: sides 2 is outside 3..64");
}

// --- curl ------------------------------------------------------------------------------------

TEST(Curl, NamesAndActivity) {
  for (CurlKind kind : {CurlKind::None, CurlKind::Wave, CurlKind::Spiral})
    EXPECT_EQ(curlFromName(curlName(kind)), kind);
  EXPECT_FALSE(curlFromName("helix"));
  Curl c;
  EXPECT_FALSE(c.active());
  c.kind = CurlKind::Wave;
  c.amplitude = 1.0;
  EXPECT_FALSE(c.active()); // no turns
  c.turns = -2.0;
  EXPECT_TRUE(c.active());
  c.amplitude = 0.0;
  EXPECT_FALSE(c.active());
}

TEST(Curl, OffsetsFollowTheirDefinitions) {
  Curl spiral;
  spiral.kind = CurlKind::Spiral;
  spiral.amplitude = 1.0;
  spiral.turns = 2.0;
  // A quarter turn is u = 1/8 for two turns; the envelope is a smoothstep over the ramp.
  const double ramp = 1.0 / 8;
  EXPECT_EQ(curlEnvelope(0.0, ramp), 0.0);
  EXPECT_DOUBLE_EQ(curlEnvelope(1.0 / 16, ramp), 0.5);
  EXPECT_DOUBLE_EQ(curlEnvelope(1.0 / 32, ramp), 0.25 * 0.25 * 2.5);
  EXPECT_DOUBLE_EQ(curlEnvelope(1.0 / 8, ramp), 1.0);
  EXPECT_DOUBLE_EQ(curlEnvelope(0.7, ramp), 1.0);
  // The phase follows the integral of the envelope, E(u) = u - ramp/2 after the ramp and
  // ramp (x^3 - x^4/2) inside it (x = u / ramp), scaled so that the tip is at 2 pi turns.
  const double total = 1.0 - ramp / 2;
  EXPECT_DOUBLE_EQ(curlPhase(spiral, 1.0, ramp), 4 * kPi);
  EXPECT_DOUBLE_EQ(curlPhase(spiral, 0.5, ramp), 4 * kPi * (0.5 - ramp / 2) / total);
  EXPECT_DOUBLE_EQ(curlPhase(spiral, ramp / 2, ramp), 4 * kPi * ramp * (0.125 - 0.03125) / total);
  EXPECT_EQ(curlPhase(spiral, 0.0, ramp), 0.0);
  // u = 0.3: full amplitude 0.4 (world units).
  const double phi = 4 * kPi * (0.3 - ramp / 2) / total;
  const Vec2 s = curlOffset(spiral, 0.3, 0.4, ramp);
  EXPECT_NEAR(s.x, 0.4 * std::cos(phi), 1e-15);
  EXPECT_NEAR(s.y, 0.4 * std::sin(phi), 1e-15);
  EXPECT_NEAR(glm::length(s), 0.4, 1e-15);
  // Inside the ramp the radius is the envelope's.
  EXPECT_NEAR(glm::length(curlOffset(spiral, 1.0 / 16, 0.4, ramp)), 0.2, 1e-15);
  Curl wave = spiral;
  wave.kind = CurlKind::Wave;
  const Vec2 w = curlOffset(wave, 0.3, 0.4, ramp);
  EXPECT_EQ(w.x, 0.0);
  EXPECT_NEAR(w.y, 0.4 * std::sin(phi), 1e-15);
  // Negative turns wind the other way.
  Curl left = spiral;
  left.turns = -2.0;
  EXPECT_NEAR(curlOffset(left, 0.3, 0.4, ramp).y, -s.y, 1e-15);
  EXPECT_NEAR(curlOffset(left, 0.3, 0.4, ramp).x, s.x, 1e-15);
  // Before the start, and for an inactive curl, nothing moves.
  EXPECT_EQ(curlOffset(spiral, -0.1, 0.4, ramp), Vec2(0.0));
  EXPECT_EQ(curlOffset(Curl{}, 0.5, 0.4, ramp), Vec2(0.0));
}

TEST(Curl, RampIsAQuarterTurnOrLongerForWideCurls) {
  Curl c{CurlKind::Spiral, 1.0, 2.0, 0.0};
  // A small amplitude: a quarter turn (1/8 of two turns). sqrt(6 * 0.01 * 0.5 / 0.5) / 10 =
  // 0.0245 is shorter.
  EXPECT_DOUBLE_EQ(curlRamp(c, 0.01, 10.0, 0.5), 0.125);
  // A large one: sqrt(6 A reach / 0.5) / length = sqrt(6 * 1.5 * 0.5 / 0.5) / 10 = 0.3.
  EXPECT_DOUBLE_EQ(curlRamp(c, 1.5, 10.0, 0.5), 0.3);
  // Never more than the whole curl; less than a quarter turn ramps over all of it.
  EXPECT_DOUBLE_EQ(curlRamp(c, 100.0, 10.0, 0.5), 1.0);
  c.turns = 0.2;
  EXPECT_DOUBLE_EQ(curlRamp(c, 0.01, 10.0, 0.5), 1.0);
}

TEST(Curl, DerivativeIsTheDerivativeOfTheOffset) {
  for (CurlKind kind : {CurlKind::Wave, CurlKind::Spiral})
    for (double turns : {0.1, 1.0, -3.5})
      for (double ramp : {0.05, 0.3, 1.0}) {
        const Curl curl{kind, 1.0, turns, 0.2};
        for (int i = 1; i < 200; ++i) {
          const double u = i / 200.0, h = 1e-6;
          if (std::abs(u - ramp) < 2 * h) continue; // the envelope's second derivative jumps
          const Vec2 numeric =
              (curlOffset(curl, u + h, 0.7, ramp) - curlOffset(curl, u - h, 0.7, ramp)) / (2 * h);
          const Vec2 exact = curlOffsetDerivative(curl, u, 0.7, ramp);
          EXPECT_NEAR(exact.x, numeric.x, 1e-6 * (1 + std::abs(turns) * 30 + 1 / ramp)) << u;
          EXPECT_NEAR(exact.y, numeric.y, 1e-6 * (1 + std::abs(turns) * 30 + 1 / ramp)) << u;
        }
      }
}

TEST(Curl, SafeAmplitudeByHand) {
  Curl wave;
  wave.kind = CurlKind::Wave;
  wave.amplitude = 1.0;
  wave.turns = 2.0;
  // Over 10 units: w = 2 pi 2 / 10; reach 0.5 allows curvature 0.5 / 0.5 = 1, so A <= 1/w^2.
  const double w = 2 * kPi * 2 / 10;
  EXPECT_NEAR(safeCurlAmplitude(wave, 2.0, 10.0, 0.5), 1.0 / (w * w), 1e-15);
  EXPECT_NEAR(narrowCurlLimit(wave, 10.0, 0.5), 1.0 / (w * w), 1e-15);
  EXPECT_EQ(safeCurlAmplitude(wave, 0.3, 10.0, 0.5), 0.3);
  // A spiral with that rate never bends more than w/2 < 1: any amplitude is kept.
  Curl spiral = wave;
  spiral.kind = CurlKind::Spiral;
  EXPECT_EQ(safeCurlAmplitude(spiral, 2.0, 10.0, 0.5), 2.0);
  EXPECT_GT(narrowCurlLimit(spiral, 10.0, 0.5), 1e100);
  // Five turns over 10: w = pi > 2, the band of amplitudes bending more than c = 1 is
  // (1 -+ sqrt(1 - 4/pi^2)) / 2 = (0.114411, 0.885589). The turns lie 2 apart, more than 2.2
  // reaches (1.1), so a wide spiral above the band is kept; one inside it comes down to its
  // bottom.
  spiral.turns = 5.0;
  const double root = std::sqrt(1.0 - 4.0 / (kPi * kPi));
  EXPECT_NEAR((1 - root) / 2, 0.114411, 1e-6);
  EXPECT_NEAR(narrowCurlLimit(spiral, 10.0, 0.5), (1 - root) / 2, 1e-15);
  EXPECT_EQ(safeCurlAmplitude(spiral, 0.05, 10.0, 0.5), 0.05);
  EXPECT_NEAR(safeCurlAmplitude(spiral, 0.5, 10.0, 0.5), (1 - root) / 2, 1e-15);
  EXPECT_EQ(safeCurlAmplitude(spiral, 1.0, 10.0, 0.5), 1.0);
  // With reach 1 the turns (2 apart) are closer than 2.2 reaches: even a wide one comes down.
  const double root1 = std::sqrt(1.0 - 1.0 / (kPi * kPi));
  EXPECT_NEAR(safeCurlAmplitude(spiral, 3.0, 10.0, 1.0), 1 - root1, 1e-15);
  // Nothing to curl.
  EXPECT_EQ(safeCurlAmplitude(Curl{}, 3.0, 10.0, 1.0), 0.0);
}

// --- styles ----------------------------------------------------------------------------------

TEST(Style, DefaultIsPlain) {
  TuftStyle style;
  EXPECT_TRUE(style.plain());
  style.flatness = 0.5; // Round ignores it
  EXPECT_TRUE(style.plain());
  style.shape = CrossSectionShape::Ellipse;
  EXPECT_FALSE(style.plain());
  style = {};
  style.twist = -1.0;
  EXPECT_FALSE(style.plain());
  style = {};
  style.curl.kind = CurlKind::Spiral;
  EXPECT_TRUE(style.plain()); // an inactive curl
  style.curl.amplitude = 1.0;
  style.curl.turns = 1.0;
  EXPECT_FALSE(style.plain());
}

TEST(Style, CheckGivesItsMessages) {
  const auto check = [](auto change) {
    TuftStyle style;
    change(style);
    return invalidInputMessage([&] { checkStyle(style, "tuft 4"); });
  };
  EXPECT_EQ(check([](TuftStyle&) {}), "");
  EXPECT_EQ(check([](TuftStyle& s) { s.flatness = 1.5; }), "tuft 4: flatness 1.5 is outside 0..1");
  EXPECT_EQ(check([](TuftStyle& s) { s.flatness = -0.25; }),
            "tuft 4: flatness -0.25 is outside 0..1");
  EXPECT_EQ(check([](TuftStyle& s) { s.twist = 3600.5; }),
            "tuft 4: twist 3600.5 is outside -3600..3600");
  EXPECT_EQ(check([](TuftStyle& s) { s.twist = std::nan(""); }),
            "tuft 4: twist is not a finite number");
  EXPECT_EQ(check([](TuftStyle& s) { s.curl.amplitude = 11; }),
            "tuft 4: curl amplitude 11 is outside 0..10");
  EXPECT_EQ(check([](TuftStyle& s) { s.curl.turns = -21; }),
            "tuft 4: curl turns -21 is outside -20..20");
  EXPECT_EQ(check([](TuftStyle& s) { s.curl.start = 1.0; }),
            "tuft 4: curl start 1 is outside [0, 1) (the curl would have no length)");
  EXPECT_EQ(check([](TuftStyle& s) { s.curl.start = -0.1; }),
            "tuft 4: curl start -0.10000000000000001 is outside [0, 1)");
  EXPECT_EQ(check([](TuftStyle& s) { s.shape = static_cast<CrossSectionShape>(9); }),
            "tuft 4: not a known cross-section shape");
  EXPECT_EQ(check([](TuftStyle& s) { s.curl.kind = static_cast<CurlKind>(9); }),
            "tuft 4: not a known curl kind");
  EXPECT_EQ(check([](TuftStyle& s) { s.twist = -3600; }), "");
}

TEST(Style, InterpolationLikeEquationFour) {
  TuftStyle a, b;
  a.shape = CrossSectionShape::Triangle;
  a.flatness = 0.2;
  a.twist = -90;
  a.curl = {CurlKind::Spiral, 1.0, 2.0, 0.5};
  b.shape = CrossSectionShape::Diamond;
  b.flatness = 0.6;
  b.twist = 270;
  b.curl = {CurlKind::Wave, 3.0, 4.0, 0.0};
  const TuftStyle m = interpolateStyle(a, b, 0.25);
  EXPECT_EQ(m.shape, CrossSectionShape::Triangle); // T_A's preset
  EXPECT_DOUBLE_EQ(m.flatness, 0.3);
  EXPECT_DOUBLE_EQ(m.twist, 0.0);
  EXPECT_EQ(m.curl.kind, CurlKind::Spiral); // T_A's kind
  EXPECT_DOUBLE_EQ(m.curl.amplitude, 1.5);
  EXPECT_DOUBLE_EQ(m.curl.turns, 2.5);
  EXPECT_DOUBLE_EQ(m.curl.start, 0.375);
  // Round and ellipse are one family: a round side counts as flatness 0.
  TuftStyle round, flat;
  round.flatness = 0.9; // stored, but a round tuft is round
  flat.shape = CrossSectionShape::Ellipse;
  flat.flatness = 0.8;
  const TuftStyle r = interpolateStyle(round, flat, 0.25);
  EXPECT_EQ(r.shape, CrossSectionShape::Ellipse);
  EXPECT_DOUBLE_EQ(r.flatness, 0.2);
  EXPECT_EQ(interpolateStyle(flat, round, 0.25).shape, CrossSectionShape::Ellipse);
  EXPECT_DOUBLE_EQ(interpolateStyle(flat, round, 0.25).flatness, 0.6);
  EXPECT_EQ(interpolateStyle(round, round, 0.5).shape, CrossSectionShape::Round);
  // A curl grows in from a tuft without one: the other's kind, turns and start.
  TuftStyle plain, curly;
  curly.curl = {CurlKind::Wave, 2.0, 3.0, 0.4};
  const TuftStyle g = interpolateStyle(plain, curly, 0.25);
  EXPECT_EQ(g.curl.kind, CurlKind::Wave);
  EXPECT_DOUBLE_EQ(g.curl.amplitude, 0.5);
  EXPECT_DOUBLE_EQ(g.curl.turns, 3.0);
  EXPECT_DOUBLE_EQ(g.curl.start, 0.4);
  const TuftStyle h = interpolateStyle(curly, plain, 0.25);
  EXPECT_EQ(h.curl.kind, CurlKind::Wave);
  EXPECT_DOUBLE_EQ(h.curl.amplitude, 1.5);
  EXPECT_DOUBLE_EQ(h.curl.turns, 3.0);
  // The ends are T_A and T_B.
  EXPECT_EQ(interpolateStyle(a, a, 0.7), a);
}

TEST(Style, TwistGrowsLinearlyFromTheRoot) {
  TuftStyle style;
  style.twist = 180;
  EXPECT_EQ(twistAngle(style, 0.05, 0.1), 0.0); // the buried part does not turn
  EXPECT_EQ(twistAngle(style, 0.1, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(twistAngle(style, 0.55, 0.1), kPi / 2);
  EXPECT_DOUBLE_EQ(twistAngle(style, 1.0, 0.1), kPi);
  style.twist = -720;
  EXPECT_DOUBLE_EQ(twistAngle(style, 1.0, 0.1), -4 * kPi);
}
