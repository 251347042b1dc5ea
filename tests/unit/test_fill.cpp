// Tests of the tuft generator (paper section 4, docs/generator.md): eq. 1-8 with hand-computed
// values, the tufts around the head (4.1) and the errors. Towards the crown and the neck (4.2)
// and random placement (4.3): test_fill_crown_neck.cpp; the hairstyle that numbers and bakes
// fills: test_hairstyle.cpp.

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/sweep.h"

#include "fill_checks.h"
#include "fills.h"
#include "mesh_checks.h"
#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using tuft::Fill;
using tuft::FillResult;
using tuft::FillSpan;
using tuft::HeadSurface;
using tuft::InvalidInput;
using tuft::Project;
using tuft::ProjectSettings;
using tuft::Tuft;
using tuft::Vec3;

using tuft::test::dir;
using tuft::test::hangingTuft;
using tuft::test::invalidInputMessage;
using tuft::test::makeFill;
using tuft::test::sphereHead;
using tuft::test::twoFillProject;

using tuft::test::allTufts;
using tuft::test::parentAndStep;
using tuft::test::rootDir;
using tuft::test::wrap;

namespace {

constexpr double kPi = 3.14159265358979323846;

} // namespace

// --- angles -------------------------------------------------------------------------------

TEST(FillAngles, AzimuthAndElevationRanges) {
  EXPECT_DOUBLE_EQ(tuft::azimuth({1, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(tuft::azimuth({0, -1, 0}), -kPi / 2); // the face direction
  EXPECT_DOUBLE_EQ(tuft::azimuth({-1, 0, 0}), kPi);
  EXPECT_DOUBLE_EQ(tuft::azimuth({-1, -0.0, 0}), kPi); // (-pi, pi]: never -pi
  EXPECT_DOUBLE_EQ(tuft::elevation({0, 0, 2}), kPi / 2);
  EXPECT_DOUBLE_EQ(tuft::elevation({1, 0, -1}), -kPi / 4);
  EXPECT_DOUBLE_EQ(tuft::elevation({0, 0, 0}), 0.0);
}

// --- eq. 1-3 -------------------------------------------------------------------------------

// k = 0.4 throughout: the default 1 / (D of a d = 50 tuft) with diameterScale 0.05 (2.5 cm).

TEST(FillSpan, QuarterTurnOnTheEquator) {
  // A = (10,0,0), B = (0,10,0): alpha = pi/2, beta = 0,
  // gamma = arccos(cos 0 cos pi/2) = arccos 0 = pi/2 = 1.5707963,
  // e = (10 + 10)/2 * pi/2 = 15.7079633,
  // N = floor(mW/100 * 0.4 * 15.7079633): mW 100 -> floor(6.2832) = 6, mW 50 -> floor(3.1416) = 3,
  // mW 1 -> floor(0.0628) = 0.
  const FillSpan s = tuft::fillSpan({10, 0, 0}, {0, 10, 0}, false, 100, 0.4);
  EXPECT_NEAR(s.alpha, 1.5707963268, 1e-9);
  EXPECT_NEAR(s.beta, 0.0, 1e-12);
  EXPECT_NEAR(s.gamma, 1.5707963268, 1e-9);
  EXPECT_NEAR(s.e, 15.7079632679, 1e-9);
  EXPECT_EQ(s.count, 6);
  EXPECT_EQ(tuft::fillSpan({10, 0, 0}, {0, 10, 0}, false, 50, 0.4).count, 3);
  EXPECT_EQ(tuft::fillSpan({10, 0, 0}, {0, 10, 0}, false, 1, 0.4).count, 0);
}

TEST(FillSpan, AlphaAbovePiGoesTheLongWayRound) {
  // A = (10,0,0), B = (0,-10,0): counter-clockwise from A to B is 3/2 pi (alpha > pi),
  // gamma = 2 pi - arccos(cos 0 cos 3/2 pi) = 2 pi - pi/2 = 3/2 pi = 4.7123890,
  // e = 10 * 4.7123890 = 47.1238898; N(100) = floor(18.8496) = 18, N(50) = floor(9.4248) = 9.
  const FillSpan s = tuft::fillSpan({10, 0, 0}, {0, -10, 0}, false, 100, 0.4);
  EXPECT_NEAR(s.alpha, 4.7123889804, 1e-9);
  EXPECT_NEAR(s.gamma, 4.7123889804, 1e-9);
  EXPECT_NEAR(s.e, 47.1238898038, 1e-9);
  EXPECT_EQ(s.count, 18);
  EXPECT_EQ(tuft::fillSpan({10, 0, 0}, {0, -10, 0}, false, 50, 0.4).count, 9);
  // The other way round (from B to A) is the short quarter: alpha = pi/2.
  EXPECT_NEAR(tuft::fillSpan({0, -10, 0}, {10, 0, 0}, false, 100, 0.4).alpha, kPi / 2, 1e-12);
}

TEST(FillSpan, ElevationDifference) {
  // A = 10 (1,0,0): azimuth 0, elevation 0. B = 8 dir(60 deg, 60 deg) = (2, 3.4641016, 6.9282032).
  // alpha = pi/3, beta = pi/3, cos(beta) cos(alpha) = 0.5 * 0.5 = 0.25,
  // gamma = arccos(0.25) = 1.3181160717, e = (10 + 8)/2 * 1.3181160717 = 11.8630446449,
  // N(100) = floor(0.4 * 11.8630446) = floor(4.7452) = 4, N(80) = floor(3.7962) = 3.
  const Vec3 b = 8.0 * dir(kPi / 3, kPi / 3);
  const FillSpan s = tuft::fillSpan({10, 0, 0}, b, false, 100, 0.4);
  EXPECT_NEAR(s.alpha, kPi / 3, 1e-12);
  EXPECT_NEAR(s.beta, kPi / 3, 1e-12);
  EXPECT_NEAR(s.gamma, 1.3181160717, 1e-9);
  EXPECT_NEAR(s.e, 11.8630446449, 1e-9);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(tuft::fillSpan({10, 0, 0}, b, false, 80, 0.4).count, 3);
}

TEST(FillSpan, AlphaAbovePiWithNegativeBeta) {
  // A = 9.5 dir(0, 30 deg), B = 9.5 dir(240 deg, -30 deg): alpha = 4/3 pi, beta = -pi/3,
  // cos(beta) cos(alpha) = 0.5 * -0.5 = -0.25, arccos(-0.25) = pi - 1.3181160717 = 1.8234765819,
  // gamma = 2 pi - 1.8234765819 = 4.4597087252, e = 9.5 * 4.4597087252 = 42.3672328898,
  // N(100) = floor(0.4 * 42.3672329) = floor(16.9469) = 16, N(42) = floor(7.1177) = 7.
  const Vec3 a = 9.5 * dir(0.0, kPi / 6), b = 9.5 * dir(4 * kPi / 3, -kPi / 6);
  const FillSpan s = tuft::fillSpan(a, b, false, 100, 0.4);
  EXPECT_NEAR(s.alpha, 4 * kPi / 3, 1e-12);
  EXPECT_NEAR(s.beta, -kPi / 3, 1e-12);
  EXPECT_NEAR(s.gamma, 4.4597087252, 1e-9);
  EXPECT_NEAR(s.e, 42.3672328898, 1e-9);
  EXPECT_EQ(s.count, 16);
  EXPECT_EQ(tuft::fillSpan(a, b, false, 42, 0.4).count, 7);
}

TEST(FillSpan, SameTuftIsTheFullCircle) {
  // Same tuft: alpha = gamma = 2 pi whatever the root. |A| = 9.5: e = 9.5 * 2 pi = 59.6902604,
  // N(100) = floor(0.4 * 59.6902604) = floor(23.8761) = 23, N(80) = floor(19.1009) = 19,
  // N(33) = floor(7.8791) = 7.
  const Vec3 a(9.5, 0, 0);
  const FillSpan s = tuft::fillSpan(a, a, true, 100, 0.4);
  EXPECT_DOUBLE_EQ(s.alpha, 2 * kPi);
  EXPECT_DOUBLE_EQ(s.beta, 0.0);
  EXPECT_DOUBLE_EQ(s.gamma, 2 * kPi);
  EXPECT_NEAR(s.e, 59.6902604182, 1e-9);
  EXPECT_EQ(s.count, 23);
  EXPECT_EQ(tuft::fillSpan(a, a, true, 80, 0.4).count, 19);
  EXPECT_EQ(tuft::fillSpan(a, a, true, 33, 0.4).count, 7);
  // Not the same tuft, same root: alpha = gamma = 0, nothing in between.
  const FillSpan none = tuft::fillSpan(a, a, false, 100, 0.4);
  EXPECT_DOUBLE_EQ(none.gamma, 0.0);
  EXPECT_EQ(none.count, 0);
}

TEST(FillSpan, CountGrowsWithDensity) {
  const Vec3 a(9.5, 0, 0);
  int previous = 0;
  for (int mW = 1; mW <= 100; ++mW) {
    const int n = tuft::fillSpan(a, a, true, mW, 0.4).count;
    EXPECT_GE(n, previous) << "mW " << mW;
    previous = n;
  }
  EXPECT_EQ(tuft::fillSpan(a, a, true, 1, 0.4).count, 0);  // floor(0.2388)
  EXPECT_EQ(tuft::fillSpan(a, a, true, 10, 0.4).count, 2); // floor(2.3876)
  EXPECT_EQ(tuft::fillSpan(a, a, true, 100, 0.4).count, 23);
}

TEST(FillSpan, FloorIsGuardedAgainstRoundingBelowAnInteger) {
  // A quarter circle of radius 1 has e = pi/2; with k = 200/pi, mW/100 k e is mW exactly,
  // but the product rounds a few ulps below for some densities: floor must still give mW.
  const double k = 200.0 / kPi;
  int below = 0;
  for (int mW = 1; mW <= 100; ++mW) {
    const FillSpan s = tuft::fillSpan({1, 0, 0}, {0, 1, 0}, false, mW, k);
    if (std::floor(mW / 100.0 * k * s.e) < mW) ++below;
    EXPECT_EQ(s.count, mW) << "mW " << mW;
  }
  EXPECT_GT(below, 0) << "no density exercised the guard";
}

// --- eq. 5, 7, 8 ---------------------------------------------------------------------------

TEST(RootFractions, EqualDiametersGiveEqualSteps) {
  // d = 50 everywhere, N = 2: gaps 50, 50, 50 -> t = 1/3, 2/3.
  const std::vector<double> t = tuft::rootFractions({50, 50, 50, 50});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(t[1], 2.0 / 3.0, 1e-15);
  EXPECT_TRUE(tuft::rootFractions({30, 70}).empty());
}

TEST(RootFractions, ShrinkingDiametersGiveShrinkingSteps) {
  // d_A = 90, d_B = 30, N = 2 (eq. 4: d_1 = 70, d_2 = 50). Gaps (90+70)/2 = 80,
  // (70+50)/2 = 60, (50+30)/2 = 40, total 180: t_1 = 80/180, t_2 = 140/180.
  const std::vector<double> t = tuft::rootFractions({90, 70, 50, 30});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0], 80.0 / 180.0, 1e-15);
  EXPECT_NEAR(t[1], 140.0 / 180.0, 1e-15);
  // Many tufts: every t strictly inside (0, 1), steps strictly shrinking.
  std::vector<double> d{100};
  for (int l = 1; l <= 40; ++l) d.push_back(100 - 99.0 * l / 41);
  d.push_back(1);
  const std::vector<double> many = tuft::rootFractions(d);
  double previous = 0, step = 1;
  for (double x : many) {
    EXPECT_GT(x, 0.0);
    EXPECT_LT(x, 1.0);
    EXPECT_LT(x - previous, step);
    step = x - previous;
    previous = x;
  }
  EXPECT_LT(1.0 - many.back(), step);
}

TEST(RootFractions, NeedsBothEnds) {
  EXPECT_EQ(invalidInputMessage([] { tuft::rootFractions({50}); }),
            "rootFractions: needs d_A and d_B, got 1 diameters");
}

TEST(ElevationStep, Equation7) {
  // pi/2 - 9/20 pi m/100: m = 1 -> 0.4955 pi (89.19 deg), m = 50 -> 11/40 pi, m = 100 -> pi/20.
  EXPECT_NEAR(tuft::elevationStep(1), 0.4955 * kPi, 1e-15);
  EXPECT_NEAR(tuft::elevationStep(50), 11.0 / 40.0 * kPi, 1e-15);
  EXPECT_NEAR(tuft::elevationStep(100), kPi / 20.0, 1e-15);
  EXPECT_NEAR(tuft::elevationStep(0), kPi / 2.0, 1e-15);
}

TEST(HairGrows, Equation8) {
  // The face side (-5/6 pi < theta < -1/6 pi): only above phi = 0.
  EXPECT_TRUE(tuft::hairGrows(-kPi / 2, 0.01));
  EXPECT_FALSE(tuft::hairGrows(-kPi / 2, 0.0));
  EXPECT_FALSE(tuft::hairGrows(-kPi / 2, -0.01));
  EXPECT_FALSE(tuft::hairGrows(-0.2 * kPi, -0.5));
  // Elsewhere (the face's edges included): above -pi/3.
  EXPECT_TRUE(tuft::hairGrows(-kPi / 6, -0.5));
  EXPECT_TRUE(tuft::hairGrows(-5 * kPi / 6, -0.5));
  EXPECT_TRUE(tuft::hairGrows(kPi / 2, -1.04));  // -59.6 deg
  EXPECT_FALSE(tuft::hairGrows(kPi / 2, -1.05)); // -60.2 deg
  EXPECT_FALSE(tuft::hairGrows(kPi, -kPi / 3));
  // Azimuths outside (-pi, pi] are wrapped first.
  EXPECT_FALSE(tuft::hairGrows(-kPi / 2 + 2 * kPi, -0.1));
  EXPECT_TRUE(tuft::hairGrows(kPi / 2 - 4 * kPi, -0.1));
}

TEST(Resample, EvenlyByArcLengthOfTheControlPolygon) {
  // Polygon (0,0,0) -> (3,0,0) -> (3,4,0), length 7: 3 points -> the middle at length 3.5.
  const std::vector<Vec3> poly{{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  const std::vector<Vec3> three = tuft::resampleByArcLength(poly, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_NEAR(glm::length(three[1] - Vec3(3, 0.5, 0)), 0.0, 1e-15);
  const std::vector<Vec3> eight = tuft::resampleByArcLength(poly, 8);
  ASSERT_EQ(eight.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const Vec3 expected = i <= 3 ? Vec3(i, 0, 0) : Vec3(3, i - 3, 0);
    EXPECT_NEAR(glm::length(eight[i] - expected), 0.0, 1e-14) << i;
  }
  EXPECT_EQ(invalidInputMessage([&] { tuft::resampleByArcLength(poly, 1); }),
            "resampling needs at least 2 points into at least 2, got 3 into 1");
}

// --- tufts around the head (4.1) -----------------------------------------------------------

TEST(GenerateFill, DiameterAndPositionFollowEquation4) {
  // k chosen so that N = 5: d_l = 80 + (20 - 80) l/6 = 70, 60, 50, 40, 30 and
  // p_l = 20 + (80 - 20) l/6 = 30, 40, 50, 60, 70.
  const Tuft a = hangingTuft(1, 0.0, 0.3, 80, 20), b = hangingTuft(2, kPi / 2, 0.3, 20, 80);
  ProjectSettings settings;
  const FillSpan probe = tuft::fillSpan(a.points[0], b.points[0], false, 100, 1.0);
  settings.k = 5.5 / probe.e;
  const FillResult r = tuft::generateFill(makeFill(1, 2, 100), a, b, sphereHead(), settings);
  ASSERT_EQ(r.around.size(), 5u);
  EXPECT_EQ(r.span.count, 5);
  for (int l = 1; l <= 5; ++l) {
    EXPECT_EQ(r.around[l - 1].d, 80 - 10 * l);
    EXPECT_EQ(r.around[l - 1].p, 20 + 10 * l);
  }
  // Rounded to nearest: d from 50 to 51 over N = 5 gives 50.17 .. 50.83 -> 50, 50, 51, 51, 51.
  const Tuft c = hangingTuft(1, 0.0, 0.3, 50, 50), e = hangingTuft(2, kPi / 2, 0.3, 51, 50);
  const FillResult r2 = tuft::generateFill(makeFill(1, 2, 100), c, e, sphereHead(), settings);
  ASSERT_EQ(r2.around.size(), 5u);
  const int expected[] = {50, 50, 51, 51, 51};
  for (int l = 0; l < 5; ++l) EXPECT_EQ(r2.around[l].d, expected[l]) << l;
}

TEST(GenerateFill, GeneratedTuftFields) {
  Tuft a = hangingTuft(3, 0.0, 0.3), b = hangingTuft(7, kPi / 2, 0.3);
  a.profile = tuft::ProfileShape::Linear;
  a.color = {0, 0, 0};
  b.color = {200, 100, 50};
  ProjectSettings settings;
  const FillSpan probe = tuft::fillSpan(a.points[0], b.points[0], false, 100, 1.0);
  settings.k = 3.5 / probe.e; // N = 3, equal diameters: t = 1/4, 2/4, 3/4
  Fill fill = makeFill(3, 7, 100, 60, 60);
  const FillResult r = tuft::generateFill(fill, a, b, sphereHead(), settings);
  ASSERT_EQ(r.around.size(), 3u);
  // Colours interpolated by t_l and rounded: 12.5 -> 13, 37.5 -> 38.
  const tuft::Color colours[] = {{50, 25, 13}, {100, 50, 25}, {150, 75, 38}};
  for (int l = 0; l < 3; ++l) {
    const Tuft& w = r.around[l];
    EXPECT_EQ(w.id, 0);
    ASSERT_TRUE(w.fill.has_value());
    EXPECT_EQ(*w.fill, 2);
    EXPECT_EQ(w.profile, tuft::ProfileShape::Linear);
    EXPECT_EQ(w.name, "fill 2 W" + std::to_string(l + 1));
    EXPECT_EQ(w.color, colours[l]);
    EXPECT_EQ(w.points.size(), 4u);
  }
  ASSERT_FALSE(r.crown.empty());
  ASSERT_FALSE(r.neck.empty());
  // Crown and neck tufts keep their parent's colour, d and p; their names say parent and step.
  for (const auto* list : {&r.crown, &r.neck}) {
    for (const Tuft& u : *list) {
      const auto [o, y] = parentAndStep(u.name);
      EXPECT_GE(y, 1);
      const Tuft& parent = o == 1 ? a : o == 5 ? b : r.around[o - 2];
      EXPECT_EQ(u.color, parent.color) << u.name;
      EXPECT_EQ(u.d, parent.d);
      EXPECT_EQ(u.p, parent.p);
      EXPECT_EQ(u.id, 0);
      EXPECT_EQ(u.fill, std::optional<std::int32_t>(2));
    }
  }
  EXPECT_EQ(r.crown.front().name, "fill 2 U1.1");
}

TEST(GenerateFill, EqualDiametersGiveEqualRootSteps) {
  const Tuft a = hangingTuft(1, -0.3, 0.2), b = hangingTuft(2, 2.0, 0.5);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 80), a, b, sphereHead(), {});
  const int n = r.span.count;
  ASSERT_GE(n, 4);
  ASSERT_EQ(r.around.size(), std::size_t(n));
  const double thetaA = tuft::azimuth(rootDir(a)), phiA = tuft::elevation(rootDir(a));
  for (int l = 1; l <= n; ++l) {
    const Vec3 w = rootDir(r.around[l - 1]);
    // t_l = l/(N+1) (eq. 5 as decided), with the azimuth and the elevation.
    EXPECT_NEAR(wrap(tuft::azimuth(w) - thetaA - r.span.alpha * l / (n + 1)), 0.0, 1e-9);
    EXPECT_NEAR(tuft::elevation(w) - phiA - r.span.beta * l / (n + 1), 0.0, 1e-9);
  }
}

TEST(GenerateFill, ShrinkingDiametersGiveShrinkingRootSteps) {
  const Tuft a = hangingTuft(1, 0.0, 0.2, 100), b = hangingTuft(2, kPi, 0.2, 10);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 100), a, b, sphereHead(), {});
  ASSERT_GE(r.around.size(), 5u);
  std::vector<double> theta{tuft::azimuth(rootDir(a))};
  for (const Tuft& w : r.around) theta.push_back(tuft::azimuth(rootDir(w)));
  theta.push_back(tuft::azimuth(rootDir(b)) + (tuft::azimuth(rootDir(b)) < 0 ? 2 * kPi : 0));
  double previous = 1e9;
  for (std::size_t i = 1; i < theta.size(); ++i) {
    const double step = theta[i] - theta[i - 1];
    EXPECT_GT(step, 0.0) << i;
    EXPECT_LT(step, previous) << i;
    previous = step;
  }
}

