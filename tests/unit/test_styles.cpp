// Tuft styles (docs/styles.md): the profile curve, the cross-section presets, twist and curl,
// their checks and their interpolation by the generator.
#include "tuft/cross_section.h"
#include "tuft/curl.h"
#include "tuft/error.h"
#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/profile.h"
#include "tuft/project.h"
#include "tuft/style.h"
#include "tuft/sweep.h"

#include "mesh_checks.h"
#include "messages.h"
#include "self_intersection.h"
#include "shapes.h"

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

// --- the generator -------------------------------------------------------------------------

namespace {

const HeadSurface& sphereHead() {
  static const HeadSurface head(test::icosphere(4, 9.5));
  return head;
}

Vec3 direction(double theta, double phi) {
  return {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
}

// A tuft on the 9.5 sphere hanging from (theta, phi), as in test_fill.cpp.
Tuft hangingTuft(std::int32_t id, double theta, double phi) {
  Tuft t;
  t.id = id;
  t.points.push_back(sphereHead().scalpPoint(direction(theta, phi))->point);
  for (int i = 1; i < 4; ++i)
    t.points.push_back((9.8 + 0.4 * i) * direction(theta + 0.05 * i, phi - 0.3 * i));
  return t;
}

} // namespace

TEST(StyleFill, AroundInterpolatesCrownAndNeckCopyTheParent) {
  Tuft a = hangingTuft(1, 0.0, 0.3), b = hangingTuft(2, kPi / 2, 0.3);
  a.style.shape = CrossSectionShape::Ellipse;
  a.style.flatness = 0.2;
  a.style.twist = 90;
  a.style.curl = {CurlKind::Spiral, 1.0, 2.0, 0.5};
  b.style.shape = CrossSectionShape::Crescent;
  b.style.flatness = 0.6;
  b.style.twist = -30;
  b.style.curl = {CurlKind::Wave, 3.0, 4.0, 0.1};
  a.profile = b.profile = ProfileShape::Curve;
  a.profileCurve = {0.5, 1.0};
  b.profileCurve = {1.0, 0.25};
  ProjectSettings settings;
  const FillSpan probe = fillSpan(a.points[0] - sphereHead().center(),
                                  b.points[0] - sphereHead().center(), false, 100, 1.0);
  settings.k = 3.5 / probe.e; // N = 3: weights 1/4, 2/4, 3/4
  Fill fill;
  fill.id = 1;
  fill.start = 1;
  fill.end = 2;
  fill.mW = 100;
  fill.mU = 60;
  fill.mD = 60;
  const FillResult r = generateFill(fill, a, b, sphereHead(), settings);
  ASSERT_EQ(r.around.size(), 3u);
  for (int l = 1; l <= 3; ++l) {
    const Tuft& w = r.around[std::size_t(l - 1)];
    const double x = l / 4.0;
    EXPECT_EQ(w.style, interpolateStyle(a.style, b.style, x)) << l;
    EXPECT_EQ(w.style.shape, CrossSectionShape::Ellipse); // T_A's preset
    EXPECT_DOUBLE_EQ(w.style.flatness, 0.2 + 0.4 * x);
    EXPECT_DOUBLE_EQ(w.style.twist, 90 - 120 * x);
    EXPECT_DOUBLE_EQ(w.style.curl.amplitude, 1 + 2 * x);
    EXPECT_EQ(w.profile, ProfileShape::Curve);
    ASSERT_EQ(w.profileCurve.size(), 2u);
    EXPECT_DOUBLE_EQ(w.profileCurve[0], 0.5 + 0.5 * x);
    EXPECT_DOUBLE_EQ(w.profileCurve[1], 1.0 - 0.75 * x);
  }
  ASSERT_FALSE(r.crown.empty());
  ASSERT_FALSE(r.neck.empty());
  // "fill 1 U<o>.<y>": o = 1 is T_A, 2..4 are W_1..W_3, 5 is T_B.
  for (const auto* list : {&r.crown, &r.neck})
    for (const Tuft& t : *list) {
      const std::size_t at = t.name.find_last_of("UD");
      const int o = std::stoi(t.name.substr(at + 1));
      const TuftStyle expected = o == 1   ? a.style
                                 : o == 5 ? b.style
                                          : r.around[std::size_t(o - 2)].style;
      const std::vector<double> curve = o == 1   ? a.profileCurve
                                        : o == 5 ? b.profileCurve
                                                 : r.around[std::size_t(o - 2)].profileCurve;
      EXPECT_EQ(t.style, expected) << t.name;
      EXPECT_EQ(t.profileCurve, curve) << t.name;
    }
}

TEST(StyleFill, ProfileCurvesOfDifferentLengthsTakeTheStartTufts) {
  Tuft a = hangingTuft(1, 0.0, 0.3), b = hangingTuft(2, kPi / 2, 0.3);
  a.profile = b.profile = ProfileShape::Curve;
  a.profileCurve = {0.5, 1.0};
  b.profileCurve = {1.0, 0.25, 0.5};
  Fill fill;
  fill.id = 1;
  fill.start = 1;
  fill.end = 2;
  fill.mW = 100;
  const FillResult r = generateFill(fill, a, b, sphereHead(), ProjectSettings{});
  ASSERT_FALSE(r.around.empty());
  for (const Tuft& w : r.around) EXPECT_EQ(w.profileCurve, a.profileCurve);
  // Plain tufts make plain tufts.
  const FillResult plain =
      generateFill(fill, hangingTuft(1, 0.0, 0.3), hangingTuft(2, kPi / 2, 0.3), sphereHead(),
                   ProjectSettings{});
  for (const Tuft& w : plain.around) {
    EXPECT_TRUE(w.style == TuftStyle{});
    EXPECT_TRUE(w.profileCurve.empty());
  }
}

// --- on the swept mesh ------------------------------------------------------------------

namespace {

const Vec3 kH{0, 0, 0};

// FNV-1a over the bytes of every array: the identity of a mesh, to the last bit.
std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
template <class T> std::uint64_t hashArray(std::uint64_t h, const MeshArray<T>& v) {
  return fnv(h, v.data(), v.size() * sizeof(T));
}
std::uint64_t hashMesh(const HairMesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  h = hashArray(h, m.positions);
  h = hashArray(h, m.normals);
  h = hashArray(h, m.texCoords);
  h = hashArray(h, m.radius);
  h = hashArray(h, m.arcFraction);
  h = hashArray(h, m.vertexTuft);
  h = hashArray(h, m.triangles);
  h = hashArray(h, m.triangleTuft);
  return h;
}

// A straight tuft standing on H's vertical: P_0 = (0, 0, 9), S_1 = (0, 0, 10), tip (0, 0, 18),
// so s = (z - 9) / 9 and the root lies at s = 1/9. The direction away from H is the tangent,
// so the first frame's normal is the sweep's fixed choice for that case, +x, and the binormal
// +y: every ring lies in a plane z = const with (x, y) = r (shape x, shape y).
TuftGeometry straightTuft(int id = 1) {
  TuftGeometry t;
  t.id = id;
  t.controlPoints = {{0, 0, 10}, {0, 0, 14}, {0, 0, 18}};
  t.maxDiameter = 2.0;
  t.peak = 0.4;
  return t;
}
constexpr double kStraightRoot = 1.0 / 9.0;

// A tuft rising from the top of a head of radius 10.2 around H and sweeping over it in the
// plane y = 0: a gentle stroke of the kind every hairstyle has. (Its plain, round mesh has no
// fold; a stroke that turns sharply at its root, as the buried part meets a lock lying flat on
// the scalp, can fold slightly there whatever its style.)
TuftGeometry lyingTuft(int id = 2) {
  TuftGeometry t;
  t.id = id;
  const double angle[5] = {0.0, 0.25, 0.5, 0.75, 0.95}, height[5] = {10.2, 11.2, 11.8, 12.1, 12.2};
  for (int i = 0; i < 5; ++i)
    t.controlPoints.push_back(
        {height[i] * std::sin(angle[i]), 0.0, height[i] * std::cos(angle[i])});
  t.maxDiameter = 1.5;
  t.peak = 0.4;
  return t;
}

HairMesh sweepOne(const TuftGeometry& t, int sides = 12) {
  SweepOptions o;
  o.sides = sides;
  HairMesh m;
  sweepTuft(t, kH, 1.0, o, m);
  return m;
}

// The ring k (0-based, root apex excluded) of a single-tuft mesh with M sides.
const glm::vec3& ringVertex(const HairMesh& m, std::uint32_t k, std::uint32_t j, std::uint32_t M) {
  return m.positions[1 + k * M + j];
}

// Triangles that face against their vertex normals (the mean of the three): a normal turned
// inwards, or a triangle wound the wrong way, shows up here. (At the sharp edge of a thin
// ribbon the area-weighted normals of a vertex's triangles nearly cancel, so a per-vertex test
// would read noise there.)
std::size_t trianglesAgainstTheirNormals(const HairMesh& m, const TuftRange& r) {
  std::size_t wrong = 0;
  for (std::uint32_t t = r.firstTriangle; t < r.firstTriangle + r.triangleCount; ++t) {
    const std::uint32_t* v = &m.triangles[3 * std::size_t(t)];
    const glm::dvec3 a(m.positions[v[0]]), b(m.positions[v[1]]), c(m.positions[v[2]]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    if (!(glm::length(face) > 1e-14)) continue; // no direction
    const glm::dvec3 normals =
        glm::dvec3(m.normals[v[0]]) + glm::dvec3(m.normals[v[1]]) + glm::dvec3(m.normals[v[2]]);
    if (glm::dot(face, normals) <= 0.0) ++wrong;
  }
  return wrong;
}

const CrossSectionShape kShapes[] = {CrossSectionShape::Round, CrossSectionShape::Ellipse,
                                     CrossSectionShape::Triangle, CrossSectionShape::Diamond,
                                     CrossSectionShape::Crescent};

} // namespace

// --- the default style is the paper's tube, to the bit ---------------------------------------

// The meshes of four fixed tufts (the straight, hairpin and helix tufts of test_sweep.cpp and
// a thick tuft on the side of the head), hashed over every array. First taken before tuft
// styles were added (commit 7f802ce); taken again when the plain ring moved to single
// precision and the arc length to the squared-speed quartic (same vertex counts, coordinates
// within a few float roundings). A different hash means the plain path changed: if that is
// meant (a better sampler, say), the new hashes are printed by this test's failure.
TEST(StyledSweep, RoundFlatnessZeroNoTwistNoCurlGivesExactlyTodaysMesh) {
  std::vector<TuftGeometry> tufts(4);
  tufts[0] = straightTuft(1);
  tufts[1].id = 2;
  tufts[1].controlPoints = {{0, 0, 10},  {3, 0, 9},      {4, 0, 5},
                            {3.2, 0, 2}, {2.8, 0, 2.05}, {3.5, 0, 4}};
  tufts[1].maxDiameter = 1.2;
  tufts[1].peak = 0.3;
  tufts[2].id = 3;
  for (int i = 0; i <= 36; ++i) {
    const double a = 2 * kPi * 3 * i / 36.0;
    tufts[2].controlPoints.push_back({3 * std::cos(a), 3 * std::sin(a), 10 + 2.0 * a / (2 * kPi)});
  }
  tufts[2].maxDiameter = 0.8;
  tufts[2].peak = 0.7;
  tufts[2].profile = ProfileShape::Linear;
  tufts[3].id = 4;
  tufts[3].controlPoints = {{1, -9, 3}, {1.5, -10, 1}, {1.2, -10.5, -2}, {2, -10, -5}};
  tufts[3].maxDiameter = 3.5;
  tufts[3].peak = 0.25;
  // Style fields that say "plain" in every way a user can: round ignores its flatness, and a
  // curl with a kind but no turns, or turns but no amplitude, does nothing.
  std::vector<TuftGeometry> styled = tufts;
  styled[0].style.flatness = 0.0;
  styled[1].style.flatness = 0.8;
  styled[2].style.curl = {CurlKind::Spiral, 2.0, 0.0, 0.5};
  styled[3].style.curl = {CurlKind::Wave, 0.0, 3.0, 0.0};
  styled[3].profileCurve = {0.5, 1.0}; // kept, but the profile is smooth
  const std::uint64_t expected[2] = {0x7c5e6f111a6af95aull, 0xd1efabf7557218caull};
  int i = 0;
  for (int sides : {12, 5}) {
    SweepOptions o;
    o.sides = sides;
    o.threads = 1;
    const HairMesh a = sweepHairstyle(tufts, kH, 1.0, o);
    const HairMesh b = sweepHairstyle(styled, kH, 1.0, o);
    EXPECT_EQ(a.vertexCount(), sides == 12 ? 5588u : 2333u);
    EXPECT_EQ(a.triangleCount(), sides == 12 ? 11160u : 4650u);
    EXPECT_EQ(hashMesh(a), expected[i]) << "sides " << sides;
    EXPECT_EQ(hashMesh(b), expected[i]) << "sides " << sides;
    ++i;
  }
}

// --- cross-sections on the mesh ------------------------------------------------------------

TEST(StyledSweep, RingsOfAStraightStrokeMatchTheirShape) {
  const double r3 = std::sqrt(3.0);
  struct Expect {
    CrossSectionShape shape;
    double flatness;
    std::vector<std::pair<int, Vec2>> points; // j -> (x, y) for unit radius, by hand
  };
  const Expect cases[] = {
      {CrossSectionShape::Round,
       0.0,
       {{0, {1, 0}}, {1, {r3 / 2, 0.5}}, {3, {0, 1}}, {7, {-r3 / 2, -0.5}}}},
      {CrossSectionShape::Ellipse,
       0.5,
       {{0, {0.55, 0}}, {1, {0.55 * r3 / 2, 0.5}}, {3, {0, 1}}, {6, {-0.55, 0}}}},
      {CrossSectionShape::Triangle,
       0.0,
       {{0, {1, 0}}, {1, {0.5, 0.5 / r3}}, {3, {0, 1 / r3}}, {4, {-0.5, r3 / 2}}, {6, {-0.5, 0}}}},
      {CrossSectionShape::Diamond,
       0.0,
       {{0, {1, 0}},
        {1, {(r3 / 2) / (r3 / 2 + 0.5), 0.5 / (r3 / 2 + 0.5)}},
        {3, {0, 1}},
        {9, {0, -1}}}},
      {CrossSectionShape::Crescent,
       0.0,
       {{0, {0.75, 0}}, {2, {0.125, r3 / 2}}, {3, {-0.25, 1}}, {6, {-0.25, 0}}, {9, {-0.25, -1}}}},
  };
  for (const Expect& e : cases) {
    TuftGeometry t = straightTuft();
    t.style.shape = e.shape;
    t.style.flatness = e.flatness;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    ASSERT_GT(rings, 10u);
    // No twist, no curl: the same samples as the round tuft.
    EXPECT_EQ(m.vertexCount(), sweepOne(straightTuft()).vertexCount());
    for (std::uint32_t k = 0; k < rings; ++k) {
      const float r = m.radius[1 + k * 12];
      const float z = ringVertex(m, k, 0, 12).z;
      for (const auto& [j, p] : e.points) {
        const glm::vec3& v = ringVertex(m, k, std::uint32_t(j), 12);
        EXPECT_NEAR(v.x, r * p.x, 2e-6) << crossSectionName(e.shape) << " ring " << k << " j " << j;
        EXPECT_NEAR(v.y, r * p.y, 2e-6) << crossSectionName(e.shape) << " ring " << k << " j " << j;
        EXPECT_EQ(v.z, z); // the ring lies in its plane
      }
    }
  }
}

TEST(StyledSweep, FlatSideLiesAgainstTheScalp) {
  // At the root the frame's normal is the direction away from H made perpendicular to the
  // tangent, and along a stroke over the head it stays on the side away from H: an ellipse's
  // minor axis points away from H, a triangle's flat side (vertex 6) is nearer H
  // than its corner (vertex 0), and a crescent's horns (vertices 3 and 9) bend towards the head.
  for (CrossSectionShape shape :
       {CrossSectionShape::Ellipse, CrossSectionShape::Triangle, CrossSectionShape::Crescent}) {
    TuftGeometry t = lyingTuft();
    t.style.shape = shape;
    t.style.flatness = 0.7;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    // From the root S_1 on (the buried part before it stands on the scalp).
    const Stroke stroke = makeStroke(t.controlPoints, kH, 1.0);
    const double root =
        strokeLength(stroke, stroke.knots[0], stroke.knots[1]) / strokeLength(stroke);
    int checked = 0;
    for (std::uint32_t k = 0; k + 2 < rings; ++k) {
      const double s = m.arcFraction[1 + k * 12];
      if (s < root) continue;
      ++checked;
      glm::dvec3 centre(0.0);
      for (std::uint32_t j = 0; j < 12; ++j) centre += glm::dvec3(ringVertex(m, k, j, 12));
      centre /= 12.0;
      const glm::dvec3 away = glm::normalize(centre);
      const glm::dvec3 top(ringVertex(m, k, 0, 12)), bottom(ringVertex(m, k, 6, 12));
      const glm::dvec3 horn(ringVertex(m, k, 3, 12));
      if (shape == CrossSectionShape::Ellipse) {
        // The frame's normal of a planar stroke stays in its plane (y = 0), on the side away
        // from H.
        const glm::dvec3 minor = glm::normalize(top - bottom);
        EXPECT_NEAR(minor.y, 0.0, 1e-6) << k;
        EXPECT_GT(glm::dot(minor, away), 0.5) << k;
      }
      if (shape == CrossSectionShape::Triangle) {
        EXPECT_LT(glm::length(bottom), glm::length(top)) << k;
      }
      if (shape == CrossSectionShape::Crescent) {
        EXPECT_LT(glm::dot(horn - centre, away), glm::dot(top - centre, away)) << k;
        EXPECT_LT(glm::dot(horn - centre, away), glm::dot(bottom - centre, away)) << k;
      }
      // On S_1 itself the minor axis is exactly the direction away from H (the root at
      // (0, 0, 10.2)) made perpendicular to the tangent.
      if (std::abs(s - root) < 1e-7 && shape == CrossSectionShape::Ellipse) {
        const glm::dvec3 tangent = glm::normalize(strokeTangent(stroke, stroke.knots[1]));
        const glm::dvec3 expected =
            glm::normalize(glm::dvec3(0, 0, 1) - tangent.z * tangent); // away = +z there
        EXPECT_NEAR(glm::dot(glm::normalize(top - bottom), expected), 1.0, 1e-6);
        ++checked;
      }
    }
    EXPECT_GT(checked, 8);
  }
}

// --- twist --------------------------------------------------------------------------------

TEST(StyledSweep, TwistAtTheTipEqualsTheGivenTwist) {
  for (double twist : {90.0, -270.0, 720.0, 3600.0}) {
    TuftGeometry t = straightTuft();
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.8;
    t.style.twist = twist;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    // Vertex 0 lies on the minor axis: its angle about the stroke is the cross-section's turn.
    // Unwrapped from ring to ring (the sweep turns it at most 6 degrees per ring).
    double previous = 0.0, unwrapped = 0.0;
    for (std::uint32_t k = 0; k < rings; ++k) {
      const glm::vec3& v = ringVertex(m, k, 0, 12);
      const double angle = std::atan2(v.y, v.x);
      if (k > 0) {
        const double step = std::remainder(angle - previous, 2 * kPi);
        EXPECT_LE(std::abs(step), 6.0 * kPi / 180.0 + 1e-6) << twist << " ring " << k;
        unwrapped += step;
      } else {
        unwrapped = angle;
      }
      previous = angle;
      const double s = m.arcFraction[1 + k * 12];
      const double expected =
          s <= kStraightRoot ? 0.0
                             : twist * kPi / 180.0 * (s - kStraightRoot) / (1.0 - kStraightRoot);
      EXPECT_NEAR(unwrapped, expected, 1e-5) << twist << " ring " << k;
    }
    // At the tip (s = 1), extrapolated linearly from the last ring.
    const double sLast = m.arcFraction[1 + (rings - 1) * 12];
    EXPECT_GT(sLast, 0.9);
    const double atTip = unwrapped / ((sLast - kStraightRoot) / (1.0 - kStraightRoot));
    EXPECT_NEAR(atTip * 180.0 / kPi, twist, 1e-3) << twist;
  }
}

TEST(StyledSweep, TwistedRoundTuftTurnsItsVertices) {
  // A round tuft has nothing to show of a twist but its vertex order (and so its texture).
  TuftGeometry t = straightTuft();
  t.style.twist = 180;
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  const glm::vec3& v = ringVertex(m, rings - 1, 0, 12);
  const double s = m.arcFraction[1 + (rings - 1) * 12];
  EXPECT_NEAR(std::atan2(v.y, v.x), kPi * (s - kStraightRoot) / (1 - kStraightRoot), 1e-5);
  for (std::uint32_t k = 0; k < rings; ++k)
    for (std::uint32_t j = 0; j < 12; ++j) {
      const glm::vec3& p = ringVertex(m, k, j, 12);
      EXPECT_NEAR(std::hypot(p.x, p.y), m.radius[1 + k * 12], 1e-6);
    }
}

// --- curl -----------------------------------------------------------------------------------

TEST(StyledSweep, CurlDistanceFollowsTheAmplitude) {
  for (CurlKind kind : {CurlKind::Spiral, CurlKind::Wave})
    for (double start : {0.0, 0.6}) {
      // A = 0.1 D = 0.2, well inside what the tube can follow (so it is not brought down).
      TuftGeometry t = straightTuft();
      t.style.curl = {kind, 0.1, start == 0.0 ? 1.5 : 0.75, start};
      const HairMesh m = sweepOne(t);
      const TuftRange& r = m.tufts[0];
      const std::uint32_t rings = (r.vertexCount - 2) / 12;
      const double from = kStraightRoot + start * (1 - kStraightRoot);
      const double amplitude = 0.1 * t.maxDiameter;
      // The ramp the sweep chose: curlRamp for the widest ring of the curled part.
      double widest = 0.0;
      for (std::uint32_t k = 0; k < rings; ++k)
        if (m.arcFraction[1 + k * 12] > from)
          widest = std::max(widest, double(m.radius[1 + k * 12]));
      const double ramp = curlRamp(t.style.curl, amplitude, 8.0 * (1 - start), widest);
      double largest = 0.0;
      bool sawRoot = false;
      for (std::uint32_t k = 0; k < rings; ++k) {
        // A round ring's centre is the mean of its vertices.
        glm::dvec3 c(0.0);
        for (std::uint32_t j = 0; j < 12; ++j) c += glm::dvec3(ringVertex(m, k, j, 12));
        c /= 12.0;
        const double s = m.arcFraction[1 + k * 12];
        const double u = std::max(0.0, (s - from) / (1 - from));
        const Vec2 expected = curlOffset(t.style.curl, u, amplitude, ramp);
        // The stroke is the z axis and the frame is (+x, +y) all along it.
        EXPECT_NEAR(c.x, expected.x, 2e-6) << curlName(kind) << " ring " << k;
        EXPECT_NEAR(c.y, expected.y, 2e-6) << curlName(kind) << " ring " << k;
        EXPECT_NEAR(std::hypot(c.x, c.y), glm::length(expected), 2e-6);
        largest = std::max(largest, std::hypot(c.x, c.y));
        if (s <= from) {
          EXPECT_NEAR(std::hypot(c.x, c.y), 0.0, 1e-6) << k;
        }
        if (std::abs(s - kStraightRoot) < 1e-9) {
          sawRoot = true;
          EXPECT_NEAR(c.z, 10.0, 1e-5); // the ring on S_1 is where it always was
        }
      }
      EXPECT_TRUE(sawRoot);
      EXPECT_NEAR(largest, amplitude, 0.02 * amplitude) << curlName(kind) << " " << start;
      // Starts at its root (P_0 buried below S_1), ends near its tip: within A of S_3.
      EXPECT_EQ(glm::dvec3(m.positions[0]), glm::dvec3(0, 0, 9));
      const glm::dvec3 tip(m.positions[r.vertexCount - 1]);
      const Vec2 atTip = curlOffset(t.style.curl, 1.0, amplitude, ramp);
      EXPECT_NEAR(glm::length(tip - glm::dvec3(atTip.x, atTip.y, 18)), 0.0, 1e-5);
      EXPECT_LE(glm::length(tip - glm::dvec3(0, 0, 18)), amplitude + 1e-6);
    }
}

TEST(StyledSweep, CurlPhaseAdvancesAtMostTheMaximumAnglePerRing) {
  TuftGeometry t = straightTuft();
  t.style.curl = {CurlKind::Spiral, 0.3, 12.0, 0.0};
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  EXPECT_GT(rings, std::uint32_t(12 * 360 / 6));
  // The amplitude and ramp the sweep used (a narrow spiral: nothing folds, so its first try).
  const double amplitude = safeCurlAmplitude(t.style.curl, 0.6, 8.0, 1.0);
  const double ramp = curlRamp(t.style.curl, amplitude, 8.0, 1.0);
  const auto phase = [&](double s) {
    return curlPhase(t.style.curl, std::max(0.0, (s - kStraightRoot) / (1 - kStraightRoot)), ramp);
  };
  for (std::uint32_t k = 1; k < rings; ++k) {
    const double step = phase(m.arcFraction[1 + k * 12]) - phase(m.arcFraction[1 + (k - 1) * 12]);
    // (arc fractions are floats in the mesh: 1e-3 covers their rounding)
    EXPECT_LE(step, 6.0 * kPi / 180.0 * (1 + 1e-3)) << k;
    EXPECT_GE(step, 0.0) << k;
  }
}

TEST(StyledSweep, TooTightACurlIsBroughtDownToWhatTheTubeCanFollow) {
  // 20 turns over 8 units with a D = 2 tube (reach 1): a wave of amplitude 10 D would fold
  // over; the amplitude used is the safe one (about 0.5 / w^2 = 0.004).
  TuftGeometry t = straightTuft();
  t.style.curl = {CurlKind::Wave, 10.0, 20.0, 0.0};
  const HairMesh m = sweepOne(t);
  const double w = 2 * kPi * 20 / 8.0;
  const double limit = safeCurlAmplitude(t.style.curl, 20.0, 8.0, 1.0);
  EXPECT_NEAR(limit, 0.5 / (w * w), 1e-15);
  double largest = 0.0;
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  for (std::uint32_t k = 0; k < rings; ++k) {
    glm::dvec3 c(0.0);
    for (std::uint32_t j = 0; j < 12; ++j) c += glm::dvec3(ringVertex(m, k, j, 12));
    largest = std::max(largest, std::hypot(c.x / 12, c.y / 12));
  }
  EXPECT_LE(largest, limit * (1 + 1e-4));
  EXPECT_GT(largest, 0.9 * limit);
  EXPECT_EQ(test::selfIntersections(m, m.tufts[0]), 0u);
}

// --- profile curve ------------------------------------------------------------------------

TEST(StyledSweep, ProfileCurveSetsTheRadius) {
  TuftGeometry t = straightTuft();
  t.profile = ProfileShape::Curve;
  t.profileCurve = {0.4, 1.0, 0.3, 0.6};
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  for (std::uint32_t k = 0; k < rings; ++k) {
    const std::uint32_t v = 1 + k * 12;
    EXPECT_NEAR(m.radius[v], 0.5 * curveDiameter(t.profileCurve, m.arcFraction[v], 2.0), 1e-6);
    EXPECT_NEAR(std::hypot(m.positions[v].x, m.positions[v].y), m.radius[v], 1e-6);
  }
  // The sampler follows the curve: between neighbouring rings the radius is close to linear.
  const Stroke stroke = makeStroke(t.controlPoints, kH, 1.0);
  const auto samples = sampleStroke(stroke, t.profile, t.profileCurve, 2.0, 0.4);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double mid = 0.5 * (samples[i - 1].s + samples[i].s);
    EXPECT_NEAR(0.5 * curveDiameter(t.profileCurve, mid, 2.0),
                0.5 * (samples[i - 1].radius + samples[i].radius), 0.5 * 0.02 * 2.0 + 1e-12);
  }
}

// --- every style is a closed, manifold, outward, unfolded tuft -------------------------------

TEST(StyledSweep, ClosedManifoldOutwardAndUnfoldedForEveryStyle) {
  const Curl curls[] = {Curl{},
                        {CurlKind::Wave, 1.5, 3.0, 0.0},
                        {CurlKind::Spiral, 1.0, 4.0, 0.3},
                        {CurlKind::Spiral, 0.6, -2.0, 0.7},
                        {CurlKind::Spiral, 10.0, 20.0, 0.0}}; // far too tight: brought down
  std::size_t checked = 0;
  for (CrossSectionShape shape : kShapes)
    for (double flatness : {0.0, 0.5, 1.0})
      for (double twist : {0.0, 200.0, -720.0})
        for (const Curl& curl : curls)
          for (int sides : {5, 12}) {
            if (shape == CrossSectionShape::Round && flatness > 0) continue; // the same tuft
            TuftGeometry t = lyingTuft(7);
            t.style.shape = shape;
            t.style.flatness = flatness;
            t.style.twist = twist;
            t.style.curl = curl;
            const HairMesh m = sweepOne(t, sides);
            const TuftRange& r = m.tufts[0];
            const std::string what =
                std::string(crossSectionName(shape)) + " flatness " + std::to_string(flatness) +
                " twist " + std::to_string(twist) + " curl " + curlName(curl.kind) + " " +
                std::to_string(curl.amplitude) + " sides " + std::to_string(sides);
            ASSERT_TRUE(test::allFinite(m)) << what;
            const test::TopologyReport topo = test::checkTopology(m, r);
            EXPECT_TRUE(topo.closedManifold()) << what;
            EXPECT_EQ(topo.vertices - topo.edges + topo.faces, 2u) << what;
            EXPECT_GT(test::signedVolume(m, r), 0.0) << what;
            EXPECT_EQ(trianglesAgainstTheirNormals(m, r), 0u) << what;
            for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << what;
            EXPECT_EQ(test::selfIntersections(m, r), 0u) << what;
            ++checked;
          }
  EXPECT_EQ(checked, (4 * 3 + 1) * 3 * 5 * 2u);
}

// --- bad values ------------------------------------------------------------------------------

TEST(StyledSweep, BadStylesAreRefusedWithTheirMessages) {
  const auto sweepError = [](auto change) {
    TuftGeometry t = straightTuft(5);
    change(t);
    HairMesh m;
    const std::string message = invalidInputMessage([&] { sweepTuft(t, kH, 1.0, {}, m); });
    if (!message.empty()) {
      EXPECT_TRUE(m.positions.empty()); // nothing appended
    }
    return message;
  };
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.twist = 5000; }),
            "tuft 5: twist 5000 is outside -3600..3600");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.flatness = -1; }),
            "tuft 5: flatness -1 is outside 0..1");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.curl.turns = 30; }),
            "tuft 5: curl turns 30 is outside -20..20");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.curl.amplitude = std::nan(""); }),
            "tuft 5: curl amplitude is not a finite number");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.profile = ProfileShape::Curve; }),
            "tuft 5: the profile curve has 0 values, it needs 1 to 16");
  EXPECT_EQ(sweepError([](TuftGeometry& t) {
              t.profile = ProfileShape::Curve;
              t.profileCurve = {0.5, 0.0};
            }),
            "tuft 5: a profile curve value is outside (0, 1]");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.profileCurve = {0.5, 0.0}; }), "");
}

