// The project file (docs/project-format.md): the exact message of every value out of its range,
// of tufts and fills that do not fit together, and the same rules and words from
// validateProject on projects in memory.
#include "tuft/error.h"
#include "tuft/project.h"

#include "files.h"
#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Ranges

TEST(ProjectRanges, TuftParameters) {
  const auto with = [](const char* key, const Json& value, std::size_t index = 0) {
    Json json = validJson();
    json["tufts"][index][key] = value;
    return parseError(json);
  };
  EXPECT_EQ(with("d", 0, 3), message("tufts[3].d", "0 is outside 1..100"));
  EXPECT_EQ(with("d", 101), message("tufts[0].d", "101 is outside 1..100"));
  EXPECT_EQ(with("d", -5), message("tufts[0].d", "-5 is outside 1..100"));
  EXPECT_EQ(with("p", 0), message("tufts[0].p", "0 is outside 1..100"));
  EXPECT_EQ(with("p", 1000.0), message("tufts[0].p", "1000 is outside 1..100"));
  EXPECT_EQ(with("d", 1), "no error");
  EXPECT_EQ(with("p", 100), "no error");
  EXPECT_EQ(with("id", 0), message("tufts[0].id", "0 is outside 1..2147483647"));
  EXPECT_EQ(with("id", 2147483648LL),
            message("tufts[0].id", "2147483648 is outside 1..2147483647"));
  EXPECT_EQ(with("fill", 0), message("tufts[0].fill", "0 is outside 1..2147483647"));
  EXPECT_EQ(
      with("profile", "cubic"),
      message("tufts[0].profile", "expected \"smooth\", \"linear\" or \"curve\", got \"cubic\""));
  EXPECT_EQ(
      with("profile", "Linear"),
      message("tufts[0].profile", "expected \"smooth\", \"linear\" or \"curve\", got \"Linear\""));
  EXPECT_EQ(with("profile", 1),
            message("tufts[0].profile", "expected \"smooth\", \"linear\" or \"curve\", got 1"));
}

TEST(ProjectRanges, Colors) {
  const auto color = [](const Json& value) {
    Json json = validJson();
    json["tufts"][1]["color"] = value;
    return parseError(json);
  };
  EXPECT_EQ(color("red"), message("tufts[1].color", "expected \"#rrggbb\", got \"red\""));
  EXPECT_EQ(color("#12345"), message("tufts[1].color", "expected \"#rrggbb\", got \"#12345\""));
  EXPECT_EQ(color("#12345g"), message("tufts[1].color", "expected \"#rrggbb\", got \"#12345g\""));
  EXPECT_EQ(color("#1234567"), message("tufts[1].color", "expected \"#rrggbb\", got \"#1234567\""));
  EXPECT_EQ(color("123456"), message("tufts[1].color", "expected \"#rrggbb\", got \"123456\""));
  EXPECT_EQ(color(0x123456), message("tufts[1].color", "expected \"#rrggbb\", got 1193046"));
  EXPECT_EQ(color("#FFffFF"), "no error");
}

TEST(ProjectRanges, FillParameters) {
  const auto with = [](const char* key, const Json& value) {
    Json json = validJson();
    json["fills"][0][key] = value;
    return parseError(json);
  };
  EXPECT_EQ(with("mW", 0), message("fills[0].mW", "0 is outside 1..100"));
  EXPECT_EQ(with("mU", 101), message("fills[0].mU", "101 is outside 1..100"));
  EXPECT_EQ(with("mD", -3), message("fills[0].mD", "-3 is outside 1..100"));
  EXPECT_EQ(with("id", 0), message("fills[0].id", "0 is outside 1..2147483647"));
  EXPECT_EQ(with("start", 9), message("fills[0].start", "no tuft with id 9"));
  EXPECT_EQ(with("end", 5), message("fills[0].end", "no tuft with id 5"));
  EXPECT_EQ(with("start", 0), message("fills[0].start", "0 is outside 1..2147483647"));
  EXPECT_EQ(with("end", 4), "no error");
  EXPECT_EQ(with("seed", 0), "no error");
}

