// Baking fills (tuft/edits.h: bakeFill, bakeAllFills) keeps their rig and spring: each baked
// tuft carries its fill's `rig` and `spring` as its own (docs/project-format.md, "rig and
// spring"), so that its joint chain (buildRigs) and its spring settings (buildSpringRig) are
// exactly those it had while the fill was live. Fills without them bake as before.
#include "tuft/edits.h"
#include "tuft/hairstyle.h"
#include "tuft/project.h"
#include "tuft/rig.h"
#include "tuft/spring.h"

#include "fills.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace tuft;
using tuft::test::sphereHead;

// twoFillProject with rig and spring settings everywhere: the hairstyle's, each fill's, and a
// user tuft baked from fill 1 before (its own empty rig and one spring key of its own).
Project riggedFills() {
  Project project = tuft::test::twoFillProject();
  project.settings.rig = RigSettings{std::nullopt, 1.5};
  SpringSettings spring;
  spring.gravityPower = 0.5;
  spring.stiffness = 0.25;
  project.settings.spring = spring;
  project.fills[0].rig = RigSettings{9, std::nullopt};
  project.fills[0].spring =
      SpringOverrides{2.5, std::nullopt, Vec3(1.0, 0.0, 0.0), std::nullopt, std::nullopt};
  project.fills[1].rig = RigSettings{std::nullopt, 0.7};
  project.fills[1].spring =
      SpringOverrides{std::nullopt, std::nullopt, std::nullopt, 0.9, std::nullopt};
  Tuft earlier = tuft::test::hangingTuft(8, 1.2, 0.5, 45);
  earlier.fill = 1;
  earlier.rig = RigSettings{};
  earlier.spring = SpringOverrides{std::nullopt, std::nullopt, std::nullopt, 0.2, std::nullopt};
  project.tufts.push_back(earlier);
  return project;
}

struct Rigged {
  std::vector<TuftRig> chains;
  SpringRig springs;
};

Rigged rigOf(const Project& project) {
  const Hairstyle style = expandHairstyle(project, sphereHead());
  return {buildRigs(project, style, sphereHead().center()),
          buildSpringRig(project, style, sphereHead())};
}

// The same chains and spring settings, exactly, in the same order.
void expectSameRig(const Rigged& a, const Rigged& b, const std::string& what) {
  ASSERT_EQ(a.chains.size(), b.chains.size()) << what;
  for (std::size_t i = 0; i < a.chains.size(); ++i) {
    const TuftRig& x = a.chains[i];
    const TuftRig& y = b.chains[i];
    EXPECT_EQ(x.tuftId, y.tuftId) << what << " " << i;
    EXPECT_EQ(x.length, y.length) << what << " " << i;
    EXPECT_EQ(x.buried, y.buried) << what << " " << i;
    ASSERT_EQ(x.joints.size(), y.joints.size()) << what << " tuft " << x.tuftId;
    for (std::size_t j = 0; j < x.joints.size(); ++j) {
      EXPECT_EQ(x.joints[j].position, y.joints[j].position) << what << " " << i << " " << j;
      EXPECT_EQ(x.joints[j].arc, y.joints[j].arc) << what << " " << i << " " << j;
      EXPECT_EQ(x.joints[j].radius, y.joints[j].radius) << what << " " << i << " " << j;
    }
  }
  ASSERT_EQ(a.springs.chains.size(), b.springs.chains.size()) << what;
  for (std::size_t i = 0; i < a.springs.chains.size(); ++i) {
    const SpringChain& x = a.springs.chains[i];
    const SpringChain& y = b.springs.chains[i];
    EXPECT_EQ(x.tuftId, y.tuftId) << what << " " << i;
    EXPECT_TRUE(x.settings == y.settings) << what << " tuft " << x.tuftId;
    EXPECT_EQ(x.rest, y.rest) << what << " tuft " << x.tuftId;
    EXPECT_EQ(x.hitRadius, y.hitRadius) << what << " tuft " << x.tuftId;
  }
}

