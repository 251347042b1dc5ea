// The edit of the hairstyle's spring-bone settings (tuft/edits.h, editSpringSettings): the
// modeler's Swing panel changes stiffness, gravity power and drag through it.

#include "tuft/edits.h"

#include <gtest/gtest.h>

using tuft::Project;
using tuft::SpringSettings;

TEST(SpringEdits, AProjectWithoutSpringSettingsStartsFromTheDefaults) {
  Project project;
  project.name = "plain";
  ASSERT_FALSE(project.settings.spring.has_value());
  const Project edited =
      tuft::editSpringSettings(project, [](SpringSettings& s) { s.stiffness = 2.5; });
  ASSERT_TRUE(edited.settings.spring.has_value());
  SpringSettings expected; // gravityPower 0.2, gravityDir (0, 0, -1), dragForce 0.4, ...
  expected.stiffness = 2.5;
  EXPECT_EQ(*edited.settings.spring, expected);
  EXPECT_EQ(edited.settings.spring->gravityPower, 0.2);
  EXPECT_EQ(edited.settings.spring->dragForce, 0.4);
  // Nothing else changed, and the input is untouched.
  Project back = edited;
  back.settings.spring.reset();
  EXPECT_EQ(back, project);
  EXPECT_FALSE(project.settings.spring.has_value());
}

TEST(SpringEdits, SetSettingsKeepTheirOtherFields) {
  Project project;
  SpringSettings set;
  set.stiffness = 0.5;
  set.gravityPower = 1.5;
  set.gravityDir = {0, 1, 0};
  set.dragForce = 0.9;
  set.hitRadiusScale = 2.0;
  project.settings.spring = set;
  const Project edited =
      tuft::editSpringSettings(project, [](SpringSettings& s) { s.dragForce = 0.1; });
  SpringSettings expected = set;
  expected.dragForce = 0.1;
  EXPECT_EQ(*edited.settings.spring, expected);
  EXPECT_EQ(project.settings.spring->dragForce, 0.9);
  // An edit that sets what was there gives the same project.
  EXPECT_EQ(tuft::editSpringSettings(project, [](SpringSettings& s) { s.stiffness = 0.5; }),
            project);
}
