// Tests of the tuft generator towards the crown and the neck (paper 4.2: eq. 7, 8, the rigid
// rotation about H), of its tufts on the head as meshes, and of random placement (4.3).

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

// --- crown and neck (4.2) ------------------------------------------------------------------

TEST(GenerateFill, CrownColumnsStepByDeltaUAndStopBeforeTheCrown) {
  // Roots at elevation 0.2 on the back half, mU = 90: delta_U = pi/2 - 0.405 pi = 0.095 pi =
  // 0.2984513 rad; (pi/2 - 0.2)/0.2984513 = 4.593 -> 4 crown tufts per parent.
  const Tuft a = hangingTuft(1, 0.2, 0.2), b = hangingTuft(2, 2.5, 0.2);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 42, 90, 1), a, b, sphereHead(), {});
  const double delta = tuft::elevationStep(90);
  EXPECT_NEAR(delta, 0.095 * kPi, 1e-15);
  const std::size_t parents = r.around.size() + 2;
  ASSERT_EQ(r.crown.size(), 4 * parents);
  std::map<int, std::vector<const Tuft*>> columns;
  for (const Tuft& u : r.crown) columns[parentAndStep(u.name).first].push_back(&u);
  ASSERT_EQ(columns.size(), parents);
  for (const auto& [o, column] : columns) {
    const Tuft& parent = o == 1 ? a : o == int(parents) ? b : r.around[o - 2];
    const double theta = tuft::azimuth(rootDir(parent)), phi = tuft::elevation(rootDir(parent));
    ASSERT_EQ(column.size(), 4u);
    for (std::size_t y = 1; y <= column.size(); ++y) {
      const Tuft& u = *column[y - 1];
      EXPECT_EQ(parentAndStep(u.name).second, int(y));
      EXPECT_NEAR(tuft::elevation(rootDir(u)), phi + y * delta, 1e-9) << u.name;
      EXPECT_NEAR(wrap(tuft::azimuth(rootDir(u)) - theta), 0.0, 1e-9) << u.name;
      EXPECT_LT(tuft::elevation(rootDir(u)), kPi / 2);
      // A rigid motion: the segments keep their lengths.
      for (std::size_t i = 1; i < u.points.size(); ++i)
        EXPECT_NEAR(glm::length(u.points[i] - u.points[i - 1]),
                    glm::length(parent.points[i] - parent.points[i - 1]), 1e-9);
    }
    EXPECT_GE(phi + 5 * delta, kPi / 2); // the next step would cross the crown
  }
}

TEST(GenerateFill, CrownStepOntoThePoleCountsAsCrossingIt) {
  // From phi = 0 with delta_U = pi/20 (mU = 100), y = 10 lands on pi/2 up to rounding: the
  // column is y = 1..9 whichever way the last bit falls.
  const Tuft a = hangingTuft(1, kPi / 2, 0.0), b = hangingTuft(2, kPi / 2 + 0.3, 0.0);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 1, 100, 1), a, b, sphereHead(), {});
  ASSERT_TRUE(r.around.empty());
  ASSERT_EQ(r.crown.size(), 18u);
  EXPECT_EQ(r.crown[8].name, "fill 2 U1.9");
  EXPECT_NEAR(tuft::elevation(rootDir(r.crown[8])), 9 * kPi / 20, 1e-9);
}

TEST(GenerateFill, CrownTuftIsItsParentRotatedAboutH) {
  // On a sphere centred on H the rotated root is already on the scalp (up to the facets), so
  // the crown tuft is the parent rotated about the horizontal axis through H: every point
  // keeps its distance from H up to the snap's small translation.
  const Tuft a = hangingTuft(1, kPi / 2, 0.1), b = hangingTuft(2, kPi / 2 + 0.5, 0.1);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 1, 50, 1), a, b, sphereHead(), {});
  ASSERT_FALSE(r.crown.empty());
  const Tuft& u = r.crown.front();
  ASSERT_EQ(u.name, "fill 2 U1.1");
  const Vec3 shift = u.points[0] - glm::length(rootDir(a)) * glm::normalize(rootDir(u));
  EXPECT_LT(glm::length(shift), 0.05);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const Vec3 rotated = u.points[i] - shift;
    EXPECT_NEAR(glm::length(rotated), glm::length(a.points[i]), 1e-9) << i;
    // The rotation axis is horizontal and perpendicular to the root's meridian plane (x = 0
    // here): each point stays in its plane x = const.
    EXPECT_NEAR(rotated.x, a.points[i].x, 1e-9) << i;
  }
}

