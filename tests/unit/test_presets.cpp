// Presets (tuft/presets.h): the head's size, a selection saved in head units and inserted on the
// same head, on a head twice as large and into a project that has tufts of its own (fresh ids,
// fills remapped), the fills that are left out, the file's text, and bad preset files refused
// with the key they are about.

#include "tuft/presets.h"

#include "tuft/error.h"

#include "files.h"
#include "messages.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

using tuft::Fill;
using tuft::HeadSurface;
using tuft::Preset;
using tuft::PresetInsertion;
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

// The same cube twice as large, around H = (100, -50, 30).
const Vec3 kBigCenter(100, -50, 30);
const HeadSurface& bigBoxHead() {
  static const HeadSurface head(tuft::test::box(kBigCenter - Vec3(20.0), kBigCenter + Vec3(20.0)));
  return head;
}

// The box head's size: up 10, the 45-degree ring 10 sqrt 2 each, the horizontal ring 10 at
// 0, 90, 180, 270 degrees and 10 sqrt 2 between.
const double kBoxScale = (50.0 + 120.0 * std::sqrt(2.0)) / 17.0;

Tuft lock(std::int32_t id, std::vector<Vec3> points, const std::string& name) {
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

// Tufts 1, 2, 3 rooted on the top face of the box; fills 1 (1 to 2), 2 (around from 3),
// 3 (2 to 3). Tuft 2 and fill 1 have styles and lengths of their own.
Project threeTufts() {
  Project project;
  project.name = "three";
  project.tufts = {lock(1, {{0, -2, 10}, {0, -3, 12}, {1, -4, 13}}, "front"),
                   lock(2, {{2, 0, 10}, {3, 0, 12}}, "side"),
                   lock(3, {{4, 1, 10}, {4, 1, 12}}, "back")};
  Tuft& side = project.tufts[1];
  side.d = 70;
  side.p = 20;
  side.color = {200, 10, 30};
  side.style.shape = tuft::CrossSectionShape::Ellipse;
  side.style.flatness = 0.5;
  side.style.twist = 30;
  side.keepOutside = 0.5;
  side.rig = tuft::RigSettings{std::nullopt, 2.0};
  project.fills = {fill(1, 1, 2), fill(2, 3, 3), fill(3, 2, 3)};
  project.fills[0].mW = 30;
  project.fills[0].random = true;
  project.fills[0].seed = 7;
  project.fills[0].keepOutside = 0.25;
  project.fills[0].direction = tuft::FillDirection::Clockwise;
  return project;
}

void expectNear(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// The tufts equal but for their points, which are within `tolerance` of `expected`'s mapped by
// `map`.
void expectSameTuft(const Tuft& actual, const Tuft& expected, std::int32_t id,
                    const std::function<Vec3(const Vec3&)>& map) {
  ASSERT_EQ(actual.points.size(), expected.points.size());
  for (std::size_t i = 0; i < actual.points.size(); ++i)
    expectNear(actual.points[i], map(expected.points[i]));
  Tuft a = actual;
  Tuft b = expected;
  a.points.clear();
  b.points.clear();
  b.id = id;
  EXPECT_EQ(a, b);
}

} // namespace

TEST(Presets, TheHeadsSizeIsTheMeanDistanceFromHToTheScalp) {
  EXPECT_NEAR(tuft::presetHeadScale(boxHead()), kBoxScale, 1e-12);
  EXPECT_NEAR(tuft::presetHeadScale(bigBoxHead()), 2 * kBoxScale, 1e-12);
  // A sphere's size is its radius, wherever it is.
  EXPECT_NEAR(tuft::presetHeadScale(HeadSurface(tuft::test::icosphere(4, 3.0, Vec3(5, 6, 7)))), 3.0,
              0.01);
  // H outside a mesh: no ray from H leaves it.
  tuft::HeadMesh away = tuft::test::box(Vec3(-1.0), Vec3(1.0));
  away.center = Vec3(0, 0, 5);
  EXPECT_EQ(invalidInputMessage([&] { tuft::presetHeadScale(HeadSurface(away)); }),
            "box: no scalp point around H to measure the head's size by");
}

TEST(Presets, APresetKeepsTheSelectedTuftsInHeadUnitsAndTheFillsBetweenThem) {
  const Project project = threeTufts();
  // Tufts 2 and 1 (in project order whatever the order asked, once each): fill 1 goes from
  // tuft 1 to tuft 2 and is kept; fills 2 and 3 need tuft 3 and are left out.
  const Preset preset = tuft::makePreset(project, {2, 1, 2}, boxHead(), "pair");
  EXPECT_EQ(preset.name, "pair");
  ASSERT_EQ(preset.tufts.size(), 2u);
  EXPECT_EQ(preset.tufts[0].id, 1);
  EXPECT_EQ(preset.tufts[1].id, 2);
  expectNear(preset.tufts[0].points[2], Vec3(1, -4, 13) / kBoxScale, 1e-15);
  EXPECT_DOUBLE_EQ(*preset.tufts[1].keepOutside, 0.5 / kBoxScale);
  EXPECT_DOUBLE_EQ(*preset.tufts[1].rig->jointSpacing, 2.0 / kBoxScale);
  ASSERT_EQ(preset.fills.size(), 1u);
  EXPECT_EQ(preset.fills[0].id, 1);
  EXPECT_DOUBLE_EQ(*preset.fills[0].keepOutside, 0.25 / kBoxScale);
  // Tuft 3 alone: the fill around from tuft 3 to itself comes with it.
  const Preset back = tuft::makePreset(project, {3}, boxHead());
  ASSERT_EQ(back.fills.size(), 1u);
  EXPECT_EQ(back.fills[0].id, 2);
  // A baked tuft is saved as a user tuft.
  Project baked = project;
  baked.tufts[2].fill = 9;
  EXPECT_FALSE(tuft::makePreset(baked, {3}, boxHead()).tufts[0].fill.has_value());

  EXPECT_EQ(invalidInputMessage([&] {
              tuft::makePreset(project, {1, 9}, boxHead());
            }),
            "tuft 9 is not a user tuft of the project");
  EXPECT_EQ(invalidInputMessage([&] { tuft::makePreset(project, {}, boxHead()); }),
            "a preset needs at least one tuft");
  // A whole project, named after it.
  const Preset whole = tuft::presetFromProject(project, boxHead());
  EXPECT_EQ(whole.name, "three");
  EXPECT_EQ(whole.tufts.size(), 3u);
  EXPECT_EQ(whole.fills.size(), 3u);
}

TEST(Presets, ARoundTripOntoTheSameHeadGivesTheSameTufts) {
  const Project project = threeTufts();
  tuft::test::TempDir dir("tuft-presets");
  const std::string file = dir.file("pair.tuft-preset.json");
  tuft::savePreset(tuft::makePreset(project, {1, 2}, boxHead(), "pair"), file);
  const Preset loaded = tuft::loadPreset(file);
  // The file reads back exactly.
  EXPECT_EQ(loaded, tuft::makePreset(project, {1, 2}, boxHead(), "pair"));

  const PresetInsertion inserted = tuft::insertPreset(Project{}, loaded, boxHead());
  EXPECT_EQ(inserted.tufts, (std::vector<std::int32_t>{1, 2}));
  EXPECT_EQ(inserted.fills, (std::vector<std::int32_t>{1}));
  ASSERT_EQ(inserted.project.tufts.size(), 2u);
  // Within 1e-12, not exactly: (p - H) / s * s + H rounds.
  const auto same = [](const Vec3& p) { return p; };
  expectSameTuft(inserted.project.tufts[0], project.tufts[0], 1, same);
  expectSameTuft(inserted.project.tufts[1], project.tufts[1], 2, same);
  EXPECT_NEAR(*inserted.project.tufts[1].keepOutside, 0.5, 1e-15);
  EXPECT_NEAR(*inserted.project.tufts[1].rig->jointSpacing, 2.0, 1e-15);
  ASSERT_EQ(inserted.project.fills.size(), 1u);
  Fill f = inserted.project.fills[0];
  EXPECT_NEAR(*f.keepOutside, 0.25, 1e-15);
  f.keepOutside = 0.25;
  EXPECT_EQ(f, project.fills[0]);
}

TEST(Presets, OnAHeadTwiceAsLargeThePresetIsTwiceAsLarge) {
  const Project project = threeTufts();
  const PresetInsertion inserted =
      tuft::insertPreset(Project{}, tuft::makePreset(project, {1, 2, 3}, boxHead()), bigBoxHead());
  ASSERT_EQ(inserted.project.tufts.size(), 3u);
  // H' + 2 (p - H): the roots land on the top face z = 20 of the larger box, the snap onto the
  // scalp moves them by rounding only.
  const auto twice = [](const Vec3& p) { return kBigCenter + 2.0 * p; };
  for (std::size_t i = 0; i < 3; ++i) {
    Tuft expected = project.tufts[i];
    if (expected.keepOutside) *expected.keepOutside *= 2;
    if (expected.rig) *expected.rig->jointSpacing *= 2;
    Tuft actual = inserted.project.tufts[i];
    if (actual.keepOutside) {
      EXPECT_NEAR(*actual.keepOutside, 1.0, 1e-15);
      actual.keepOutside = 1.0;
      EXPECT_NEAR(*actual.rig->jointSpacing, 4.0, 1e-14);
      actual.rig->jointSpacing = 4.0;
    }
    expectSameTuft(actual, expected, static_cast<std::int32_t>(i + 1), twice);
  }
  EXPECT_NEAR(*inserted.project.fills[0].keepOutside, 0.5, 1e-15);
}

TEST(Presets, InsertedTuftsAndFillsGetFreshIdsAndTheFillsFollowTheirTufts) {
  const Project project = threeTufts();
  // Tufts 2 and 3 with fill 3 (2 to 3) and fill 2 (around from 3), into the project itself.
  const Preset preset = tuft::makePreset(project, {2, 3}, boxHead());
  ASSERT_EQ(preset.fills.size(), 2u);
  const PresetInsertion inserted = tuft::insertPreset(project, preset, boxHead());
  EXPECT_EQ(inserted.tufts, (std::vector<std::int32_t>{4, 5}));
  EXPECT_EQ(inserted.fills, (std::vector<std::int32_t>{4, 5}));
  const Project& p = inserted.project;
  ASSERT_EQ(p.tufts.size(), 5u);
  ASSERT_EQ(p.fills.size(), 5u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(p.tufts[i], project.tufts[i]);
    EXPECT_EQ(p.fills[i], project.fills[i]);
  }
  EXPECT_EQ(p.tufts[3].name, "side");
  EXPECT_EQ(p.tufts[4].name, "back");
  // Fill 2 (3 around to 3) is now fill 4 (5 to 5), fill 3 (2 to 3) fill 5 (4 to 5): in the
  // preset's order, which is the project's.
  EXPECT_EQ(p.fills[3].id, 4);
  EXPECT_EQ(p.fills[3].name, "fill 2");
  EXPECT_EQ(p.fills[3].start, 5);
  EXPECT_EQ(p.fills[3].end, 5);
  EXPECT_EQ(p.fills[4].id, 5);
  EXPECT_EQ(p.fills[4].name, "fill 3");
  EXPECT_EQ(p.fills[4].start, 4);
  EXPECT_EQ(p.fills[4].end, 5);
  EXPECT_NO_THROW(tuft::validateProject(p));
  // The input is untouched.
  EXPECT_EQ(project, threeTufts());

  // A preset made in memory whose fill names a tuft it lacks is refused.
  Preset broken = preset;
  broken.fills[1].start = 1;
  EXPECT_EQ(invalidInputMessage([&] { tuft::insertPreset(project, broken, boxHead()); }),
            "fill 3: start tuft 1 is not in the preset");
}

TEST(Presets, MirrorTwinsStayTwinsWhenBothGo) {
  Project project = threeTufts();
  project.tufts[0].mirrorOf = 3;
  project.tufts[2].mirrorOf = 1;
  // Tuft 1 without its twin: no link (the preset would not load again with one).
  const Preset alone = tuft::makePreset(project, {1, 2}, boxHead());
  EXPECT_FALSE(alone.tufts[0].mirrorOf.has_value());
  // Both twins: linked under their new ids 4 and 5 (tufts 1 and 3 of the preset).
  const Preset both = tuft::makePreset(project, {1, 3}, boxHead());
  EXPECT_EQ(both.tufts[0].mirrorOf, 3);
  EXPECT_EQ(both.tufts[1].mirrorOf, 1);
  const Project p = tuft::insertPreset(project, both, boxHead()).project;
  ASSERT_EQ(p.tufts.size(), 5u);
  EXPECT_EQ(p.tufts[3].mirrorOf, 5);
  EXPECT_EQ(p.tufts[4].mirrorOf, 4);
  EXPECT_EQ(p.tufts[0].mirrorOf, 3); // the project's own twins are untouched
  EXPECT_NO_THROW(tuft::validateProject(p));
  // A preset made in memory whose twin is missing: the link is dropped.
  Preset half = both;
  half.tufts.pop_back();
  half.fills.clear();
  EXPECT_FALSE(tuft::insertPreset(project, half, boxHead()).project.tufts[3].mirrorOf.has_value());
}

TEST(Presets, TheFileIsTheProjectsTuftsAndFillsUnderAFormatOfItsOwn) {
  Project project;
  project.tufts = {lock(4, {{0, 0, 10}, {0, 0, 12}}, "tip")};
  project.tufts[0].color = {255, 0, 16};
  Preset preset = tuft::makePreset(project, {4}, boxHead(), "one");
  preset.tufts[0].points = {{0, 0, 0.75}, {0, 0.5, 1}};
  EXPECT_EQ(tuft::serializePreset(preset), R"({
  "format": "tuft-preset",
  "version": 1,
  "name": "one",
  "tufts": [
    {
      "id": 4,
      "name": "tip",
      "points": [
        [0.0, 0.0, 0.75],
        [0.0, 0.5, 1.0]
      ],
      "d": 50,
      "p": 50,
      "profile": "smooth",
      "color": "#ff0010"
    }
  ],
  "fills": []
}
)");
  EXPECT_EQ(tuft::parsePreset(tuft::serializePreset(preset), "one"), preset);
}