TEST(ProjectRanges, Settings) {
  const auto with = [](const char* key, const Json& value) {
    Json json = validJson();
    json["settings"][key] = value;
    return parseError(json);
  };
  EXPECT_EQ(with("f", 0), message("settings.f", "0 is not greater than 0"));
  EXPECT_EQ(with("f", -1), message("settings.f", "-1 is not greater than 0"));
  EXPECT_EQ(with("f", "1"), message("settings.f", "expected a finite number"));
  EXPECT_EQ(with("diameterScale", 0), message("settings.diameterScale", "0 is not greater than 0"));
  EXPECT_EQ(with("diameterScale", -0.05),
            message("settings.diameterScale", "-0.05 is not greater than 0"));
  EXPECT_EQ(with("k", 0), message("settings.k", "0 is not greater than 0"));
  EXPECT_EQ(with("k", -2.5), message("settings.k", "-2.5 is not greater than 0"));
  EXPECT_EQ(with("k", nullptr), message("settings.k", "expected a finite number"));
  EXPECT_EQ(with("sides", 2), message("settings.sides", "2 is outside 3..64"));
  EXPECT_EQ(with("sides", 65), message("settings.sides", "65 is outside 3..64"));
  EXPECT_EQ(with("sides", 3), "no error");
  EXPECT_EQ(with("sides", 64), "no error");
}

TEST(ProjectRanges, Sampling) {
  const auto with = [](const char* key, const Json& value) {
    Json json = validJson();
    json["settings"]["sampling"][key] = value;
    return parseError(json);
  };
  const std::string at = "settings.sampling.";
  EXPECT_EQ(with("maxAngleDegrees", 0), message(at + "maxAngleDegrees", "0 is outside (0, 90]"));
  EXPECT_EQ(with("maxAngleDegrees", 90.5),
            message(at + "maxAngleDegrees", "90.5 is outside (0, 90]"));
  EXPECT_EQ(with("maxAngleDegrees", 90), "no error");
  EXPECT_EQ(with("radiusTolerance", 0), message(at + "radiusTolerance", "0 is outside (0, 1]"));
  EXPECT_EQ(with("radiusTolerance", 1.5), message(at + "radiusTolerance", "1.5 is outside (0, 1]"));
  EXPECT_EQ(with("minSamplesPerSegment", 0),
            message(at + "minSamplesPerSegment", "0 is outside 1..64"));
  EXPECT_EQ(with("minSamplesPerSegment", 65),
            message(at + "minSamplesPerSegment", "65 is outside 1..64"));
  EXPECT_EQ(with("maxDepth", -1), message(at + "maxDepth", "-1 is outside 0..12"));
  EXPECT_EQ(with("maxDepth", 13), message(at + "maxDepth", "13 is outside 0..12"));
  EXPECT_EQ(with("maxDepth", 0), "no error");
}

// ---------------------------------------------------------------------------------------------
// Tufts and fills as a whole

TEST(ProjectTufts, ControlPoints) {
  Json json = validJson();
  json["tufts"][0]["points"] = Json::parse("[[0, 0, 1]]");
  EXPECT_EQ(parseError(json), message("tufts[0].points", "a tuft needs at least 2 control points"));
  json["tufts"][0]["points"] = Json::array();
  EXPECT_EQ(parseError(json), message("tufts[0].points", "a tuft needs at least 2 control points"));
  json["tufts"][0]["points"] = "[[0, 0, 1]]";
  EXPECT_EQ(parseError(json),
            message("tufts[0].points", "expected an array of points, got \"[[0, 0, 1]]\""));
  json = validJson();
  json["tufts"][1]["points"][1] = 5;
  EXPECT_EQ(parseError(json), message("tufts[1].points[1]", "expected [x, y, z], got 5"));
  json["tufts"][1]["points"][1] = Json::parse("[1, 2]");
  EXPECT_EQ(parseError(json),
            message("tufts[1].points[1]", "expected [x, y, z], got an array of length 2"));
  json["tufts"][1]["points"][1] = Json::parse("[1, 2, 3, 4]");
  EXPECT_EQ(parseError(json),
            message("tufts[1].points[1]", "expected [x, y, z], got an array of length 4"));
  json["tufts"][1]["points"][1] = Json::parse(R"({"x": 1, "y": 2, "z": 3})");
  EXPECT_EQ(parseError(json), message("tufts[1].points[1]", "expected [x, y, z], got an object"));
}

