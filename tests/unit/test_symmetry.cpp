// Mirror twins (tuft/symmetry.h, docs/project-format.md "mirrorOf"): making, propagating,
// deleting and unlinking twins on a box head whose scalp points are known exactly, and the
// file's mirrorOf key (round trip, the samples unchanged, every refused link).

#include "tuft/symmetry.h"

#include "tuft/error.h"

#include "messages.h"
#include "projects.h"
#include "shapes.h"

#include <gtest/gtest.h>

using tuft::EditResult;
using tuft::Fill;
using tuft::HeadSurface;
using tuft::Project;
using tuft::Tuft;
using tuft::Vec3;
using tuft::test::invalidInputMessage;

namespace {

// A box from (-8, -10, -10) to (12, 10, 10): H = (2, 0, 0), so the mirror plane is x = 2 and
// a point (x, y, z) mirrors to (4 - x, y, z). The box is symmetric about that plane, so a
// mirrored root on its top face (z = 10) stays on the scalp exactly.
const HeadSurface& boxHead() {
  static const HeadSurface head(tuft::test::box(Vec3(-8, -10, -10), Vec3(12, 10, 10)));
  return head;
}

Tuft lock(std::int32_t id, std::vector<Vec3> points, const std::string& name) {
  Tuft t;
  t.id = id;
  t.name = name;
  t.points = std::move(points);
  return t;
}

// Tuft 1 "left" on the top face at x = 6 with every property away from its default, tuft 2
// "other" and a fill from 1 to 2.
Project base() {
  Project project;
  project.name = "twins";
  Tuft left = lock(1, {{6, 2, 10}, {7.5, 1, 12}, {9, -1, 11.25}}, "left");
  left.d = 30;
  left.p = 70;
  left.profile = tuft::ProfileShape::Curve;
  left.profileCurve = {0.5, 1, 0.25};
  left.color = tuft::Color{0x20, 0x40, 0x60};
  left.style.shape = tuft::CrossSectionShape::Ellipse;
  left.style.flatness = 0.5;
  left.style.twist = 90;
  left.style.curl = {tuft::CurlKind::Spiral, 0.5, 2, 0.25};
  left.keepOutside = 0.125;
  left.rig = tuft::RigSettings{};
  left.rig->joints = 4;
  left.spring = tuft::SpringOverrides{};
  left.spring->stiffness = 0.75;
  project.tufts = {left, lock(2, {{0, 0, 10}, {0, 0, 13}}, "other")};
  Fill f;
  f.id = 1;
  f.name = "fill 1";
  f.start = 1;
  f.end = 2;
  project.fills = {f};
  return project;
}

// The ray from H to a root on the box's faces meets them within rounding (the scalp point of
// snapRootToScalp): coordinates agree to 1e-12 of the box's size 20.
constexpr double kRounding = 1e-12;

void expectPoints(const std::vector<Vec3>& actual, const std::vector<Vec3>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(actual[i][k], expected[i][k], kRounding) << "point " << i << ", axis " << k;
}

// Every property of `a` but id, name, mirrorOf, fill and points equals `b`'s.
void expectSameProperties(const Tuft& a, const Tuft& b) {
  Tuft c = b;
  c.id = a.id;
  c.name = a.name;
  c.mirrorOf = a.mirrorOf;
  c.fill = a.fill;
  c.points = a.points;
  EXPECT_EQ(a, c);
}

} // namespace

