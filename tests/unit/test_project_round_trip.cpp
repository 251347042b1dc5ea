// The project file (docs/project-format.md): round trips through text and disk, the exact
// layout written, equality, lookups, ids and the sweep input of a tuft. The rejected inputs:
// test_project_syntax.cpp, test_project_ranges.cpp, test_project_head.cpp; saving and loading:
// test_project_files.cpp.
#include "tuft/error.h"
#include "tuft/project.h"

#include "files.h"
#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(ProjectRoundTrip, RichProjectThroughText) {
  const Project rich = richProject();
  validateProject(rich, "rich");
  const std::string text = serializeProject(rich);
  const Project back = parseProject(text, "rich");
  EXPECT_TRUE(back == rich);
  EXPECT_EQ(back.tufts[0].points[1].z, 123456789.123456789);
  EXPECT_EQ(back.tufts[0].points[2].x, 5e-324);
  EXPECT_EQ(back.tufts[0].points[2].y, std::nextafter(1.0, 2.0));
  EXPECT_TRUE(std::signbit(back.tufts[0].points[3].x)); // -0.0 stays -0.0
  EXPECT_EQ(*back.settings.k, 1.0 / 3.0);
  EXPECT_EQ(back.tufts[0].fill, std::optional<std::int32_t>(3));
  EXPECT_FALSE(back.tufts[1].fill.has_value());
  EXPECT_EQ(back.fills[0].seed, 4294967295u);
  // Writing what was read gives the same bytes: the order and the numbers are stable.
  EXPECT_EQ(serializeProject(back), text);
}

TEST(ProjectRoundTrip, RichProjectThroughDisk) {
  TempDir dir;
  fs::create_directories(dir.path() / "heads");
  writeFile(dir.file("heads/bust.obj"), "v 0 0 0\n");
  const std::string path = dir.file("rich.tuft.json");
  const Project rich = richProject();
  saveProject(rich, path);
  EXPECT_TRUE(loadProject(path) == rich);
  EXPECT_EQ(readFile(path), serializeProject(rich));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"heads", "rich.tuft.json"}));
}

TEST(ProjectRoundTrip, UnsetOptionalsStayUnset) {
  Project project = validProject();
  project.head.center.reset();
  project.settings.k.reset();
  const std::string text = serializeProject(project);
  EXPECT_EQ(text.find("\"center\""), std::string::npos);
  EXPECT_EQ(text.find("\"k\""), std::string::npos);
  EXPECT_EQ(text.find("\"fill\""), std::string::npos);
  const Project back = parseProject(text, kSource);
  EXPECT_TRUE(back == project);
  EXPECT_FALSE(back.head.center.has_value());
  EXPECT_FALSE(back.settings.k.has_value());
}

TEST(ProjectRoundTrip, ExactTextLayout) {
  Project project;
  project.name = "small";
  project.settings.k = 0.5;
  Tuft tuft;
  tuft.id = 1;
  tuft.points = {{0, -1, 1.5}, {0.25, -2, 1}};
  tuft.d = 25;
  tuft.p = 75;
  tuft.color = Color{0x12, 0xab, 0xef};
  tuft.fill = 2;
  project.tufts.push_back(tuft);
  const std::string expected = R"({
  "format": "tuft-project",
  "version": 1,
  "name": "small",
  "head": {
    "builtin": "mannequin",
    "up": "+z",
    "front": "-y",
    "transform": [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
  },
  "settings": {
    "f": 1.0,
    "diameterScale": 0.05,
    "k": 0.5,
    "sides": 12,
    "sampling": {
      "maxAngleDegrees": 6.0,
      "radiusTolerance": 0.02,
      "minSamplesPerSegment": 4,
      "maxDepth": 6
    }
  },
  "tufts": [
    {
      "id": 1,
      "name": "",
      "points": [
        [0.0, -1.0, 1.5],
        [0.25, -2.0, 1.0]
      ],
      "d": 25,
      "p": 75,
      "profile": "smooth",
      "color": "#12abef",
      "fill": 2
    }
  ],
  "fills": []
}
)";
  EXPECT_EQ(serializeProject(project), expected);
}

TEST(ProjectRoundTrip, MinimalFileTakesTheDefaults) {
  const Project project = parseProject(R"({"format": "tuft-project", "version": 1})", kSource);
  EXPECT_TRUE(project == Project{});
  EXPECT_EQ(project.head.builtin, "mannequin");
  EXPECT_EQ(project.settings.sweep.sides, 12);
  EXPECT_TRUE(project.tufts.empty());
}