TEST(ProjectTufts, TooManyControlPoints) {
  Json json = validJson();
  Json points = Json::array();
  for (std::size_t i = 0; i <= kMaxControlPoints; ++i) points.push_back({0.0, 0.0, 1.0 + i});
  json["tufts"][0]["points"] = points;
  EXPECT_EQ(parseError(json),
            message("tufts[0].points", "1001 control points, at most 1000 are allowed"));
  points.erase(points.size() - 1);
  json["tufts"][0]["points"] = points;
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectTufts, TooManyTufts) {
  std::string text = R"({"format": "tuft-project", "version": 1, "tufts": [)";
  for (std::size_t i = 0; i <= kMaxTufts; ++i) text += i ? ",{}" : "{}";
  text += "]}";
  EXPECT_EQ(parseError(text), message("tufts", "100001 tufts, at most 100000 are allowed"));
}

TEST(ProjectTufts, CoincidentPoints) {
  Json json = validJson();
  json["tufts"][2]["points"][1] = json["tufts"][2]["points"][0];
  EXPECT_EQ(parseError(json), message("tufts[2].points[1]", "coincides with the previous point"));
  // Closer than the stroke's tolerance (1e-12) is the same point.
  json = validJson();
  json["tufts"][2]["points"][2] = {0.3, -1.5, 0.8 + 1e-13};
  EXPECT_EQ(parseError(json), message("tufts[2].points[2]", "coincides with the previous point"));
  json["tufts"][2]["points"][2] = {0.3, -1.5, 0.8 + 1e-9};
  EXPECT_EQ(parseError(json), "no error");
  // Not consecutive: fine (a tuft may come back to where it was).
  json = validJson();
  json["tufts"][2]["points"][2] = json["tufts"][2]["points"][0];
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectTufts, RootOnTheHeadCentre) {
  Json json = validJson();
  json["head"]["center"] = {0.2, -1.0, 1.0}; // tufts[1]'s root
  EXPECT_EQ(parseError(json), message("tufts[1].points[0]", "coincides with head.center"));
  // Without a centre there is nothing to compare with.
  json["head"].erase("center");
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectTufts, DuplicateIds) {
  Json json = validJson();
  json["tufts"][3]["id"] = 2;
  EXPECT_EQ(parseError(json), message("tufts[3].id", "duplicate id 2 (also tufts[1])"));
  json = validJson();
  json["tufts"][0]["id"] = 4;
  json["tufts"][1]["id"] = 4;
  EXPECT_EQ(parseError(json), message("tufts[1].id", "duplicate id 4 (also tufts[0])"));
  json = validJson();
  json["fills"].push_back(json["fills"][0]);
  EXPECT_EQ(parseError(json), message("fills[1].id", "duplicate id 1 (also fills[0])"));
  // Tufts and fills have separate ids.
  json = validJson();
  json["fills"][0]["id"] = 3;
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectTufts, RequiredKeys) {
  Json json = validJson();
  json["tufts"][1].erase("id");
  EXPECT_EQ(parseError(json), message("tufts[1].id", "required key is missing"));
  json = validJson();
  json["tufts"][1].erase("points");
  EXPECT_EQ(parseError(json), message("tufts[1].points", "required key is missing"));
  json = validJson();
  json["fills"][0].erase("start");
  EXPECT_EQ(parseError(json), message("fills[0].start", "required key is missing"));
  json = validJson();
  json["fills"][0].erase("end");
  EXPECT_EQ(parseError(json), message("fills[0].end", "required key is missing"));
  json = validJson();
  json["fills"][0].erase("id");
  EXPECT_EQ(parseError(json), message("fills[0].id", "required key is missing"));
}