TEST(Symmetry, AddTwinMirrorsAboutXEqualsHxAndLinksBoth) {
  const EditResult made = tuft::addTwin(base(), 1, boxHead());
  EXPECT_EQ(made.id, 3);
  ASSERT_EQ(made.project.tufts.size(), 3u);
  const Tuft& left = made.project.tufts[0];
  const Tuft& twin = made.project.tufts[2];
  EXPECT_EQ(left.mirrorOf, 3);
  EXPECT_EQ(twin.mirrorOf, 1);
  EXPECT_EQ(twin.name, "left mirrored");
  EXPECT_FALSE(twin.fill.has_value());
  // x -> 2 * 2 - x, by hand: 6 -> -2, 7.5 -> -3.5, 9 -> -5.
  expectPoints(twin.points, {{-2, 2, 10}, {-3.5, 1, 12}, {-5, -1, 11.25}});
  expectSameProperties(twin, left);
  EXPECT_EQ(tuft::twinOf(made.project, 1), 3);
  EXPECT_EQ(tuft::twinOf(made.project, 3), 1);
  EXPECT_EQ(tuft::twinOf(made.project, 2), 0);
  EXPECT_EQ(tuft::twinOf(made.project, 9), 0);
  EXPECT_NO_THROW(tuft::validateProject(made.project));
  // The fill between 1 and 2 is untouched, and so is the input.
  EXPECT_EQ(made.project.fills, base().fills);
  EXPECT_FALSE(base().tufts[0].mirrorOf.has_value());

  EXPECT_EQ(invalidInputMessage([&] { tuft::addTwin(made.project, 3, boxHead()); }),
            "tuft 3 already has a twin (tuft 1)");
  EXPECT_EQ(invalidInputMessage([&] { tuft::addTwin(base(), 7, boxHead()); }),
            "tuft 7 does not exist");
}

TEST(Symmetry, PropagateCopiesEveryPropertyAndKeepsTheTwinsOwn) {
  Project project = tuft::addTwin(base(), 1, boxHead()).project;
  project.tufts[2].name = "right";
  // An edit of tuft 1: new points, new properties.
  Tuft& left = project.tufts[0];
  left.points = {{5, -3, 10}, {6.25, -4, 11}};
  left.d = 80;
  left.p = 20;
  left.profile = tuft::ProfileShape::Linear;
  left.color = tuft::Color{0xff, 0x00, 0x80};
  left.style.twist = -45;
  left.style.curl.turns = -3;
  left.keepOutside.reset();
  left.rig->joints = 6;
  left.spring->dragForce = 0.5;
  const Project edited = tuft::propagateToTwin(project, 1, boxHead());
  const Tuft& twin = edited.tufts[2];
  EXPECT_EQ(twin.id, 3);
  EXPECT_EQ(twin.name, "right");
  EXPECT_EQ(twin.mirrorOf, 1);
  // 5 -> -1, 6.25 -> -2.25.
  expectPoints(twin.points, {{-1, -3, 10}, {-2.25, -4, 11}});
  expectSameProperties(twin, edited.tufts[0]);
  EXPECT_EQ(edited.tufts[0], project.tufts[0]);
  EXPECT_EQ(edited.tufts[1], project.tufts[1]);
  EXPECT_EQ(edited.fills, project.fills);

  // A twin of a twin is the original: propagating back from 3 gives tuft 1 again (its points
  // within rounding, everything else exactly), and the twin as it was.
  const Project back = tuft::propagateToTwin(edited, 3, boxHead());
  expectPoints(back.tufts[0].points, edited.tufts[0].points);
  Tuft original = back.tufts[0];
  original.points = edited.tufts[0].points;
  EXPECT_EQ(original, edited.tufts[0]);
  EXPECT_EQ(back.tufts[1], edited.tufts[1]);
  EXPECT_EQ(back.tufts[2], edited.tufts[2]);
  EXPECT_EQ(back.fills, edited.fills);

  // A tuft without a twin: unchanged; an unknown one is refused.
  EXPECT_EQ(tuft::propagateToTwin(project, 2, boxHead()), project);
  EXPECT_EQ(invalidInputMessage([&] { tuft::propagateToTwin(project, 5, boxHead()); }),
            "tuft 5 does not exist");
}

TEST(Symmetry, PropagatedRootIsSnappedOntoTheScalpAsMirrorTuftDoes) {
  // A root 2 below the top face at (6, 0, 8): mirrored to (-2, 0, 8), then moved along the
  // ray from H = (2, 0, 0) through it, direction (-4, 0, 8), to the top face z = 10 at
  // (-3, 0, 10): the stroke moves rigidly by (-1, 0, 2).
  Project project = tuft::addTwin(base(), 1, boxHead()).project;
  project.tufts[0].points = {{6, 0, 8}, {6, 0, 11}};
  const Project edited = tuft::propagateToTwin(project, 1, boxHead());
  expectPoints(edited.tufts[2].points, {{-3, 0, 10}, {-3, 0, 13}});
}