TEST(ProjectRoundTrip, TuftDefaults) {
  const Project project = parseProject(
      R"({"format": "tuft-project", "version": 1, "tufts": [{"id": 3, "points": [[0, 0, 1], [0, 0, 2]]}]})",
      kSource);
  ASSERT_EQ(project.tufts.size(), 1u);
  const Tuft& tuft = project.tufts[0];
  EXPECT_EQ(tuft.d, 50);
  EXPECT_EQ(tuft.p, 50);
  EXPECT_EQ(tuft.profile, ProfileShape::Smooth);
  EXPECT_EQ(tuft.color, Color{});
  EXPECT_FALSE(tuft.fill.has_value());
}

TEST(ProjectRoundTrip, FillDefaults) {
  Json json = validJson();
  json["fills"][0] = Json::parse(R"({"id": 4, "start": 1, "end": 1})");
  const Fill fill = parseProject(json.dump(), kSource).fills[0];
  EXPECT_EQ(fill.mW, 50);
  EXPECT_EQ(fill.mU, 1);
  EXPECT_EQ(fill.mD, 1);
  EXPECT_FALSE(fill.random);
  EXPECT_EQ(fill.seed, 1u);
  EXPECT_FALSE(fill.resample);
  EXPECT_FALSE(fill.followScalp);
}

TEST(ProjectRoundTrip, ColorIsCaseInsensitiveOnReadAndLowerCaseOnWrite) {
  Json json = validJson();
  json["tufts"][0]["color"] = "#ABcDeF";
  const Project project = parseProject(json.dump(), kSource);
  EXPECT_EQ(project.tufts[0].color, (Color{0xab, 0xcd, 0xef}));
  EXPECT_NE(serializeProject(project).find("\"color\": \"#abcdef\""), std::string::npos);
}

TEST(ProjectRoundTrip, IntegralRealsAreIntegers) {
  Json json = validJson();
  json["tufts"][0]["d"] = 40.0;
  json["settings"]["sides"] = 16.0;
  const Project project = parseProject(json.dump(), kSource);
  EXPECT_EQ(project.tufts[0].d, 40);
  EXPECT_EQ(project.settings.sweep.sides, 16);
}

TEST(ProjectRoundTrip, TinyNumbersUnderflowToZero) {
  const std::string text = std::string(R"({"format": "tuft-project", "version": 1, )") +
                           R"("tufts": [{"id": 1, "points": [[1e-999, 0, 1], [0, 0, 2]]}]})";
  EXPECT_EQ(parseProject(text, kSource).tufts[0].points[0].x, 0.0);
}

TEST(ProjectRoundTrip, ReadsKeysInAnyOrder) {
  const std::string text =
      R"({"tufts": [{"points": [[0, 0, 1], [0, 0, 2]], "id": 1}], "version": 1,
          "settings": {"sides": 8}, "format": "tuft-project"})";
  const Project project = parseProject(text, kSource);
  EXPECT_EQ(project.settings.sweep.sides, 8);
  EXPECT_EQ(project.tufts[0].id, 1);
}

// ---------------------------------------------------------------------------------------------
// Equality, lookups, ids