TEST(GenerateFill, NoGeneratedRootOnAnotherRoot) {
  for (const auto& [thetaB, mW] :
       {std::pair{kPi / 2, 100}, std::pair{1.9 * kPi, 100}, std::pair{0.05, 100}}) {
    const Tuft a = hangingTuft(1, 0.0, 0.2, 90), b = hangingTuft(2, thetaB, 0.4, 20);
    const FillResult r = tuft::generateFill(makeFill(1, 2, mW), a, b, sphereHead(), {});
    std::vector<Vec3> roots{a.points[0], b.points[0]};
    for (const Tuft& w : r.around) roots.push_back(w.points[0]);
    for (std::size_t i = 0; i < roots.size(); ++i)
      for (std::size_t j = i + 1; j < roots.size(); ++j)
        EXPECT_GT(glm::length(roots[i] - roots[j]), 0.1) << thetaB << ": " << i << " " << j;
  }
}

TEST(GenerateFill, SameTuftRotatesItsShapeAllAround) {
  const Tuft a = hangingTuft(4, 1.0, 0.3);
  const FillResult r = tuft::generateFill(makeFill(4, 4, 60, 60), a, a, sphereHead(), {});
  // N = floor(0.6 * 0.4 * 2 pi |A_1|) with |A_1| the snapped root's distance (<= 9.5).
  const int n = r.span.count;
  EXPECT_EQ(n, int(std::floor(0.6 * 0.4 * 2 * kPi * glm::length(rootDir(a)))));
  ASSERT_EQ(r.around.size(), std::size_t(n));
  for (int l = 1; l <= n; ++l) {
    const Tuft& w = r.around[l - 1];
    const double turn = 2 * kPi * l / (n + 1);
    EXPECT_NEAR(wrap(tuft::azimuth(rootDir(w)) - 1.0 - turn), 0.0, 1e-9);
    // Every segment is A's segment turned about Z by the root's turn (eq. 6, "the same way").
    for (std::size_t i = 1; i < a.points.size(); ++i) {
      const Vec3 s = a.points[i] - a.points[i - 1];
      const Vec3 turned(std::cos(turn) * s.x - std::sin(turn) * s.y,
                        std::sin(turn) * s.x + std::cos(turn) * s.y, s.z);
      EXPECT_NEAR(glm::length((w.points[i] - w.points[i - 1]) - turned), 0.0, 1e-9)
          << l << " " << i;
    }
  }
  // T_B is T_A: the parents are T_A and W_1..W_N only.
  int maxParent = 0;
  for (const Tuft& u : r.crown) maxParent = std::max(maxParent, parentAndStep(u.name).first);
  EXPECT_EQ(maxParent, n + 1);
}