TEST(BakeRig, BakingAllFillsKeepsEveryChainAndSpring) {
  const Project project = riggedFills();
  const Rigged live = rigOf(project);
  const Project baked = bakeAllFills(project, sphereHead());
  ASSERT_TRUE(baked.fills.empty());
  expectSameRig(live, rigOf(baked), "bakeAllFills");

  // What the chains are: fill 1's tufts have 9 joints and the tail; the earlier baked tuft
  // takes fill 1's joints over its own empty rig, and keeps its own dragForce.
  const Hairstyle style = expandHairstyle(project, sphereHead());
  std::size_t ofFill1 = 0, ofFill4 = 0;
  for (std::size_t i = 0; i < style.tufts.size(); ++i) {
    const std::optional<std::int32_t> fill = style.generatingFill(i);
    if (fill == 1) {
      ++ofFill1;
      EXPECT_EQ(live.chains[i].joints.size(), 10u) << i;
      EXPECT_EQ(live.springs.chains[i].settings.stiffness, 2.5) << i;
      EXPECT_EQ(live.springs.chains[i].settings.gravityDir, Vec3(1.0, 0.0, 0.0)) << i;
      EXPECT_EQ(live.springs.chains[i].settings.dragForce, 0.4) << i;
    } else if (fill == 4) {
      ++ofFill4;
      EXPECT_EQ(live.springs.chains[i].settings.dragForce, 0.9) << i;
      EXPECT_EQ(live.springs.chains[i].settings.stiffness, 0.25) << i;
    }
  }
  EXPECT_GT(ofFill1, 0u);
  EXPECT_GT(ofFill4, 0u);
  const std::size_t earlier = project.tufts.size() - 1;
  EXPECT_EQ(live.chains[earlier].joints.size(), 10u);
  EXPECT_EQ(live.springs.chains[earlier].settings.dragForce, 0.2);
  EXPECT_EQ(live.springs.chains[earlier].settings.stiffness, 2.5);

  // The baked tufts carry the settings themselves.
  EXPECT_EQ(baked.tufts[earlier].rig, (RigSettings{9, std::nullopt}));
  EXPECT_EQ(baked.tufts[earlier].spring,
            (SpringOverrides{2.5, std::nullopt, Vec3(1.0, 0.0, 0.0), 0.2, std::nullopt}));
  for (std::size_t i = project.tufts.size(); i < baked.tufts.size(); ++i) {
    const Tuft& tuft = baked.tufts[i];
    ASSERT_TRUE(tuft.fill.has_value()) << i;
    EXPECT_EQ(tuft.rig, project.findFill(*tuft.fill)->rig) << i;
    EXPECT_EQ(tuft.spring, project.findFill(*tuft.fill)->spring) << i;
  }
  // The user tufts no fill made are as they were.
  for (std::size_t i = 0; i + 1 < project.tufts.size(); ++i)
    EXPECT_EQ(baked.tufts[i], project.tufts[i]) << i;

  // It saves and loads back the same, and bakes to itself.
  const Project back = parseProject(serializeProject(baked), "baked.tuft.json", "");
  EXPECT_EQ(back, baked);
  EXPECT_EQ(bakeAllFills(baked, sphereHead()), baked);
}

TEST(BakeRig, BakingOneFillKeepsEveryChainAndSpring) {
  const Project project = riggedFills();
  const Rigged live = rigOf(project);
  const Hairstyle style = expandHairstyle(project, sphereHead());
  for (const std::int32_t id : {1, 4}) {
    const Project baked = bakeFill(project, id, sphereHead());
    ASSERT_EQ(baked.fills.size(), 1u);
    // The user tufts and the baked fill's tufts, found by id (the baked ones are user tufts
    // now, before the other fill's generated ones; the other fill may generate otherwise
    // among more user tufts).
    const Rigged after = rigOf(baked);
    Rigged expected, found;
    for (std::size_t i = 0; i < live.chains.size(); ++i) {
      if (i >= style.userTufts && style.generatingFill(i) != id) continue;
      std::size_t j = 0;
      while (j < after.chains.size() && after.chains[j].tuftId != live.chains[i].tuftId) ++j;
      ASSERT_LT(j, after.chains.size()) << "tuft " << live.chains[i].tuftId;
      expected.chains.push_back(live.chains[i]);
      expected.springs.chains.push_back(live.springs.chains[i]);
      found.chains.push_back(after.chains[j]);
      found.springs.chains.push_back(after.springs.chains[j]);
    }
    EXPECT_GT(expected.chains.size(), project.tufts.size()) << id;
    expectSameRig(expected, found, "bakeFill " + std::to_string(id));
  }
  // One by one is all at once.
  EXPECT_EQ(bakeFill(bakeFill(project, 1, sphereHead()), 4, sphereHead()),
            bakeAllFills(project, sphereHead()));
}

TEST(BakeRig, FillsWithoutRigOrSpringBakeAsBefore) {
  Project project = tuft::test::twoFillProject();
  project.settings.rig = RigSettings{5, std::nullopt}; // the hairstyle's stays where it is
  const Project baked = bakeAllFills(project, sphereHead());
  for (const Tuft& tuft : baked.tufts) {
    EXPECT_FALSE(tuft.rig.has_value()) << tuft.id;
    EXPECT_FALSE(tuft.spring.has_value()) << tuft.id;
  }
  const std::string text = serializeProject(baked);
  EXPECT_EQ(text.find("\"rig\""), text.rfind("\"rig\"")); // settings.rig alone
  EXPECT_EQ(text.find("\"spring\""), std::string::npos);
  expectSameRig(rigOf(project), rigOf(baked), "no fill rig");
}

} // namespace