// --- through the project and the generator ------------------------------------------------

TEST(StyledSweep, StyledFillsGiveClosedTufts) {
  const HeadSurface head(test::icosphere(4, 9.5));
  Project project;
  project.head.center = Vec3(0.0);
  const auto hanging = [&](std::int32_t id, double theta) {
    Tuft t;
    t.id = id;
    const Vec3 d(std::cos(0.3) * std::cos(theta), std::cos(0.3) * std::sin(theta), std::sin(0.3));
    t.points.push_back(head.scalpPoint(d)->point);
    for (int i = 1; i < 4; ++i) {
      const double th = theta + 0.05 * i, ph = 0.3 - 0.3 * i;
      t.points.push_back((9.8 + 0.4 * i) * Vec3(std::cos(ph) * std::cos(th),
                                                std::cos(ph) * std::sin(th), std::sin(ph)));
    }
    return t;
  };
  Tuft a = hanging(1, 0.0), b = hanging(2, kPi / 2);
  a.style.shape = CrossSectionShape::Ellipse;
  a.style.flatness = 0.9;
  a.style.twist = 120;
  b.style.flatness = 0.0;
  b.style.curl = {CurlKind::Spiral, 0.8, 2.0, 0.5};
  b.profile = ProfileShape::Curve;
  b.profileCurve = {0.6, 1.0, 0.5};
  project.tufts = {a, b};
  Fill fill;
  fill.id = 1;
  fill.start = 1;
  fill.end = 2;
  fill.mW = 60;
  fill.mU = 50;
  fill.mD = 40;
  project.fills = {fill};
  validateProject(project);
  const Hairstyle style = expandHairstyle(project, head);
  ASSERT_GT(style.tufts.size(), 10u);
  const HairMesh m =
      sweepHairstyle(hairGeometry(style.tufts, project.settings), Vec3(0.0), project.settings.f);
  ASSERT_EQ(m.tufts.size(), style.tufts.size());
  for (const TuftRange& r : m.tufts) {
    EXPECT_TRUE(test::checkTopology(m, r).closedManifold()) << r.tuftId;
    EXPECT_GT(test::signedVolume(m, r), 0.0) << r.tuftId;
  }
  // The generated tufts carry the interpolated styles into the sweep.
  const std::vector<TuftGeometry> geometry = hairGeometry(style.tufts, project.settings);
  for (std::size_t i = 0; i < style.tufts.size(); ++i) {
    EXPECT_TRUE(geometry[i].style == style.tufts[i].style);
    EXPECT_EQ(geometry[i].profileCurve, style.tufts[i].profileCurve);
  }
}