TEST(ProjectEquality, EveryFieldCounts) {
  const Project base = richProject();
  std::vector<std::function<void(Project&)>> changes = {
      [](Project& p) { p.version = 2; },
      [](Project& p) { p.name += "x"; },
      [](Project& p) { p.head.builtin = "x"; },
      [](Project& p) { p.head.path = "x.obj"; },
      [](Project& p) { p.head.up = "+x"; },
      [](Project& p) { p.head.front = "-x"; },
      [](Project& p) { p.head.transform[7] = 0.5; },
      [](Project& p) { p.head.center.reset(); },
      [](Project& p) { p.head.center->z += 1e-9; },
      [](Project& p) { p.settings.f = 2; },
      [](Project& p) { p.settings.diameterScale = 2; },
      [](Project& p) { p.settings.k.reset(); },
      [](Project& p) { p.settings.sweep.sides = 3; },
      [](Project& p) { p.settings.sweep.maxAngleDegrees = 1; },
      [](Project& p) { p.settings.sweep.radiusTolerance = 1; },
      [](Project& p) { p.settings.sweep.minSamplesPerSegment = 1; },
      [](Project& p) { p.settings.sweep.maxDepth = 1; },
      [](Project& p) { p.tufts[0].id = 99; },
      [](Project& p) { p.tufts[0].name = "y"; },
      [](Project& p) { p.tufts[0].points[1].y += 1; },
      [](Project& p) { p.tufts[0].points.pop_back(); },
      [](Project& p) { p.tufts[0].d = 2; },
      [](Project& p) { p.tufts[0].p = 2; },
      [](Project& p) { p.tufts[0].profile = ProfileShape::Smooth; },
      [](Project& p) { p.tufts[0].color.g = 9; },
      [](Project& p) { p.tufts[0].fill.reset(); },
      [](Project& p) { p.tufts[0].profileCurve[1] = 0.5; },
      [](Project& p) { p.tufts[0].profileCurve.clear(); },
      [](Project& p) { p.tufts[0].style.shape = CrossSectionShape::Diamond; },
      [](Project& p) { p.tufts[0].style.flatness = 0.5; },
      [](Project& p) { p.tufts[0].style.twist = 1; },
      [](Project& p) { p.tufts[0].style.curl.kind = CurlKind::Wave; },
      [](Project& p) { p.tufts[0].style.curl.amplitude = 1; },
      [](Project& p) { p.tufts[0].style.curl.turns = 1; },
      [](Project& p) { p.tufts[0].style.curl.start = 0; },
      [](Project& p) { p.tufts.pop_back(); },
      [](Project& p) { p.fills[0].id = 99; },
      [](Project& p) { p.fills[0].name = "z"; },
      [](Project& p) { p.fills[0].start = 2; },
      [](Project& p) { p.fills[0].end = 7; },
      [](Project& p) { p.fills[0].mW = 1; },
      [](Project& p) { p.fills[0].mU = 1; },
      [](Project& p) { p.fills[0].mD = 1; },
      [](Project& p) { p.fills[0].random = false; },
      [](Project& p) { p.fills[0].seed = 3; },
      [](Project& p) { p.fills[0].resample = false; },
      [](Project& p) { p.fills[0].followScalp = false; },
      [](Project& p) { std::swap(p.fills[0], p.fills[1]); },
  };
  EXPECT_TRUE(base == richProject());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    Project changed = base;
    changes[i](changed);
    EXPECT_FALSE(changed == base) << "change " << i;
  }
}

TEST(ProjectEquality, SettingsIgnoreThreads) {
  ProjectSettings a;
  ProjectSettings b;
  b.sweep.threads = 7;
  EXPECT_TRUE(a == b);
  // Threads are not saved either.
  Project project;
  project.settings.sweep.threads = 3;
  EXPECT_EQ(serializeProject(project).find("threads"), std::string::npos);
  EXPECT_EQ(parseProject(serializeProject(project), kSource).settings.sweep.threads, 0);
}

TEST(ProjectLookup, FindTuftAndFill) {
  const Project project = richProject();
  ASSERT_NE(project.findTuft(2), nullptr);
  EXPECT_EQ(project.findTuft(2), &project.tufts[1]);
  EXPECT_EQ(project.findTuft(3), nullptr);
  EXPECT_EQ(project.findFill(9), &project.fills[1]);
  EXPECT_EQ(project.findFill(7), nullptr);
}

TEST(ProjectLookup, NextIds) {
  Project project;
  EXPECT_EQ(project.nextTuftId(), 1);
  EXPECT_EQ(project.nextFillId(), 1);
  project = richProject(); // tufts 7, 2; fills 5, 9
  EXPECT_EQ(project.nextTuftId(), 8);
  EXPECT_EQ(project.nextFillId(), 10);
  // At the top of the range the smallest free id is used.
  project.tufts[0].id = std::numeric_limits<std::int32_t>::max();
  project.tufts[1].id = 1;
  EXPECT_EQ(project.nextTuftId(), 2);
}

TEST(ProjectGeometry, TuftGeometryFollowsTheSettings) {
  ProjectSettings settings;
  settings.diameterScale = 0.5;
  Tuft tuft = makeTuft(12, 0.0);
  tuft.d = 50;
  tuft.p = 30;
  tuft.profile = ProfileShape::Linear;
  tuft.color = Color{1, 2, 3};
  const TuftGeometry geometry = tuftGeometry(tuft, settings);
  EXPECT_EQ(geometry.id, 12);
  EXPECT_EQ(geometry.controlPoints, tuft.points);
  EXPECT_EQ(geometry.maxDiameter, 25.0);
  EXPECT_EQ(geometry.peak, 0.3);
  EXPECT_EQ(geometry.profile, ProfileShape::Linear);
  EXPECT_EQ(geometry.color, (Color{1, 2, 3}));
  tuft.p = 100;
  EXPECT_EQ(tuftGeometry(tuft, settings).peak, 0.99);
  tuft.p = 1;
  EXPECT_EQ(tuftGeometry(tuft, settings).peak, 0.01);
}

TEST(ProjectGeometry, EffectiveK) {
  ProjectSettings settings;
  settings.diameterScale = 0.5;
  EXPECT_EQ(settings.effectiveK(), 1.0 / 25.0);
  settings.k = 3.0;
  EXPECT_EQ(settings.effectiveK(), 3.0);
}

} // namespace