TEST(GenerateFill, NeckColumnsStayWhereHairGrows) {
  // From the back (theta = pi/2) round to the face side (theta = -pi/3, phi = 0.5):
  // mD = 100, delta_D = pi/20 = 0.1570796.
  // T_A at phi = 0.05, back: 0.05 - y pi/20 > -pi/3 for y < 6.98 -> 6 neck tufts.
  // T_B at phi = 0.5 on the face side: 0.5 - y pi/20 > 0 for y < 3.18 -> 3 neck tufts.
  const Tuft a = hangingTuft(1, kPi / 2, 0.05), b = hangingTuft(2, -kPi / 3, 0.5);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 60, 1, 100), a, b, sphereHead(), {});
  const double delta = tuft::elevationStep(100);
  const int last = int(r.around.size()) + 2;
  std::map<int, int> columnLength;
  for (const Tuft& dn : r.neck) {
    const auto [o, y] = parentAndStep(dn.name);
    const Tuft& parent = o == 1 ? a : o == last ? b : r.around[o - 2];
    const double theta = tuft::azimuth(rootDir(dn)), phi = tuft::elevation(rootDir(dn));
    EXPECT_TRUE(tuft::hairGrows(theta, phi)) << dn.name;
    EXPECT_NEAR(phi, tuft::elevation(rootDir(parent)) - y * delta, 1e-9) << dn.name;
    EXPECT_EQ(y, ++columnLength[o]) << dn.name; // steps 1, 2, ... without a gap
  }
  EXPECT_EQ(columnLength[1], 6);
  EXPECT_EQ(columnLength[last], 3);
  // Every column stops at the first step outside eq. 8.
  for (int o = 1; o <= last; ++o) {
    const Tuft& parent = o == 1 ? a : o == last ? b : r.around[o - 2];
    const double theta = tuft::azimuth(rootDir(parent)), phi = tuft::elevation(rootDir(parent));
    const int y = columnLength[o] + 1;
    EXPECT_FALSE(tuft::hairGrows(theta, phi - y * delta)) << o;
  }
}

TEST(GenerateFill, DensityOneGivesAtMostOneTuftPerColumn) {
  // delta = 0.4955 pi (89.2 deg): from phi = 0.2 one crown step reaches 1.757 > pi/2 (none),
  // one neck step reaches -1.357 < -pi/3 (none); from phi = 0.9, one neck step is -0.657.
  const Tuft a = hangingTuft(1, kPi / 2, 0.2), b = hangingTuft(2, kPi / 2 + 1, 0.2);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 1, 1, 1), a, b, sphereHead(), {});
  EXPECT_TRUE(r.around.empty());
  EXPECT_TRUE(r.crown.empty());
  EXPECT_TRUE(r.neck.empty());
  const Tuft c = hangingTuft(1, kPi / 2, 0.9), e = hangingTuft(2, kPi / 2 + 1, 0.9);
  const FillResult r2 = tuft::generateFill(makeFill(1, 2, 1, 1, 1), c, e, sphereHead(), {});
  EXPECT_TRUE(r2.crown.empty());
  ASSERT_EQ(r2.neck.size(), 2u);
  EXPECT_EQ(r2.neck[0].name, "fill 2 D1.1");
  EXPECT_EQ(r2.neck[1].name, "fill 2 D2.1");
}

// --- on the head, as meshes ----------------------------------------------------------------