TEST(ProjectTufts, FirstProblemIsReported) {
  Json json = validJson();
  json["tufts"][1]["d"] = 0;
  json["tufts"][3]["d"] = "abc";
  json["fills"][0]["start"] = 99;
  EXPECT_EQ(parseError(json), message("tufts[1].d", "0 is outside 1..100"));
}

// ---------------------------------------------------------------------------------------------
// validateProject: the same rules and words on in-memory projects

TEST(ProjectValidate, ValidProjects) {
  EXPECT_EQ(validateError(Project{}), "no error");
  EXPECT_EQ(validateError(validProject()), "no error");
  EXPECT_EQ(validateError(richProject()), "no error");
}

TEST(ProjectValidate, SameMessagesAsParse) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(Project&)> change;
    std::string expected;
    bool writable = true; // false: JSON cannot hold the change (NaN, bad UTF-8, a bad enum)
  };
  const std::vector<Case> cases = {
      {[](Project& p) { p.version = 7; },
       message("version", "unknown format version 7 (this program reads 1)")},
      {[](Project& p) { p.name = "bad \xC3\x28"; }, message("name", "not valid UTF-8"), false},
      {[](Project& p) { p.tufts[1].name = "\xED\xA0\x80"; }, // a UTF-16 surrogate
       message("tufts[1].name", "not valid UTF-8"), false},
      {[](Project& p) { p.head.path = "x.obj"; },
       message("head", "give either builtin or path, not both")},
      {[](Project& p) { p.head.builtin.clear(); }, message("head", "give either builtin or path")},
      {[](Project& p) {
         p.head.builtin.clear();
         p.head.path = "/x.obj";
       },
       message("head.path", "'/x.obj' is absolute (give it relative to the project folder)")},
      {[](Project& p) { p.head.up = "-y"; },
       message("head.front", "\"-y\" is parallel to head.up \"-y\"")},
      {[=](Project& p) { p.head.transform[3] = nan; },
       message("head.transform[3]", "expected a finite number"), false},
      {[=](Project& p) { p.head.center = Vec3(0, inf, 0); },
       message("head.center[1]", "expected a finite number"), false},
      {[](Project& p) { p.settings.f = 0; }, message("settings.f", "0 is not greater than 0")},
      {[=](Project& p) { p.settings.f = inf; }, message("settings.f", "expected a finite number"),
       false},
      {[=](Project& p) { p.settings.diameterScale = nan; },
       message("settings.diameterScale", "expected a finite number"), false},
      {[](Project& p) { p.settings.k = -1.0; }, message("settings.k", "-1 is not greater than 0")},
      {[](Project& p) { p.settings.sweep.sides = 2; },
       message("settings.sides", "2 is outside 3..64")},
      {[](Project& p) { p.settings.sweep.maxDepth = 20; },
       message("settings.sampling.maxDepth", "20 is outside 0..12")},
      {[](Project& p) { p.tufts[3].d = 0; }, message("tufts[3].d", "0 is outside 1..100")},
      {[](Project& p) { p.tufts[0].p = 101; }, message("tufts[0].p", "101 is outside 1..100")},
      {[](Project& p) { p.tufts[0].id = 0; }, message("tufts[0].id", "0 is outside 1..2147483647")},
      {[](Project& p) { p.tufts[1].id = 1; },
       message("tufts[1].id", "duplicate id 1 (also tufts[0])")},
      {[](Project& p) { p.tufts[0].points.resize(1); },
       message("tufts[0].points", "a tuft needs at least 2 control points")},
      {[](Project& p) { p.tufts[0].points.resize(kMaxControlPoints + 1); },
       message("tufts[0].points", "1001 control points, at most 1000 are allowed")},
      {[=](Project& p) { p.tufts[0].points[2][1] = nan; },
       message("tufts[0].points[2][1]", "expected a finite number"), false},
      {[](Project& p) { p.tufts[0].points[2][0] = -2e9; },
       message("tufts[0].points[2][0]", "-2e9 is outside -1e9..1e9")},
      {[](Project& p) { p.tufts[2].points[1] = p.tufts[2].points[0]; },
       message("tufts[2].points[1]", "coincides with the previous point")},
      {[](Project& p) { p.tufts[0].points[0] = Vec3(0.0); },
       message("tufts[0].points[0]", "coincides with head.center")},
      {[](Project& p) { p.tufts[0].profile = static_cast<ProfileShape>(7); },
       message("tufts[0].profile", "not a known profile shape"), false},
      {[](Project& p) { p.tufts[0].fill = -1; },
       message("tufts[0].fill", "-1 is outside 1..2147483647")},
      {[](Project& p) { p.tufts[0].profile = ProfileShape::Curve; },
       message("tufts[0].profileCurve", "required when profile is \"curve\"")},
      {[](Project& p) { p.tufts[0].profileCurve.assign(17, 0.5); },
       message("tufts[0].profileCurve", "17 values, at most 16 are allowed")},
      {[](Project& p) {
         p.tufts[0].profileCurve = {0.5, 0.0};
       },
       message("tufts[0].profileCurve[1]", "0 is outside (0, 1]")},
      {[=](Project& p) { p.tufts[0].profileCurve = {nan}; },
       message("tufts[0].profileCurve[0]", "expected a finite number"), false},
      {[](Project& p) { p.tufts[1].style.shape = static_cast<CrossSectionShape>(9); },
       message("tufts[1].shape", "not a known cross-section shape"), false},
      {[](Project& p) { p.tufts[1].style.flatness = 2; },
       message("tufts[1].flatness", "2 is outside 0..1")},
      {[=](Project& p) { p.tufts[1].style.flatness = nan; },
       message("tufts[1].flatness", "expected a finite number"), false},
      {[](Project& p) { p.tufts[2].style.twist = -4000; },
       message("tufts[2].twist", "-4000 is outside -3600..3600")},
      {[](Project& p) { p.tufts[2].style.curl.kind = static_cast<CurlKind>(9); },
       message("tufts[2].curl.kind", "not a known curl kind"), false},
      {[](Project& p) { p.tufts[2].style.curl.amplitude = -1; },
       message("tufts[2].curl.amplitude", "-1 is outside 0..10")},
      {[](Project& p) { p.tufts[2].style.curl.turns = 20.5; },
       message("tufts[2].curl.turns", "20.5 is outside -20..20")},
      {[](Project& p) { p.tufts[2].style.curl.start = 1; },
       message("tufts[2].curl.start", "1 is outside [0, 1)")},
      {[](Project& p) { p.fills[0].start = 9; }, message("fills[0].start", "no tuft with id 9")},
      {[](Project& p) { p.fills[0].mW = 0; }, message("fills[0].mW", "0 is outside 1..100")},
      {[](Project& p) { p.fills.push_back(p.fills[0]); },
       message("fills[1].id", "duplicate id 1 (also fills[0])")},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Project project = validProject();
    cases[i].change(project);
    EXPECT_EQ(validateError(project), cases[i].expected) << "case " << i;
    // Where the change can be written as JSON, reading it says the same.
    const std::string text = serializeProject(project);
    if (cases[i].writable) {
      EXPECT_EQ(parseError(text), cases[i].expected) << "case " << i;
    }
  }
}

TEST(ProjectValidate, TooManyTufts) {
  Project project;
  project.tufts.resize(kMaxTufts + 1);
  EXPECT_EQ(validateError(project), message("tufts", "100001 tufts, at most 100000 are allowed"));
}

TEST(ProjectValidate, FileChecksWithAFolder) {
  TempDir dir;
  Project project = validProject();
  project.head.builtin.clear();
  project.head.path = "heads/x.obj";
  EXPECT_NO_THROW(validateProject(project, "p"));
  try {
    validateProject(project, "p", dir.path().string());
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "p: head.path: no such file 'heads/x.obj'");
  }
}

TEST(ProjectValidate, DefaultSourceName) {
  Project project;
  project.settings.sweep.sides = 100;
  try {
    validateProject(project);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "project: settings.sides: 100 is outside 3..64");
  }
}

} // namespace
