// Edits of several tufts at once (tuft/selection_edits.h): the transform about H with the roots
// kept on the scalp of the bundled mannequin, the property edit and the deletion of a selection.
#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/selection_edits.h"

#include "mannequin.h"
#include "messages.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using namespace tuft;
using tuft::test::invalidInputMessage;
using tuft::test::mannequinSurface;

// A tuft whose root is the mannequin's scalp point in the direction `direction` from H (the
// origin), its other points `rise` apart along the outward direction and a sideways bend.
Tuft scalpTuft(std::int32_t id, const Vec3& direction) {
  const std::optional<SurfaceHit> hit = mannequinSurface().scalpPoint(direction);
  EXPECT_TRUE(hit);
  const Vec3 root = hit->point;
  const Vec3 out = glm::normalize(direction);
  Tuft tuft;
  tuft.id = id;
  tuft.name = "tuft " + std::to_string(id);
  tuft.points = {root, root + 1.5 * out + Vec3(0.25, 0, -0.5),
                 root + 2.5 * out + Vec3(0.5, 0.125, -2)};
  return tuft;
}

// Three tufts round the mannequin (1 on the right, 2 its mirror twin, 3 at the back).
Project threeTufts() {
  Project project;
  project.name = "selection";
  project.tufts = {scalpTuft(1, Vec3(0.6, -0.4, 0.7)), scalpTuft(2, Vec3(-0.6, -0.4, 0.7)),
                   scalpTuft(3, Vec3(0.1, 0.9, 0.4))};
  project.tufts[0].mirrorOf = 2;
  project.tufts[1].mirrorOf = 1;
  return project;
}

void expectNear(const Vec3& actual, const Vec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

SelectionTransform scaled(double s) {
  SelectionTransform t;
  t.scale = s;
  return t;
}

SelectionTransform turned(double degrees, const Vec3& axis = Vec3(0, 0, 1)) {
  SelectionTransform t;
  t.turnDegrees = degrees;
  t.axis = axis;
  return t;
}

SelectionTransform moved(const Vec3& offset) {
  SelectionTransform t;
  t.offset = offset;
  return t;
}

} // namespace

TEST(SelectionTransform, IsIdentity) {
  EXPECT_TRUE(SelectionTransform{}.isIdentity());
  EXPECT_FALSE(scaled(2).isIdentity());
  EXPECT_FALSE(turned(1e-9).isIdentity());
  EXPECT_FALSE(moved(Vec3(0, 0, 1e-300)).isIdentity());
  SelectionTransform axisOnly;
  axisOnly.axis = Vec3(1, 0, 0); // no turn: the axis changes nothing
  EXPECT_TRUE(axisOnly.isIdentity());
}

TEST(SelectionTransform, TransformPointScalesTurnsThenMoves) {
  const Vec3 c(1, 2, 3);
  SelectionTransform t;
  t.scale = 2;
  t.turnDegrees = 90;
  t.offset = Vec3(0, 0, 1);
  // (2, 2, 3): scaled to (3, 2, 3), turned a quarter counter-clockwise about Z to (1, 4, 3),
  // moved to (1, 4, 4).
  expectNear(transformPoint(t, c, Vec3(2, 2, 3)), Vec3(1, 4, 4), 1e-15);
  // About X through c: +Y goes to +Z.
  expectNear(transformPoint(turned(90, Vec3(2, 0, 0)), c, c + Vec3(0, 1, 0)), c + Vec3(0, 0, 1),
             1e-15);
  // About -Z: clockwise seen from above.
  expectNear(transformPoint(turned(90, Vec3(0, 0, -3)), c, c + Vec3(1, 0, 0)), c + Vec3(0, -1, 0),
             1e-15);
  // About the diagonal (1, 1, 1): a third of a turn cycles the axes.
  expectNear(transformPoint(turned(120, Vec3(1, 1, 1)), c, c + Vec3(1, 0, 0)), c + Vec3(0, 1, 0),
             1e-15);
  // A tiny or a huge axis is a direction all the same.
  expectNear(transformPoint(turned(90, Vec3(1e-300, 0, 0)), c, c + Vec3(0, 1, 0)),
             c + Vec3(0, 0, 1), 1e-15);
  expectNear(transformPoint(turned(120, Vec3(1e300, 1e300, 1e300)), c, c + Vec3(1, 0, 0)),
             c + Vec3(0, 1, 0), 1e-15);
  // The identity gives the point back, bit for bit.
  const Vec3 p(0.1, -0.7, 1.0 / 3.0);
  EXPECT_EQ(transformPoint(SelectionTransform{}, c, p), p);
}