// The style samples (data/samples/styles-*.tuft.json, made by tuft-make-style-samples): every
// tuft, styled as the file says, is closed, 2-manifold, outward and unfolded, and no curl of
// theirs is brought down (each shows what it says). Where a stroke turns sharply, as where the
// buried part meets a lock lying on the scalp, a thick round tuft already has a few triangles
// on the inside of the turn facing against its normals (the bundled fig9 and anime-bob have 1 to
// 42 per tuft there); a style must not add to them.
TEST(StyledSweep, EveryTuftOfTheStyleSamplesIsClosedAndUnfolded) {
  const std::string samples = std::string(TUFT_TEST_DATA_DIR) + "/samples/";
  const Vec3 h(0.0); // the builtin mannequin's H (data/heads/mannequin.json)
  std::size_t tufts = 0, styled = 0;
  for (const char* name : {"styles-shapes", "styles-twists", "styles-curls", "styles-hairstyle"}) {
    const Project project = loadProject(samples + name + ".tuft.json");
    ASSERT_TRUE(project.fills.empty()) << name;
    const std::vector<TuftGeometry> geometry = hairGeometry(project.tufts, project.settings);
    std::vector<TuftGeometry> plain = geometry;
    for (TuftGeometry& t : plain) t.style = TuftStyle{};
    const HairMesh m = sweepHairstyle(geometry, h, project.settings.f, project.settings.sweep);
    const HairMesh q = sweepHairstyle(plain, h, project.settings.f, project.settings.sweep);
    ASSERT_EQ(m.tufts.size(), project.tufts.size());
    for (std::size_t i = 0; i < m.tufts.size(); ++i) {
      const TuftRange& r = m.tufts[i];
      const std::string what = std::string(name) + ": " + project.tufts[i].name;
      EXPECT_TRUE(test::checkTopology(m, r).closedManifold()) << what;
      EXPECT_GT(test::signedVolume(m, r), 0.0) << what;
      EXPECT_LE(trianglesAgainstTheirNormals(m, r), trianglesAgainstTheirNormals(q, q.tufts[i]))
          << what;
      EXPECT_EQ(test::selfIntersections(m, r), 0u) << what;
      if (!project.tufts[i].style.plain()) ++styled;
      if (project.tufts[i].style.curl.active()) {
        EXPECT_EQ(sweptCurlAmplitude(geometry[i], h, project.settings.f, project.settings.sweep),
                  project.tufts[i].style.curl.amplitude)
            << what;
      }
    }
    tufts += m.tufts.size();
  }
  EXPECT_EQ(tufts, 55u);
  EXPECT_GT(styled, 40u);
}