TEST(Symmetry, DeleteWithTwinRemovesBothAndTheirFills) {
  Project project = tuft::addTwin(base(), 1, boxHead()).project;
  Fill between;
  between.id = 2;
  between.name = "between";
  between.start = 3;
  between.end = 2;
  Fill other;
  other.id = 3;
  other.name = "other";
  other.start = 2;
  other.end = 2;
  project.fills.push_back(between);
  project.fills.push_back(other);
  const EditResult deleted = tuft::deleteWithTwin(project, 3);
  ASSERT_EQ(deleted.project.tufts.size(), 1u);
  EXPECT_EQ(deleted.project.tufts[0], project.tufts[1]);
  EXPECT_EQ(deleted.removedFills, (std::vector<std::int32_t>{1, 2}));
  ASSERT_EQ(deleted.project.fills.size(), 1u);
  EXPECT_EQ(deleted.project.fills[0].id, 3);
  // A tuft without a twin: deleteTuft.
  const EditResult alone = tuft::deleteWithTwin(project, 2);
  EXPECT_EQ(alone.project, tuft::deleteTuft(project, 2).project);
  EXPECT_EQ(alone.removedFills, (std::vector<std::int32_t>{1, 2, 3}));
  EXPECT_EQ(invalidInputMessage([&] { tuft::deleteWithTwin(project, 4); }),
            "tuft 4 does not exist");
}

TEST(Symmetry, DeletingOneTwinUnlinksTheOther) {
  const Project project = tuft::addTwin(base(), 1, boxHead()).project;
  const EditResult deleted = tuft::deleteTuft(project, 1);
  ASSERT_EQ(deleted.project.tufts.size(), 2u);
  EXPECT_FALSE(deleted.project.tufts[1].mirrorOf.has_value());
  EXPECT_EQ(deleted.project.tufts[1].points, project.tufts[2].points);
  EXPECT_NO_THROW(tuft::validateProject(deleted.project));
}

TEST(Symmetry, UnlinkLeavesBothGeometriesUnchanged) {
  const Project project = tuft::addTwin(base(), 1, boxHead()).project;
  const Project unlinked = tuft::unlinkTwin(project, 3);
  ASSERT_EQ(unlinked.tufts.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    Tuft expected = project.tufts[i];
    expected.mirrorOf.reset();
    EXPECT_EQ(unlinked.tufts[i], expected) << i;
  }
  EXPECT_EQ(unlinked.fills, project.fills);
  // Unlinked, an edit of 1 no longer reaches 3.
  EXPECT_EQ(tuft::propagateToTwin(unlinked, 1, boxHead()), unlinked);
  EXPECT_EQ(invalidInputMessage([&] { tuft::unlinkTwin(unlinked, 1); }), "tuft 1 has no twin");
  EXPECT_EQ(invalidInputMessage([&] { tuft::unlinkTwin(unlinked, 8); }), "tuft 8 does not exist");
}

TEST(Symmetry, LinkTwinsKeepsGeometryAndRefusesTakenTufts) {
  const Project project = base();
  const Project linked = tuft::linkTwins(project, 2, 1);
  EXPECT_EQ(linked.tufts[0].mirrorOf, 2);
  EXPECT_EQ(linked.tufts[1].mirrorOf, 1);
  EXPECT_EQ(linked.tufts[0].points, project.tufts[0].points);
  EXPECT_EQ(linked.tufts[1].points, project.tufts[1].points);
  EXPECT_EQ(tuft::linkTwins(linked, 1, 2), linked);
  const Project three = tuft::addTwin(project, 1, boxHead()).project;
  EXPECT_EQ(invalidInputMessage([&] { tuft::linkTwins(three, 2, 1); }),
            "tuft 1 already has a twin (tuft 3)");
  EXPECT_EQ(invalidInputMessage([&] { tuft::linkTwins(project, 2, 2); }),
            "tuft 2 cannot be its own twin");
  EXPECT_EQ(invalidInputMessage([&] { tuft::linkTwins(project, 2, 6); }), "tuft 6 does not exist");
}