TEST(SelectionEdits, ScaleKeepsTheRootAndScalesAboutIt) {
  const Project project = threeTufts();
  const Project edited = transformTufts(project, {1}, scaled(2), mannequinSurface());
  const Tuft& before = project.tufts[0];
  const Tuft& after = edited.tufts[0];
  ASSERT_EQ(after.points.size(), before.points.size());
  const Vec3 root = before.points[0];
  expectNear(after.points[0], root, 1e-12);
  for (std::size_t i = 1; i < before.points.size(); ++i)
    expectNear(after.points[i], root + 2.0 * (before.points[i] - root), 1e-9);
  // Half the size: the same rule.
  const Project half = transformTufts(project, {1}, scaled(0.5), mannequinSurface());
  expectNear(half.tufts[0].points[0], root, 1e-12);
  for (std::size_t i = 1; i < before.points.size(); ++i)
    expectNear(half.tufts[0].points[i], root + 0.5 * (before.points[i] - root), 1e-9);
}

TEST(SelectionEdits, TurnSlidesTheRootRoundTheHead) {
  const Project project = threeTufts();
  const Project edited = transformTufts(project, {1, 3}, turned(90), mannequinSurface());
  for (const std::size_t i : {std::size_t(0), std::size_t(2)}) {
    const Tuft& before = project.tufts[i];
    const Tuft& after = edited.tufts[i];
    const Vec3 r = before.points[0];
    // The root is the scalp point a quarter turn counter-clockwise (seen from above) round H.
    const Vec3 expectedRoot = mannequinSurface().scalpPoint(Vec3(-r.y, r.x, r.z))->point;
    expectNear(after.points[0], expectedRoot, 1e-9);
    EXPECT_GT(glm::length(after.points[0] - r), 1.0); // it did move
    // The stroke turned with it, rigidly.
    for (std::size_t k = 1; k < before.points.size(); ++k) {
      const Vec3 d = before.points[k] - r;
      expectNear(after.points[k] - after.points[0], Vec3(-d.y, d.x, d.z), 1e-9);
    }
  }
}

TEST(SelectionEdits, TurnAboutZIsDuplicatesTurn) {
  const Project project = threeTufts();
  const Project edited =
      transformTufts(project, {3}, turned(kDuplicateTurnDegrees), mannequinSurface());
  const EditResult copy = duplicateTuft(project, 3, mannequinSurface());
  EXPECT_EQ(edited.tufts[2].points, copy.project.findTuft(copy.id)->points); // bit for bit
}

TEST(SelectionEdits, OffsetMovesRigidlyThenSnaps) {
  const Project project = threeTufts();
  const Vec3 offset(0.25, -0.5, 1.0);
  const Project edited = transformTufts(project, {1}, moved(offset), mannequinSurface());
  const Tuft& before = project.tufts[0];
  const Vec3 root = mannequinSurface().scalpPoint(before.points[0] + offset)->point;
  const Vec3 shift = root - before.points[0];
  EXPECT_GT(glm::length(shift - offset), 1e-3); // the snap did something
  for (std::size_t k = 0; k < before.points.size(); ++k)
    expectNear(edited.tufts[0].points[k], before.points[k] + shift, 1e-12);
}

TEST(SelectionEdits, OnlyTheSelectionMoves) {
  const Project project = threeTufts();
  SelectionTransform t;
  t.scale = 1.5;
  t.turnDegrees = -30;
  t.offset = Vec3(0, 0, 0.5);
  const Project edited = transformTufts(project, {1, 1}, t, mannequinSurface());
  EXPECT_NE(edited.tufts[0].points, project.tufts[0].points);
  Project expected = project;
  expected.tufts[0] = edited.tufts[0];
  EXPECT_EQ(edited, expected); // the twin (2) and tuft 3 as they were; the link kept
  EXPECT_EQ(edited.tufts[0].mirrorOf, 2);
  // A repeated id counts once.
  EXPECT_EQ(edited, transformTufts(project, {1}, t, mannequinSurface()));
  // The identity changes nothing.
  EXPECT_EQ(transformTufts(project, {1, 2, 3}, SelectionTransform{}, mannequinSurface()), project);
}

