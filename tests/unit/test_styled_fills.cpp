// Tuft styles through the generator and the project (docs/styles.md): a fill interpolates the
// styles and profile curves of its tufts around the head (eq. 4) and copies the parent's
// towards the crown and the neck; styled fills and the style samples sweep to closed,
// unfolded tufts.
#include "tuft/cross_section.h"
#include "tuft/curl.h"
#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/profile.h"
#include "tuft/project.h"
#include "tuft/style.h"
#include "tuft/sweep.h"

#include "fills.h"
#include "mesh_checks.h"
#include "self_intersection.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace tuft;

using tuft::test::hangingTuft;
using tuft::test::sphereHead;
using tuft::test::trianglesAgainstTheirNormals;

namespace {

constexpr double kPi = 3.14159265358979323846;

} // namespace

// --- the generator -------------------------------------------------------------------------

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
