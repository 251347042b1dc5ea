// The tuft generator on the builtin mannequin head, through the bundled Fig. 11 and anime-fill
// samples: every generated root on the scalp, every neck root where hair grows, every tuft a
// closed 2-manifold mesh, and the counts that Fig. 11's densities give.

#include "tuft/edits.h"
#include "tuft/fill.h"
#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"

#include "mesh_checks.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <string>

namespace {

const tuft::HeadSurface& mannequin() {
  static const tuft::HeadSurface head(tuft::vtk::loadBuiltinHead("mannequin"));
  return head;
}

tuft::Project sample(const std::string& name) {
  return tuft::loadProject(std::string(TUFT_TEST_DATA_DIR) + "/samples/" + name + ".tuft.json");
}

struct Expected {
  const char* name;
  int around, crown, neck;
};

// N grows with mW (a: 33, b: 80), crown columns appear with mU (c: 46 -> one row, d: 90 ->
// four rows), neck columns with mD (e: 70 -> two rows, f: 100 -> up to nine), both in g, and
// h is g with jitter (a few tufts at the edges of eq. 8 dropped).
const Expected kFig11[] = {{"fig11a", 2, 0, 0},   {"fig11b", 5, 0, 0},  {"fig11c", 2, 4, 0},
                           {"fig11d", 2, 12, 0},  {"fig11e", 2, 0, 8},  {"fig11f", 2, 0, 36},
                           {"fig11g", 2, 12, 32}, {"fig11h", 2, 12, 31}};

} // namespace

TEST(FillOnMannequin, Fig11Counts) {
  for (const Expected& e : kFig11) {
    const tuft::Hairstyle style = tuft::expandHairstyle(sample(e.name), mannequin());
    ASSERT_EQ(style.fills.size(), 1u) << e.name;
    EXPECT_EQ(style.fills[0].around, e.around) << e.name;
    EXPECT_EQ(style.fills[0].crown, e.crown) << e.name;
    EXPECT_EQ(style.fills[0].neck, e.neck) << e.name;
    EXPECT_EQ(style.tufts.size(), std::size_t(2 + e.around + e.crown + e.neck)) << e.name;
  }
}

TEST(FillOnMannequin, EveryGeneratedRootIsOnTheScalp) {
  for (const char* name : {"fig11g", "fig11h", "anime-fill"}) {
    const tuft::Project project = sample(name);
    const tuft::Hairstyle style = tuft::expandHairstyle(project, mannequin());
    const tuft::Vec3 h = mannequin().center();
    std::size_t generated = 0;
    for (const tuft::Tuft& t : style.tufts) {
      if (!t.fill) continue;
      ++generated;
      const tuft::Vec3 root = t.points.front() - h;
      const auto hit = mannequin().scalpPoint(root);
      ASSERT_TRUE(hit.has_value()) << name << ": " << t.name;
      EXPECT_LT(glm::length(hit->point - t.points.front()), 1e-6) << name << ": " << t.name;
      if (t.name.find(" D") != std::string::npos) {
        EXPECT_TRUE(tuft::hairGrows(tuft::azimuth(root), tuft::elevation(root)))
            << name << ": " << t.name;
      }
    }
    EXPECT_GT(generated, 40u) << name;
  }
}

TEST(FillOnMannequin, EveryTuftIsAClosedManifoldMesh) {
  for (const char* name : {"fig11h", "anime-fill"}) {
    const tuft::Project project = sample(name);
    const tuft::Hairstyle style = tuft::expandHairstyle(project, mannequin());
    const tuft::HairMesh mesh =
        tuft::sweepHairstyle(tuft::hairGeometry(style.tufts, project.settings),
                             mannequin().center(), project.settings.f, project.settings.sweep);
    ASSERT_EQ(mesh.tufts.size(), style.tufts.size()) << name;
    for (const tuft::TuftRange& range : mesh.tufts) {
      const tuft::test::TopologyReport report = tuft::test::checkTopology(mesh, range);
      EXPECT_TRUE(report.closedManifold())
          << name << ": tuft " << range.tuftId << ": " << report.boundaryEdges
          << " boundary edges, " << report.nonManifoldVertices << " non-manifold vertices";
    }
  }
}

TEST(FillOnMannequin, BakedSampleDrawsTheSameTufts) {
  const tuft::Project project = sample("anime-fill");
  const tuft::Project baked = tuft::bakeAllFills(project, mannequin());
  EXPECT_TRUE(baked.fills.empty());
  EXPECT_NO_THROW(tuft::validateProject(baked, "baked anime-fill"));
  EXPECT_EQ(tuft::expandHairstyle(baked, mannequin()).tufts,
            tuft::expandHairstyle(project, mannequin()).tufts);
}

namespace {

// Control points of the generated crown and neck tufts that lie inside the head: nearer to H
// than the scalp along their ray from H.
std::size_t pointsInsideTheHead(const tuft::Hairstyle& style, std::size_t& counted) {
  const tuft::Vec3 h = mannequin().center();
  const double tolerance = 1e-9 * glm::length(h) + 1e-9;
  std::size_t inside = 0;
  counted = 0;
  for (const tuft::Tuft& t : style.tufts) {
    if (!t.fill ||
        (t.name.find(" D") == std::string::npos && t.name.find(" U") == std::string::npos))
      continue;
    for (const tuft::Vec3& p : t.points) {
      ++counted;
      const auto hit = mannequin().scalpPoint(p - h);
      if (hit && glm::length(p - h) < glm::length(hit->point - h) - tolerance) ++inside;
    }
  }
  return inside;
}

} // namespace

TEST(FillOnMannequin, FollowScalpKeepsCrownAndNeckTuftsOutOfTheHead) {
  // Fig. 11 (f): 36 neck tufts. The paper's rigid rotation about H carries the lower ones into
  // the nape, which is narrower than the back of the head.
  tuft::Project project = sample("fig11f");
  std::size_t counted = 0;
  const tuft::Hairstyle rigid = tuft::expandHairstyle(project, mannequin());
  const std::size_t rigidInside = pointsInsideTheHead(rigid, counted);
  EXPECT_GT(rigidInside, 0u);
  ASSERT_GT(counted, 100u);

  project.fills[0].followScalp = true;
  const tuft::Hairstyle following = tuft::expandHairstyle(project, mannequin());
  EXPECT_EQ(pointsInsideTheHead(following, counted), 0u);
  // The same tufts, rooted at the same points: only the points after the root move.
  ASSERT_EQ(following.tufts.size(), rigid.tufts.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < rigid.tufts.size(); ++i) {
    EXPECT_EQ(following.tufts[i].name, rigid.tufts[i].name);
    EXPECT_LT(glm::length(following.tufts[i].points[0] - rigid.tufts[i].points[0]), 1e-9);
    if (following.tufts[i].points != rigid.tufts[i].points) ++moved;
  }
  EXPECT_EQ(moved, std::size_t(following.fills[0].neck + following.fills[0].crown));
  std::printf("fig11f: %zu of %zu crown and neck control points inside the head when rotated "
              "rigidly, none with followScalp\n",
              rigidInside, counted);
}