TEST(Symmetry, CopiesAreNobodysTwin) {
  const Project project = tuft::addTwin(base(), 1, boxHead()).project;
  const EditResult duplicated = tuft::duplicateTuft(project, 1, boxHead());
  EXPECT_FALSE(duplicated.project.tufts.back().mirrorOf.has_value());
  const EditResult mirrored = tuft::mirrorTuft(project, 1, boxHead());
  EXPECT_FALSE(mirrored.project.tufts.back().mirrorOf.has_value());
  EXPECT_NO_THROW(tuft::validateProject(duplicated.project));
  EXPECT_NO_THROW(tuft::validateProject(mirrored.project));
}

// ---------------------------------------------------------------------------------------------
// The file: tufts[i].mirrorOf

TEST(Symmetry, MirroredFillGoesBetweenTheTwinsTheOtherWayRound) {
  // Tuft 1 and its twin 3, tuft 2 and its twin 4; fill 1 from 1 to 2.
  Project project = tuft::addTwin(base(), 1, boxHead()).project;
  project = tuft::addTwin(project, 2, boxHead()).project;
  Fill fill = project.fills[0];
  fill.mW = 37;
  fill.mU = 4;
  fill.random = true;
  fill.seed = 9;
  fill.keepOutside = 0.25;
  const Fill mirrored = tuft::mirroredFill(project, fill);
  Fill expected = fill;
  expected.start = 3;
  expected.end = 4;
  expected.direction = tuft::FillDirection::Clockwise;
  EXPECT_EQ(mirrored, expected);
  fill.direction = tuft::FillDirection::Clockwise;
  EXPECT_EQ(tuft::mirroredFill(project, fill).direction, tuft::FillDirection::CounterClockwise);
  fill.direction = tuft::FillDirection::Shorter;
  EXPECT_EQ(tuft::mirroredFill(project, fill).direction, tuft::FillDirection::Shorter);
  // No mirror fill yet; then fill 2 from 3 to 4 is fill 1's, and fill 1 is fill 2's.
  EXPECT_EQ(tuft::mirrorFillOf(project, 1), 0);
  Fill second = tuft::mirroredFill(project, project.fills[0]);
  second.id = 2;
  project.fills.push_back(second);
  EXPECT_EQ(tuft::mirrorFillOf(project, 1), 2);
  EXPECT_EQ(tuft::mirrorFillOf(project, 2), 1);
  // A fill from 4 to 3 is not the mirror of 1 to 2 (ends the other way about).
  project.fills[1].start = 4;
  project.fills[1].end = 3;
  EXPECT_EQ(tuft::mirrorFillOf(project, 1), 0);
  // An end without a twin.
  const Project alone = base();
  EXPECT_EQ(tuft::mirrorFillOf(alone, 1), 0);
  EXPECT_EQ(invalidInputMessage([&] { tuft::mirroredFill(alone, alone.fills[0]); }),
            "fill 1: tuft 1 has no twin");
  EXPECT_EQ(invalidInputMessage([&] { tuft::mirrorFillOf(alone, 5); }), "fill 5 does not exist");
}

TEST(Symmetry, OneOfEachTwinAndWhichFillsHaveAMirror) {
  // Tuft 1 and its twin 3, tuft 2 and its twin 4.
  Project project = tuft::addTwin(base(), 1, boxHead()).project;
  project = tuft::addTwin(project, 2, boxHead()).project;
  EXPECT_EQ(tuft::oneOfEachTwin(project, {1, 2, 3}), (std::vector<std::int32_t>{1, 2}));
  EXPECT_EQ(tuft::oneOfEachTwin(project, {3, 1, 4}), (std::vector<std::int32_t>{3, 4}));
  Fill fill;
  fill.start = 1;
  fill.end = 2;
  EXPECT_TRUE(tuft::hasMirrorFill(project, fill));
  fill.end = 3; // from a tuft to its own twin: the mirror image is 3 to 1, the same span
  EXPECT_FALSE(tuft::hasMirrorFill(project, fill));
  const Project alone = base(); // no twins
  EXPECT_FALSE(tuft::hasMirrorFill(alone, alone.fills[0]));
  EXPECT_EQ(tuft::oneOfEachTwin(alone, {2, 1}), (std::vector<std::int32_t>{2, 1}));
}