TEST(GenerateFill, SegmentLengthsFollowEquation6) {
  // B's segments are twice A's: the l-th tuft's are 1 + l/(N+1) times A's, by l/(N+1) even
  // where the root spacing t_l follows unequal diameters.
  Tuft a = hangingTuft(1, 0.0, 0.3, 90), b = hangingTuft(2, kPi / 3, 0.3, 10);
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    const Vec3 sa = a.points[i] - a.points[i - 1];
    const double turn = kPi / 3;
    const Vec3 turned(std::cos(turn) * sa.x - std::sin(turn) * sa.y,
                      std::sin(turn) * sa.x + std::cos(turn) * sa.y, sa.z);
    b.points[i] = b.points[i - 1] + 2.0 * turned;
  }
  const FillResult r = tuft::generateFill(makeFill(1, 2, 100), a, b, sphereHead(), {});
  const int n = r.span.count;
  ASSERT_GE(n, 2);
  for (int l = 1; l <= n; ++l)
    for (std::size_t i = 1; i < a.points.size(); ++i)
      EXPECT_NEAR(glm::length(r.around[l - 1].points[i] - r.around[l - 1].points[i - 1]),
                  (1.0 + double(l) / (n + 1)) * glm::length(a.points[i] - a.points[i - 1]), 1e-9);
}