TEST(GenerateFill, EveryRootIsOnTheHeadSurface) {
  const Tuft a = hangingTuft(1, -0.4, 0.3, 80), b = hangingTuft(2, 3.6, 0.6, 30);
  for (bool random : {false, true}) {
    Fill fill = makeFill(1, 2, 80, 70, 90);
    fill.random = random;
    const FillResult r = tuft::generateFill(fill, a, b, sphereHead(), {});
    ASSERT_GT(r.crown.size() + r.neck.size(), 50u);
    for (const Tuft* t : allTufts(r)) {
      const auto hit = sphereHead().scalpPoint(rootDir(*t));
      ASSERT_TRUE(hit.has_value()) << t->name;
      EXPECT_LT(glm::length(hit->point - t->points[0]), 1e-9) << t->name;
      const double radius = glm::length(rootDir(*t));
      EXPECT_GT(radius, 9.45) << t->name; // the icosphere's facets lie within 9.47..9.5
      EXPECT_LE(radius, 9.5 + 1e-9) << t->name;
    }
  }
}

TEST(GenerateFill, RootsOffTheHeadKeepTheirInterpolatedPlace) {
  // A head that covers only the upper half: rays downwards miss it, and the roots stay at
  // their interpolated distance from H.
  tuft::HeadMesh cap = tuft::test::icosphere(3, 9.5);
  std::vector<std::array<std::uint32_t, 3>> upper;
  for (const auto& t : cap.triangles)
    if (cap.vertices[t[0]].z > 0 && cap.vertices[t[1]].z > 0 && cap.vertices[t[2]].z > 0)
      upper.push_back(t);
  cap.triangles = upper;
  const HeadSurface head(cap);
  // Unequal diameters: the distance follows l/(N+1), not the root spacing t_l.
  Tuft a = hangingTuft(1, 0.0, -0.4, 90), b = hangingTuft(2, kPi / 2, -0.4, 10);
  a.points[0] = 9.0 * dir(0.0, -0.4);
  b.points[0] = 10.0 * dir(kPi / 2, -0.4);
  const FillResult r = tuft::generateFill(makeFill(1, 2, 100), a, b, head, {});
  const int n = r.span.count;
  ASSERT_GE(n, 2);
  for (int l = 1; l <= n; ++l)
    EXPECT_NEAR(glm::length(r.around[l - 1].points[0]), 9.0 + double(l) / (n + 1), 1e-9);
}

TEST(GenerateFill, EveryGeneratedTuftIsAClosedManifoldMesh) {
  const Tuft a = hangingTuft(1, -0.2, 0.3, 70, 30), b = hangingTuft(2, 3.2, 0.5, 40, 60);
  Fill fill = makeFill(1, 2, 60, 60, 80);
  fill.random = true;
  const FillResult r = tuft::generateFill(fill, a, b, sphereHead(), {});
  std::vector<Tuft> tufts;
  for (const Tuft* t : allTufts(r)) tufts.push_back(*t);
  for (std::size_t i = 0; i < tufts.size(); ++i) tufts[i].id = std::int32_t(i + 1);
  ASSERT_GT(tufts.size(), 40u);
  const ProjectSettings settings;
  const tuft::HairMesh mesh =
      tuft::sweepHairstyle(tuft::hairGeometry(tufts, settings), sphereHead().center(), settings.f);
  ASSERT_EQ(mesh.tufts.size(), tufts.size());
  for (const tuft::TuftRange& range : mesh.tufts) {
    const tuft::test::TopologyReport report = tuft::test::checkTopology(mesh, range);
    EXPECT_TRUE(report.closedManifold())
        << "tuft " << range.tuftId << ": " << report.boundaryEdges << " boundary edges, "
        << report.nonManifoldVertices << " non-manifold vertices";
    EXPECT_GT(tuft::test::signedVolume(mesh, range), 0.0) << range.tuftId;
  }
  EXPECT_TRUE(tuft::test::allFinite(mesh));
}

// --- random placement (4.3) ----------------------------------------------------------------

