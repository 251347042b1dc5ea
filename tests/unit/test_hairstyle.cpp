// Tests of the hairstyle (tuft/hairstyle.h): the user's tufts and every fill's output in order
// and numbered, the fill named in errors, baking, and the sweep input of each tuft.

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

// --- the hairstyle -------------------------------------------------------------------------

TEST(ExpandHairstyle, UserTuftsFirstThenFillsNumberedInOrder) {
  const Project project = twoFillProject();
  const tuft::Hairstyle style = tuft::expandHairstyle(project, sphereHead());
  ASSERT_EQ(style.fills.size(), 2u);
  const FillResult r1 = tuft::generateFill(project.fills[0], project.tufts[0], project.tufts[1],
                                           sphereHead(), project.settings);
  const FillResult r2 = tuft::generateFill(project.fills[1], project.tufts[2], project.tufts[2],
                                           sphereHead(), project.settings);
  EXPECT_EQ(style.fills[0].fillId, 1);
  EXPECT_EQ(style.fills[0].around, int(r1.around.size()));
  EXPECT_EQ(style.fills[0].crown, int(r1.crown.size()));
  EXPECT_EQ(style.fills[0].neck, int(r1.neck.size()));
  EXPECT_EQ(style.fills[1].fillId, 4);
  EXPECT_EQ(style.fills[1].neck, int(r2.neck.size()));
  std::vector<Tuft> expected = project.tufts;
  for (const FillResult* r : {&r1, &r2})
    for (const Tuft* t : allTufts(*r)) expected.push_back(*t);
  ASSERT_EQ(style.tufts.size(), expected.size());
  // User tufts unchanged; generated ids 6, 7, ... after the largest user id (5), in order.
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (i >= project.tufts.size()) expected[i].id = std::int32_t(6 + i - project.tufts.size());
    EXPECT_EQ(style.tufts[i], expected[i]) << i;
  }
  EXPECT_EQ(style.tufts[3].name, "fill 1 W1");
  EXPECT_EQ(style.tufts[3].id, 6);
}

TEST(ExpandHairstyle, EachGeneratedTuftNamesItsFill) {
  Project project = twoFillProject();
  project.tufts[1].fill = 4; // a baked tuft: a user tuft whatever fill made it once
  const tuft::Hairstyle style = tuft::expandHairstyle(project, sphereHead());
  ASSERT_EQ(style.userTufts, 3u);
  const std::size_t first =
      static_cast<std::size_t>(style.fills[0].around + style.fills[0].crown + style.fills[0].neck);
  for (std::size_t i = 0; i < style.tufts.size(); ++i) {
    const std::optional<std::int32_t> fill = style.generatingFill(i);
    if (i < 3)
      EXPECT_FALSE(fill.has_value()) << i;
    else
      EXPECT_EQ(fill, i < 3 + first ? 1 : 4) << i;
  }
}

TEST(ExpandHairstyle, ErrorsNameTheFill) {
  Project project = twoFillProject();
  project.fills[1].start = 9;
  EXPECT_EQ(invalidInputMessage([&] { tuft::expandHairstyle(project, sphereHead()); }),
            "fills[1]: start tuft 9 does not exist");
  project = twoFillProject();
  project.fills[0].end = 11;
  EXPECT_EQ(invalidInputMessage([&] { tuft::expandHairstyle(project, sphereHead()); }),
            "fills[0]: end tuft 11 does not exist");
  project = twoFillProject();
  project.fills[1].mD = 0;
  EXPECT_EQ(invalidInputMessage([&] { tuft::expandHairstyle(project, sphereHead()); }),
            "fills[1]: density mD = 0 is outside 1..100");
}

TEST(BakeFills, RoundTrip) {
  const Project project = twoFillProject();
  const tuft::Hairstyle style = tuft::expandHairstyle(project, sphereHead());
  const Project baked = tuft::bakeAllFills(project, sphereHead());
  EXPECT_TRUE(baked.fills.empty());
  EXPECT_EQ(baked.tufts, style.tufts);
  EXPECT_EQ(baked.name, project.name);
  EXPECT_EQ(baked.settings, project.settings);
  for (std::size_t i = project.tufts.size(); i < baked.tufts.size(); ++i)
    EXPECT_TRUE(baked.tufts[i].fill.has_value()) << i;
  EXPECT_NO_THROW(tuft::validateProject(baked, "baked"));
  // Baking again changes nothing, and the baked hairstyle draws the same tufts.
  EXPECT_EQ(tuft::bakeAllFills(baked, sphereHead()), baked);
  EXPECT_EQ(tuft::expandHairstyle(baked, sphereHead()).tufts, style.tufts);
  // Through the file format and back.
  EXPECT_EQ(tuft::parseProject(tuft::serializeProject(baked), "baked"), baked);
}

TEST(HairGeometry, OnePerTuftInOrder) {
  const Project project = twoFillProject();
  const tuft::Hairstyle style = tuft::expandHairstyle(project, sphereHead());
  const std::vector<tuft::TuftGeometry> geometry =
      tuft::hairGeometry(style.tufts, project.settings);
  ASSERT_EQ(geometry.size(), style.tufts.size());
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    EXPECT_EQ(geometry[i].id, style.tufts[i].id);
    EXPECT_EQ(geometry[i].controlPoints, style.tufts[i].points);
    EXPECT_DOUBLE_EQ(geometry[i].maxDiameter, style.tufts[i].d * project.settings.diameterScale);
  }
}