TEST(SymmetryFile, MirrorOfRoundTripsAndIsWrittenOnlyWhenSet) {
  using namespace tuft::test;
  const Project plain = validProject();
  EXPECT_EQ(serializeProject(plain).find("mirrorOf"), std::string::npos);
  const Project linked = tuft::linkTwins(plain, 1, 3);
  const std::string text = serializeProject(linked);
  const Json json = Json::parse(text);
  EXPECT_EQ(json["tufts"][0]["mirrorOf"], 3);
  EXPECT_EQ(json["tufts"][2]["mirrorOf"], 1);
  EXPECT_FALSE(json["tufts"][1].contains("mirrorOf"));
  const Project read = tuft::parseProject(text, kSource);
  EXPECT_EQ(read, linked);
  EXPECT_EQ(serializeProject(read), text);
  // Unlinked, the text is the plain project's again, byte for byte.
  EXPECT_EQ(serializeProject(tuft::unlinkTwin(read, 3)), serializeProject(plain));
}

TEST(SymmetryFile, RefusedLinksNameTheKey) {
  using namespace tuft::test;
  const Json good = Json::parse(serializeProject(tuft::linkTwins(validProject(), 1, 3)));
  {
    Json json = good;
    json["tufts"][1]["mirrorOf"] = 2;
    EXPECT_EQ(parseError(json),
              "x.tuft.json: tufts[1].mirrorOf: names the tuft itself (a twin is another tuft)");
  }
  {
    Json json = good;
    json["tufts"][0]["mirrorOf"] = 9;
    json["tufts"][2].erase("mirrorOf");
    EXPECT_EQ(parseError(json), "x.tuft.json: tufts[0].mirrorOf: no tuft with id 9");
  }
  {
    // One way only.
    Json json = good;
    json["tufts"][2].erase("mirrorOf");
    EXPECT_EQ(parseError(json), "x.tuft.json: tufts[0].mirrorOf: tuft 3 (tufts[2]) does not name "
                                "tuft 1 back in its mirrorOf (twins name each other)");
  }
  {
    // Not unique: 2 names 3 too, but 3 names 1.
    Json json = good;
    json["tufts"][1]["mirrorOf"] = 3;
    EXPECT_EQ(parseError(json), "x.tuft.json: tufts[1].mirrorOf: tuft 3 (tufts[2]) does not name "
                                "tuft 2 back in its mirrorOf (twins name each other)");
  }
  {
    Json json = good;
    json["tufts"][0]["mirrorOf"] = 0;
    EXPECT_EQ(parseError(json), "x.tuft.json: tufts[0].mirrorOf: 0 is outside 1..2147483647");
  }
  {
    Json json = good;
    json["tufts"][0]["mirrorOf"] = "3";
    EXPECT_EQ(parseError(json), "x.tuft.json: tufts[0].mirrorOf: expected an integer, got \"3\"");
  }
  // validateProject says the same of the structs.
  Project project = tuft::linkTwins(validProject(), 1, 3);
  project.tufts[2].mirrorOf = 4;
  EXPECT_EQ(validateError(project), "x.tuft.json: tufts[0].mirrorOf: tuft 3 (tufts[2]) does not "
                                    "name tuft 1 back in its mirrorOf (twins name each other)");
  project.tufts[2].mirrorOf = 3;
  project.tufts[0].mirrorOf.reset();
  EXPECT_EQ(validateError(project),
            "x.tuft.json: tufts[2].mirrorOf: names the tuft itself (a twin is another tuft)");
}