TEST(GenerateFill, RandomRootsStayWithinPiOver20OfTheirPlace) {
  const Tuft a = hangingTuft(1, -0.4, 0.3), b = hangingTuft(2, 3.6, 0.6);
  Fill plain = makeFill(1, 2, 80, 70, 90);
  Fill jittered = plain;
  jittered.random = true;
  jittered.seed = 12345;
  const FillResult r0 = tuft::generateFill(plain, a, b, sphereHead(), {});
  const FillResult r1 = tuft::generateFill(jittered, a, b, sphereHead(), {});
  std::map<std::string, const Tuft*> places;
  for (const Tuft* t : allTufts(r0)) places[t->name] = t;
  double largest = 0;
  std::size_t matched = 0;
  for (const Tuft* t : allTufts(r1)) {
    const auto it = places.find(t->name);
    ASSERT_NE(it, places.end()) << t->name << " has no place without jitter";
    ++matched;
    const double dTheta = wrap(tuft::azimuth(rootDir(*t)) - tuft::azimuth(rootDir(*it->second)));
    const double dPhi = tuft::elevation(rootDir(*t)) - tuft::elevation(rootDir(*it->second));
    EXPECT_LE(std::abs(dTheta), kPi / 20 + 1e-9) << t->name;
    EXPECT_LE(std::abs(dPhi), kPi / 20 + 1e-9) << t->name;
    largest = std::max({largest, std::abs(dTheta), std::abs(dPhi)});
    if (t->name.find(" D") != std::string::npos) {
      EXPECT_TRUE(tuft::hairGrows(tuft::azimuth(rootDir(*t)), tuft::elevation(rootDir(*t))))
          << t->name;
    }
  }
  EXPECT_GT(matched, 60u);
  EXPECT_GT(largest, kPi / 40); // the jitter really moves the roots
}

TEST(GenerateFill, SameSeedSameHairOtherSeedOtherHair) {
  const Tuft a = hangingTuft(1, -0.4, 0.3), b = hangingTuft(2, 3.6, 0.6);
  Fill fill = makeFill(1, 2, 60, 50, 50);
  fill.random = true;
  fill.seed = 7;
  const FillResult r1 = tuft::generateFill(fill, a, b, sphereHead(), {});
  const FillResult r2 = tuft::generateFill(fill, a, b, sphereHead(), {});
  EXPECT_EQ(r1.around, r2.around);
  EXPECT_EQ(r1.crown, r2.crown);
  EXPECT_EQ(r1.neck, r2.neck);
  fill.seed = 8;
  const FillResult r3 = tuft::generateFill(fill, a, b, sphereHead(), {});
  ASSERT_EQ(r1.around.size(), r3.around.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < r1.around.size(); ++i)
    if (glm::length(r1.around[i].points[0] - r3.around[i].points[0]) > 1e-3) ++moved;
  EXPECT_EQ(moved, r1.around.size());
}

TEST(GenerateFill, JitterIsTheSameWithEveryStandardLibrary) {
  // std::mt19937 is specified exactly: seeded with 1, its first two outputs are 1791095845 and
  // 4282876139. Mapped by (x + 0.5)/2^32 onto (0, 1) and then onto [-pi/20, pi/20]:
  // dTheta = (2 * 0.41702200 - 1) pi/20 = -0.0260683, dPhi = (2 * 0.99718481 - 1) pi/20 =
  // 0.1561952.
  const Tuft a = hangingTuft(1, kPi / 2, 0.3), b = hangingTuft(2, kPi / 2 + 1.0, 0.3);
  Fill fill = makeFill(1, 2, 1);
  ProjectSettings settings;
  settings.k = 1.5 / tuft::fillSpan(a.points[0], b.points[0], false, 100, 1.0).e; // N = 1
  fill.random = true;
  fill.seed = 1;
  fill.mW = 100;
  const FillResult r = tuft::generateFill(fill, a, b, sphereHead(), settings);
  ASSERT_EQ(r.around.size(), 1u);
  const double x0 = (1791095845.0 + 0.5) / 4294967296.0, x1 = (4282876139.0 + 0.5) / 4294967296.0;
  const double theta = kPi / 2 + 0.5 + (2 * x0 - 1) * kPi / 20;
  const double phi = 0.3 + (2 * x1 - 1) * kPi / 20;
  EXPECT_NEAR(tuft::azimuth(rootDir(r.around[0])), theta, 1e-9);
  EXPECT_NEAR(tuft::elevation(rootDir(r.around[0])), phi, 1e-9);
  EXPECT_NEAR(theta - kPi / 2 - 0.5, -0.0260683, 1e-7);
  EXPECT_NEAR(phi - 0.3, 0.1561952, 1e-7);
}