TEST(SelectionEdits, TransformErrors) {
  const Project project = threeTufts();
  const HeadSurface& head = mannequinSurface();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto error = [&](const std::vector<std::int32_t>& ids, const SelectionTransform& t) {
    return invalidInputMessage([&] { transformTufts(project, ids, t, head); });
  };
  EXPECT_EQ(error({1, 9}, scaled(2)), "tuft 9 does not exist");
  EXPECT_EQ(error({}, scaled(2)), "no tufts selected");
  EXPECT_EQ(error({1}, scaled(0)), "the scale must be a finite number above 0, got 0");
  EXPECT_EQ(error({1}, scaled(-2)), "the scale must be a finite number above 0, got -2");
  EXPECT_EQ(error({1}, scaled(nan)), "the scale must be a finite number above 0, got nan");
  EXPECT_EQ(error({1}, scaled(inf)), "the scale must be a finite number above 0, got inf");
  EXPECT_EQ(error({1}, turned(nan)), "the turn must be a finite number of degrees, got nan");
  EXPECT_EQ(error({1}, turned(90, Vec3(0, nan, 1))), "the turn's axis must be finite");
  EXPECT_EQ(error({1}, turned(90, Vec3(0.0))), "the turn's axis has no direction (it is zero)");
  EXPECT_EQ(error({1}, turned(90, Vec3(-0.0, 0, -0.0))),
            "the turn's axis has no direction (it is zero)");
  EXPECT_EQ(error({1}, moved(Vec3(0, 0, inf))), "the offset must be finite");
  // A zero axis without a turn is no error: an offset alone.
  EXPECT_NO_THROW(transformTufts(project, {1}, turned(0, Vec3(0.0)), head));
}

TEST(SelectionEdits, EditTuftsInProjectOrder) {
  const Project project = threeTufts();
  std::vector<std::int32_t> order;
  const Project edited = editTufts(project, {3, 1, 3}, [&](Tuft& t) {
    order.push_back(t.id);
    t.d = 10;
  });
  EXPECT_EQ(order, (std::vector<std::int32_t>{1, 3}));
  Project expected = project;
  expected.tufts[0].d = 10;
  expected.tufts[2].d = 10;
  EXPECT_EQ(edited, expected);
  EXPECT_EQ(invalidInputMessage([&] {
              editTufts(project, {1, 7}, [](Tuft& t) { t.d = 1; });
            }),
            "tuft 7 does not exist");
  EXPECT_EQ(invalidInputMessage([&] { editTufts(project, {}, [](Tuft& t) { t.d = 1; }); }),
            "no tufts selected");
  EXPECT_EQ(invalidInputMessage([&] { editTufts(project, {2}, [](Tuft& t) { t.id = 5; }); }),
            "tuft 2: an edit changed its id");
}

TEST(SelectionEdits, DeleteTuftsWithTheirFills) {
  Project project = threeTufts();
  Tuft fourth = scalpTuft(4, Vec3(0, -1, 0.2));
  project.tufts.push_back(fourth);
  const auto fill = [](std::int32_t id, std::int32_t start, std::int32_t end) {
    Fill f;
    f.id = id;
    f.start = start;
    f.end = end;
    return f;
  };
  project.fills = {fill(5, 2, 4), fill(6, 4, 3), fill(7, 1, 1), fill(8, 2, 2)};
  TuftGroup group;
  group.id = 1;
  group.name = "g";
  group.tufts = {4, 1, 2};
  project.groups = {group};

  const EditResult result = deleteTufts(project, {3, 1, 3});
  EXPECT_EQ(result.id, 0);
  EXPECT_EQ(result.removedFills, (std::vector<std::int32_t>{6, 7})); // project order
  Project expected = project;
  expected.tufts = {project.tufts[1], project.tufts[3]};
  expected.tufts[0].mirrorOf.reset(); // its twin went
  expected.fills = {project.fills[0], project.fills[3]};
  expected.groups[0].tufts = {4, 2};
  EXPECT_EQ(result.project, expected);
  // The same as deleteTuft of each.
  EXPECT_EQ(result.project, deleteTuft(deleteTuft(project, 1).project, 3).project);

  EXPECT_EQ(invalidInputMessage([&] { deleteTufts(project, {1, 9}); }), "tuft 9 does not exist");
  EXPECT_EQ(invalidInputMessage([&] { deleteTufts(project, {}); }), "no tufts selected");
}