TEST(Presets, BadPresetFilesAreRefusedNamingTheKey) {
  const std::string tuft = R"({"id": 1, "points": [[0, 0, 1], [0, 0, 2]]})";
  const auto message = [](const std::string& text) {
    return invalidInputMessage([&] { tuft::parsePreset(text, "p.tuft-preset.json"); });
  };
  EXPECT_EQ(message(R"({"version": 1, "tufts": [)" + tuft + "]}"),
            "p.tuft-preset.json: format: required key is missing (is this a tuft preset?)");
  EXPECT_EQ(message(R"({"format": "tuft-project", "version": 1, "tufts": [)" + tuft + "]}"),
            "p.tuft-preset.json: format: expected \"tuft-preset\", got \"tuft-project\" (a "
            "project file: open it, or insert it with Insert Sample)");
  EXPECT_EQ(message(R"({"format": 3, "version": 1})"),
            "p.tuft-preset.json: format: expected \"tuft-preset\", got 3");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "tufts": []})"),
            "p.tuft-preset.json: version: required key is missing");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 2, "tufts": []})"),
            "p.tuft-preset.json: version: unknown preset format version 2 (this program "
            "reads 1)");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "head": {}, "tufts": []})"),
            "p.tuft-preset.json: head: unknown key (expected one of: format, version, name, "
            "tufts, fills)");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "name": 5, "tufts": []})"),
            "p.tuft-preset.json: name: expected a string, got 5");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1})"),
            "p.tuft-preset.json: tufts: required key is missing");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": []})"),
            "p.tuft-preset.json: tufts: a preset needs at least one tuft");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": {}})"),
            "p.tuft-preset.json: tufts: expected an array, got an object");
  // The project reader's rules for each tuft and fill, with the preset file's paths.
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": [)" + tuft +
                    R"(, {"id": 2, "d": 0, "points": [[0, 0, 1], [0, 0, 2]]}]})"),
            "p.tuft-preset.json: tufts[1].d: 0 is outside 1..100");
  EXPECT_EQ(
      message(R"({"format": "tuft-preset", "version": 1, "tufts": [)" + tuft + ", " + tuft + "]}"),
      "p.tuft-preset.json: tufts[1].id: duplicate id 1 (also tufts[0])");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": [{"id": 1, "points": )"
                    R"([[0, 0, 1], [0, 0, 1e999]]}]})"),
            "p.tuft-preset.json: tufts[0].points[1][2]: expected a finite number");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": [{"id": 1, "colour": )"
                    R"("#ffffff", "points": [[0, 0, 1], [0, 0, 2]]}]})"),
            "p.tuft-preset.json: tufts[0].colour: unknown key (did you mean \"color\"?)");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": [{"id": 1, "fill": 2, )"
                    R"("points": [[0, 0, 1], [0, 0, 2]]}]})"),
            "p.tuft-preset.json: tufts[0].fill: not allowed in a preset (its tufts are user "
            "tufts, none is baked)");
  EXPECT_EQ(message(R"({"format": "tuft-preset", "version": 1, "tufts": [)" + tuft +
                    R"(], "fills": [{"id": 1, "start": 1, "end": 7}]})"),
            "p.tuft-preset.json: fills[0].end: no tuft with id 7");
  EXPECT_EQ(
      message(R"({"format": "tuft-preset", "version": 1, "tufts": [)" + tuft + "]"),
      "p.tuft-preset.json: line 1, column 95: syntax error while parsing object - unexpected end "
      "of input; expected '}'");
  EXPECT_EQ(message("[1]"), "p.tuft-preset.json: top level: expected an object, got an array");

  // Files.
  tuft::test::TempDir dir("tuft-presets");
  const std::string missing = dir.file("missing.tuft-preset.json");
  EXPECT_EQ(invalidInputMessage([&] { tuft::loadPreset(missing); }), missing + ": no such file");
  EXPECT_EQ(invalidInputMessage([&] { tuft::loadPreset(dir.path().string()); }),
            dir.path().string() + ": is a directory");
  const std::string png = dir.file("picture.tuft-preset.json");
  tuft::test::writeFile(png, std::string("\x89PNG\r\n\x1a\n", 8) + "rest");
  EXPECT_EQ(invalidInputMessage([&] { tuft::loadPreset(png); }),
            png + ": a PNG picture, not a tuft preset (a .tuft-preset.json file)");
  const std::string big = dir.file("big.tuft-preset.json");
  tuft::test::writeFile(big, std::string(tuft::kMaxPresetFileBytes + 1, ' '));
  EXPECT_EQ(invalidInputMessage([&] { tuft::loadPreset(big); }),
            big + ": larger than 16 MiB, too large for a preset file");
}

TEST(Presets, APresetThatWouldNotLoadAgainIsNotSaved) {
  tuft::test::TempDir dir("tuft-presets");
  const std::string file = dir.file("bad.tuft-preset.json");
  Preset preset = tuft::makePreset(threeTufts(), {1}, boxHead());
  preset.tufts[0].d = 0;
  EXPECT_EQ(invalidInputMessage([&] { tuft::savePreset(preset, file); }),
            file + ": tufts[0].d: 0 is outside 1..100");
  preset.tufts.clear();
  EXPECT_EQ(invalidInputMessage([&] { tuft::savePreset(preset, file); }),
            file + ": tufts: a preset needs at least one tuft");
  EXPECT_FALSE(std::filesystem::exists(file));
}