// --- errors --------------------------------------------------------------------------------

TEST(GenerateFillErrors, DensitiesOutsideTheRange) {
  const Tuft a = hangingTuft(1, 0.0, 0.3), b = hangingTuft(2, 1.0, 0.3);
  const auto run = [&](int mW, int mU, int mD) {
    return invalidInputMessage(
        [&] { tuft::generateFill(makeFill(1, 2, mW, mU, mD), a, b, sphereHead(), {}); });
  };
  EXPECT_EQ(run(0, 1, 1), "density mW = 0 is outside 1..100");
  EXPECT_EQ(run(1, 101, 1), "density mU = 101 is outside 1..100");
  EXPECT_EQ(run(1, 1, -3), "density mD = -3 is outside 1..100");
  EXPECT_EQ(run(100, 100, 100), "");
}

TEST(GenerateFillErrors, PointCountsDiffer) {
  const Tuft a = hangingTuft(3, 0.0, 0.3, 50, 50, 4), b = hangingTuft(7, 1.0, 0.3, 50, 50, 5);
  Fill fill = makeFill(3, 7, 100);
  EXPECT_EQ(invalidInputMessage([&] { tuft::generateFill(fill, a, b, sphereHead(), {}); }),
            "T_A (tuft 3) has 4 control points, T_B (tuft 7) has 5; give them the same number "
            "or set resample");
  fill.resample = true;
  const FillResult r = tuft::generateFill(fill, a, b, sphereHead(), {});
  ASSERT_FALSE(r.around.empty());
  for (const Tuft& w : r.around) EXPECT_EQ(w.points.size(), 5u);
  // Crown and neck tufts of T_A and T_B copy the user's own strokes.
  for (const Tuft& u : r.crown) {
    const int o = parentAndStep(u.name).first;
    const std::size_t expected = o == 1 ? 4 : 5;
    EXPECT_EQ(u.points.size(), expected) << u.name;
  }
}

