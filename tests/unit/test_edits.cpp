// The project edits (tuft/edits.h): ids, names, the fill cascade, geometry on a box head whose
// scalp points are known exactly, baking, and head paths when a project moves.

#include "tuft/edits.h"

#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/profile.h"
#include "tuft/projection_plane.h"

#include "fills.h"
#include "messages.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using tuft::EditResult;
using tuft::Fill;
using tuft::HeadSurface;
using tuft::Project;
using tuft::Tuft;
using tuft::Vec3;
using tuft::test::invalidInputMessage;

namespace {

// A cube of side 20 around H = 0: the ray from H in direction v leaves it where the largest
// coordinate of v reaches 10, so scalp points are known exactly.
const HeadSurface& boxHead() {
  static const HeadSurface head(tuft::test::box(Vec3(-10.0), Vec3(10.0)));
  return head;
}

Tuft lock(std::int32_t id, std::vector<Vec3> points, const std::string& name = "lock") {
  Tuft t;
  t.id = id;
  t.name = name;
  t.points = std::move(points);
  return t;
}

Fill fill(std::int32_t id, std::int32_t start, std::int32_t end) {
  Fill f;
  f.id = id;
  f.name = "fill " + std::to_string(id);
  f.start = start;
  f.end = end;
  return f;
}

// Tufts 1, 2, 3 on the top of the box; fills 1 (1 to 2), 2 (around from 3), 3 (2 to 3).
Project threeTufts() {
  Project project;
  project.tufts = {lock(1, {{0, 0, 10}, {0, 0, 12}}), lock(2, {{2, 0, 10}, {2, 0, 12}}),
                   lock(3, {{4, 0, 10}, {4, 0, 12}})};
  project.fills = {fill(1, 1, 2), fill(2, 3, 3), fill(3, 2, 3)};
  return project;
}

void expectNear(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(Edits, AddTuftTakesTheNextIdAndANameWhenItHasNone) {
  const Project before = threeTufts();
  const EditResult added = tuft::addTuft(before, lock(0, {{6, 0, 10}, {6, 0, 12}}, ""));
  EXPECT_EQ(added.id, 4);
  ASSERT_EQ(added.project.tufts.size(), 4u);
  EXPECT_EQ(added.project.tufts.back().id, 4);
  EXPECT_EQ(added.project.tufts.back().name, "Tuft 4");
  EXPECT_EQ(before, threeTufts()); // the input is untouched
  // A name given is kept; the id given is not (ids are the project's to hand out).
  EXPECT_EQ(
      tuft::addTuft(before, lock(99, {{6, 0, 10}, {6, 0, 12}}, "fringe")).project.tufts[3].name,
      "fringe");
  EXPECT_EQ(invalidInputMessage([&] {
              tuft::addTuft(before, lock(0, {{6, 0, 10}}));
            }),
            "a tuft needs at least 2 control points, got 1");
}

TEST(Edits, DeleteTuftRemovesTheFillsThatUseIt) {
  const EditResult deleted = tuft::deleteTuft(threeTufts(), 2);
  ASSERT_EQ(deleted.project.tufts.size(), 2u);
  EXPECT_EQ(deleted.project.tufts[0].id, 1);
  EXPECT_EQ(deleted.project.tufts[1].id, 3);
  // Fill 1 ended at tuft 2 and fill 3 started there; fill 2 goes around tuft 3 and stays.
  EXPECT_EQ(deleted.removedFills, (std::vector<std::int32_t>{1, 3}));
  ASSERT_EQ(deleted.project.fills.size(), 1u);
  EXPECT_EQ(deleted.project.fills[0].id, 2);
  EXPECT_EQ(deleted.id, 0);
  EXPECT_TRUE(tuft::deleteTuft(threeTufts(), 1).removedFills == std::vector<std::int32_t>{1});
  EXPECT_EQ(invalidInputMessage([] { tuft::deleteTuft(threeTufts(), 9); }),
            "tuft 9 does not exist");
}

TEST(Edits, UpdateAndEditTuftReplaceOneTuft) {
  Tuft edited = threeTufts().tufts[1];
  edited.d = 80;
  edited.color = {10, 20, 30};
  const Project updated = tuft::updateTuft(threeTufts(), edited);
  EXPECT_EQ(updated.tufts[1], edited);
  EXPECT_EQ(updated.tufts[0], threeTufts().tufts[0]);
  EXPECT_EQ(tuft::editTuft(threeTufts(), 2,
                           [](Tuft& t) {
                             t.d = 80;
                             t.color = {10, 20, 30};
                           }),
            updated);
  edited.id = 7;
  EXPECT_EQ(invalidInputMessage([&] { tuft::updateTuft(threeTufts(), edited); }),
            "tuft 7 does not exist");
  EXPECT_EQ(invalidInputMessage([] { tuft::editTuft(threeTufts(), 1, [](Tuft& t) { t.id = 3; }); }),
            "tuft 1: an edit changed its id");
}

TEST(Edits, DuplicateTurnsTenDegreesAboutTheVerticalThroughH) {
  Project project = threeTufts();
  project.tufts[2] = lock(3, {{3, 0, 10}, {5, 0, 12}});
  project.tufts[2].fill = 7; // a baked tuft: its copy is a tuft of the user's
  const EditResult copy = tuft::duplicateTuft(project, 3, boxHead());
  EXPECT_EQ(copy.id, 4);
  ASSERT_EQ(copy.project.tufts.size(), 4u);
  const Tuft& t = copy.project.tufts[3];
  EXPECT_EQ(t.id, 4);
  EXPECT_EQ(t.name, "lock copy");
  EXPECT_FALSE(t.fill.has_value());
  // cos 10 deg = 0.984807753012208, sin 10 deg = 0.173648177666930; the turned root stays on
  // the top face z = 10, so the snap onto the scalp moves nothing.
  ASSERT_EQ(t.points.size(), 2u);
  expectNear(t.points[0], {3 * 0.984807753012208, 3 * 0.173648177666930, 10});
  expectNear(t.points[1], {5 * 0.984807753012208, 5 * 0.173648177666930, 12});
  EXPECT_EQ(copy.project.tufts[2], project.tufts[2]);
}

TEST(Edits, MirrorIsInThePlaneXEqualsHx) {
  Project project;
  project.name = "p";
  project.tufts = {lock(1, {{4, 2, 10}, {6, 1, 12}, {7, -1, 11}})};
  const EditResult mirrored = tuft::mirrorTuft(project, 1, boxHead());
  EXPECT_EQ(mirrored.id, 2);
  const Tuft& t = mirrored.project.tufts.at(1);
  EXPECT_EQ(t.name, "lock mirrored");
  expectNear(t.points[0], {-4, 2, 10});
  expectNear(t.points[1], {-6, 1, 12});
  expectNear(t.points[2], {-7, -1, 11});
  EXPECT_EQ(invalidInputMessage([&] { tuft::mirrorTuft(project, 2, boxHead()); }),
            "tuft 2 does not exist");
  // An unnamed source gives its copies a name that says where they come from.
  Project unnamed = project;
  unnamed.tufts[0].name.clear();
  EXPECT_EQ(tuft::mirrorTuft(unnamed, 1, boxHead()).project.tufts[1].name, "Tuft 1 mirrored");
}

TEST(Edits, SnapRootToScalpMovesTheStrokeRigidly) {
  // The root 2 below the top face: the ray from H through it leaves the box at (0, 1.25, 10).
  Tuft t = lock(1, {{0, 1, 8}, {0, 2, 9}, {1, 2, 12}});
  tuft::snapRootToScalp(t, boxHead());
  expectNear(t.points[0], {0, 1.25, 10});
  expectNear(t.points[1], {0, 2.25, 11});
  expectNear(t.points[2], {1, 2.25, 14});
  // A root at H has no direction: nothing moves.
  Tuft atCentre = lock(1, {{0, 0, 0}, {0, 0, 12}});
  tuft::snapRootToScalp(atCentre, boxHead());
  EXPECT_EQ(atCentre.points[0], Vec3(0.0));
}

TEST(Edits, MoveControlPointKeepsTheRootOnTheScalp) {
  const Project project = threeTufts();
  // Any point but the root goes where it is put.
  const Project moved = tuft::moveControlPoint(project, 2, 1, {3, 1, 13}, boxHead());
  EXPECT_EQ(moved.tufts[1].points[1], Vec3(3, 1, 13));
  EXPECT_EQ(moved.tufts[1].points[0], project.tufts[1].points[0]);
  // The root goes where the ray from H towards (2, 3, 4) leaves the box: 2.5 times as far.
  const Project rooted = tuft::moveControlPoint(project, 2, 0, {2, 3, 4}, boxHead());
  expectNear(rooted.tufts[1].points[0], {5, 7.5, 10});
  EXPECT_EQ(rooted.tufts[1].points[1], project.tufts[1].points[1]);
  EXPECT_EQ(invalidInputMessage([&] { tuft::moveControlPoint(project, 2, 2, {}, boxHead()); }),
            "tuft 2 has no control point 3 (it has 2)");
  EXPECT_EQ(invalidInputMessage([&] { tuft::moveControlPoint(project, 2, 0, {}, boxHead()); }),
            "tuft 2: the root must lie on the scalp, and no ray from the head's centre towards "
            "that point leaves the head");
}

TEST(Edits, TheFirstCurveProfileStartsAsTheProfileItHad) {
  Tuft t = lock(1, {{0, 0, 10}, {0, 0, 12}});
  t.p = 50;
  tuft::setProfileShape(t, tuft::ProfileShape::Curve);
  EXPECT_EQ(t.profile, tuft::ProfileShape::Curve);
  ASSERT_EQ(t.profileCurve.size(), tuft::kStartingProfileCurveValues);
  // The smooth profile peaking at the middle, D sin(pi s / (2 p')) before the peak, sampled
  // at s = 1/6, 2/6 .. 5/6 (curvePosition): 1/2, sqrt(3)/2, 1, sqrt(3)/2, 1/2.
  const std::vector<double> expected = {0.5, std::sqrt(3.0) / 2, 1.0, std::sqrt(3.0) / 2, 0.5};
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(t.profileCurve[i], expected[i], 1e-15) << i;
  // A curve the tuft already has is kept through other profiles.
  t.profileCurve = {0.5, 1.0};
  tuft::setProfileShape(t, tuft::ProfileShape::Linear);
  tuft::setProfileShape(t, tuft::ProfileShape::Curve);
  EXPECT_EQ(t.profileCurve, (std::vector<double>{0.5, 1.0}));
}

TEST(Edits, AddUpdateAndDeleteFills) {
  const EditResult added = tuft::addFill(threeTufts(), fill(0, 1, 3));
  EXPECT_EQ(added.id, 4);
  EXPECT_EQ(added.project.fills.back().id, 4);
  EXPECT_EQ(added.project.fills.back().name, "fill 0"); // a name given is kept
  Fill unnamed = fill(0, 1, 3);
  unnamed.name.clear();
  EXPECT_EQ(tuft::addFill(threeTufts(), unnamed).project.fills.back().name, "Fill 4");
  EXPECT_EQ(invalidInputMessage([] { tuft::addFill(threeTufts(), fill(0, 1, 8)); }),
            "new fill: its end tuft 8 is not a drawn tuft of the project");

  Fill changed = threeTufts().fills[1];
  changed.mW = 80;
  changed.followScalp = true;
  EXPECT_EQ(tuft::updateFill(threeTufts(), changed).fills[1], changed);
  changed.start = 6;
  EXPECT_EQ(invalidInputMessage([&] { tuft::updateFill(threeTufts(), changed); }),
            "fill 2: its start tuft 6 is not a drawn tuft of the project");
  changed.id = 5;
  EXPECT_EQ(invalidInputMessage([&] { tuft::updateFill(threeTufts(), changed); }),
            "fill 5 does not exist");

  const Project deleted = tuft::deleteFill(threeTufts(), 2);
  ASSERT_EQ(deleted.fills.size(), 2u);
  EXPECT_EQ(deleted.fills[0].id, 1);
  EXPECT_EQ(deleted.fills[1].id, 3);
  EXPECT_EQ(deleted.tufts, threeTufts().tufts);
  EXPECT_EQ(invalidInputMessage([] { tuft::deleteFill(threeTufts(), 9); }),
            "fill 9 does not exist");
}

TEST(Edits, BakingOneFillKeepsTheGeneratorsIdsAndNames) {
  using tuft::test::sphereHead;
  const Project project = tuft::test::twoFillProject();
  const tuft::Hairstyle live = tuft::expandHairstyle(project, sphereHead());

  // Baking fill 4 (the second) appends exactly the tufts the hairstyle draws for it.
  const Project second = tuft::bakeFill(project, 4, sphereHead());
  ASSERT_EQ(second.fills.size(), 1u);
  EXPECT_EQ(second.fills[0].id, 1);
  std::vector<Tuft> ofFill4;
  for (std::size_t i = project.tufts.size(); i < live.tufts.size(); ++i)
    if (live.tufts[i].fill == 4) ofFill4.push_back(live.tufts[i]);
  ASSERT_EQ(ofFill4.size(), static_cast<std::size_t>(live.fills[1].around + live.fills[1].crown +
                                                     live.fills[1].neck));
  ASSERT_EQ(second.tufts.size(), project.tufts.size() + ofFill4.size());
  for (std::size_t i = 0; i < ofFill4.size(); ++i)
    EXPECT_EQ(second.tufts[project.tufts.size() + i], ofFill4[i]) << i;
  EXPECT_EQ(second.tufts.back().name.rfind("fill 4 ", 0), 0u) << second.tufts.back().name;
  EXPECT_NO_THROW(tuft::validateProject(second, "baked"));

  // Baking the fills one by one in order is baking them all: the same ids and names.
  const Project first = tuft::bakeFill(project, 1, sphereHead());
  EXPECT_EQ(tuft::bakeFill(first, 4, sphereHead()), tuft::bakeAllFills(project, sphereHead()));
  // A baked fill draws what it drew live.
  EXPECT_EQ(tuft::expandHairstyle(first, sphereHead()).tufts.size(), live.tufts.size());

  EXPECT_EQ(invalidInputMessage([&] { tuft::bakeFill(project, 2, sphereHead()); }),
            "fill 2 does not exist");
}

TEST(Edits, HeadPathsFollowTheProjectToAnotherFolder) {
  Project project;
  project.head.builtin.clear();
  project.head.path = "heads/h.obj";
  EXPECT_EQ(tuft::withAbsoluteHeadPath(project, "/a/b").head.path, "/a/b/heads/h.obj");
  EXPECT_EQ(tuft::withAbsoluteHeadPath(project, "/a/b/./c/..").head.path, "/a/b/heads/h.obj");
  const Project absolute = tuft::withAbsoluteHeadPath(project, "/a/b");
  EXPECT_EQ(tuft::withAbsoluteHeadPath(absolute, "/x").head.path, "/a/b/heads/h.obj");
  EXPECT_EQ(tuft::withHeadPathRelativeTo(absolute, "/a/c").head.path, "../b/heads/h.obj");

  // Written into a folder above the head file: the path names it from there.
  EXPECT_EQ(tuft::relocateProject(project, "/a/b", "/a/x.tuft.json").head.path, "b/heads/h.obj");
  EXPECT_EQ(tuft::relocateProject(project, "/a/b", "/a/b/y.tuft.json").head.path, "heads/h.obj");
  EXPECT_EQ(tuft::relocateProject(absolute, "", "/a/b/heads/z.tuft.json").head.path, "h.obj");
  // Written beside it, in another folder: refused, saying where it could go.
  EXPECT_EQ(
      invalidInputMessage([&] { tuft::relocateProject(project, "/a/b", "/a/c/z.tuft.json"); }),
      "/a/c/z.tuft.json: the head file /a/b/heads/h.obj would lie outside the project's "
      "folder (head paths stay inside it); write the project into /a/b/heads or a folder "
      "above it");

  // A builtin head goes anywhere.
  const Project builtin;
  EXPECT_EQ(tuft::relocateProject(builtin, "/a/b", "/c/z.tuft.json"), builtin);
  EXPECT_EQ(tuft::withAbsoluteHeadPath(builtin, "/a"), builtin);
}

TEST(ProjectionPlane, TheViewRayMeetsThePlaneThroughTheRoot) {
  // The plane x + y = 2 (through (1, 1, 0), normal (1, 1, 0)); the ray from (0, 0, 5) along
  // (1, 0, -1) meets it at t = 2: (2, 0, 3).
  const auto hit = tuft::rayOnPlane({0, 0, 5}, {1, 0, -1}, {1, 1, 0}, {1, 1, 0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, Vec3(2, 0, 3));
  // Behind the ray's origin, parallel to the plane, or on it: no point.
  EXPECT_FALSE(tuft::rayOnPlane({0, 0, 5}, {-1, 0, 0}, {1, 1, 0}, {1, 1, 0}).has_value());
  EXPECT_FALSE(tuft::rayOnPlane({0, 0, 5}, {1, -1, 0}, {1, 1, 0}, {1, 1, 0}).has_value());
  EXPECT_FALSE(tuft::rayOnPlane({1, 1, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}).has_value());
}