TEST(GenerateFillErrors, BadTufts) {
  Tuft a = hangingTuft(3, 0.0, 0.3), b = hangingTuft(7, 1.0, 0.3);
  const auto run = [&] {
    return invalidInputMessage(
        [&] { tuft::generateFill(makeFill(3, 7, 50), a, b, sphereHead(), {}); });
  };
  a.points.resize(1);
  EXPECT_EQ(run(), "T_A (tuft 3) has 1 control point; a tuft needs at least 2");
  a = hangingTuft(3, 0.0, 0.3);
  b.d = 0;
  EXPECT_EQ(run(), "T_B (tuft 7): d = 0 is outside 1..100");
  b.d = 50;
  b.p = 101;
  EXPECT_EQ(run(), "T_B (tuft 7): p = 101 is outside 1..100");
  b.p = 50;
  a.points[0] = Vec3(0.0);
  EXPECT_EQ(run(), "T_A (tuft 3) has its root at H, so it has no direction");
}

TEST(GenerateFillErrors, TooManyTufts) {
  const Tuft a = hangingTuft(1, 0.0, 0.05), b = hangingTuft(2, kPi, 0.05);
  ProjectSettings settings;
  const double e = tuft::fillSpan(a.points[0], b.points[0], false, 100, 1.0).e;
  // Around alone: k = 1e4 / e * 3 gives N = 30000 at mW = 100.
  settings.k = 30000.5 / e;
  EXPECT_EQ(invalidInputMessage(
                [&] { tuft::generateFill(makeFill(1, 2, 100), a, b, sphereHead(), settings); }),
            "the fill would make 30000 tufts around the head alone, more than the limit of "
            "20000 per fill; lower mW");
  // N = 1500, all parents on the back half at phi = 0.05 with mU = mD = 100 (delta pi/20):
  // crown (pi/2 - 0.05)/(pi/20) = 9.68 -> 9 each, neck (pi/3 + 0.05)/(pi/20) = 6.98 -> 6 each,
  // 1502 parents: 1500 + 9 * 1502 + 6 * 1502 = 1500 + 13518 + 9012 = 24030 tufts.
  settings.k = 1500.5 / e;
  EXPECT_EQ(invalidInputMessage([&] {
              tuft::generateFill(makeFill(1, 2, 100, 100, 100), a, b, sphereHead(), settings);
            }),
            "the fill would make 24030 tufts (1500 around, 13518 towards the crown, 9012 towards "
            "the neck), more than the limit of 20000 per fill; lower mW, mU or mD");
  EXPECT_EQ(
      tuft::generateFill(makeFill(1, 2, 100, 1, 1), a, b, sphereHead(), settings).around.size(),
      1500u);
}
