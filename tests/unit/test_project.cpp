// The project file: round trips, the exact message of every rejected input, atomic saving.
#include "tuft/error.h"
#include "tuft/project.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace {

using namespace tuft;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::string kSource = "x.tuft.json";

// A folder under the system temporary folder, removed with everything in it.
class TempDir {
public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "tuft-project-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// The message parseProject throws, or "no error".
std::string parseError(const std::string& json, const std::string& baseDir = "") {
  try {
    parseProject(json, kSource, baseDir);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

std::string parseError(const Json& json, const std::string& baseDir = "") {
  return parseError(json.dump(), baseDir);
}

std::string validateError(const Project& project, const std::string& source = kSource) {
  try {
    validateProject(project, source);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

Tuft makeTuft(std::int32_t id, double x) {
  Tuft tuft;
  tuft.id = id;
  tuft.name = "tuft " + std::to_string(id);
  tuft.points = {{x, -1.0, 1.0}, {x, -1.5, 0.8}, {x, -1.8, 0.2}};
  return tuft;
}

// Four tufts (ids 1..4) and one fill between tufts 1 and 2, on the builtin head with H at
// the origin: the base that the bad-input cases change one thing of.
Project validProject() {
  Project project;
  project.name = "base";
  project.head.center = Vec3(0.0);
  for (int i = 1; i <= 4; ++i) project.tufts.push_back(makeTuft(i, 0.1 * i));
  Fill fill;
  fill.id = 1;
  fill.start = 1;
  fill.end = 2;
  project.fills.push_back(fill);
  return project;
}

Json validJson() {
  return Json::parse(serializeProject(validProject()));
}

// Every field away from its default, numbers that are hard to print exactly, and names that
// need escaping.
Project richProject() {
  Project project;
  project.name = "Rich \"project\" \xE2\x80\x94 \xE9\xAB\xAA\n\ttab";
  project.head.builtin.clear();
  project.head.path = "heads/bust.obj";
  project.head.up = "+y";
  project.head.front = "+z";
  project.head.transform = {2, 0, 0, 0.125, 0, 0, -2, 1.0 / 3.0, 0, 2, 0, -7.5, 0, 0, 0, 1};
  project.head.center = Vec3(0.1, -0.2, 1.0 / 7.0);
  project.settings.f = 0.75;
  project.settings.diameterScale = 0.0375;
  project.settings.k = 1.0 / 3.0;
  project.settings.sweep.sides = 17;
  project.settings.sweep.maxAngleDegrees = 4.5;
  project.settings.sweep.radiusTolerance = 0.015625;
  project.settings.sweep.minSamplesPerSegment = 3;
  project.settings.sweep.maxDepth = 9;

  Tuft a;
  a.id = 7;
  a.name = "fringe";
  a.points = {{0.1, -0.3, 0.9},
              {0.30000000000000004, -1e-300, 123456789.123456789},
              {5e-324, std::nextafter(1.0, 2.0), -999999999.0},
              {-0.0, 2.2250738585072014e-308, 1.0 / 3.0}};
  a.d = 73;
  a.p = 12;
  a.profile = ProfileShape::Linear;
  a.color = Color{0xab, 0x01, 0xfe};
  a.fill = 3;
  a.profileCurve = {0.25, 1.0 / 3.0, 1.0}; // kept while the profile is linear
  a.style.shape = CrossSectionShape::Crescent;
  a.style.flatness = 0.375;
  a.style.twist = -720.5;
  a.style.curl = {CurlKind::Spiral, 2.5, -3.25, 0.6};
  Tuft b;
  b.id = 2;
  b.name = "";
  b.points = {{1, 2, 3}, {4, 5, 6}};
  b.d = 1;
  b.p = 100;
  b.color = Color{0, 0, 0};
  b.profile = ProfileShape::Curve;
  b.profileCurve = {1.0};
  b.style.shape = CrossSectionShape::Triangle;
  project.tufts = {a, b};

  Fill fill;
  fill.id = 5;
  fill.name = "back";
  fill.start = 7;
  fill.end = 2;
  fill.mW = 42;
  fill.mU = 90;
  fill.mD = 98;
  fill.random = true;
  fill.seed = 4294967295u;
  fill.resample = true;
  fill.followScalp = true;
  Fill around;
  around.id = 9;
  around.start = 2;
  around.end = 2;
  around.mW = 100;
  around.mU = 100;
  around.mD = 100;
  around.seed = 0;
  project.fills = {fill, around};
  return project;
}

std::string message(const std::string& path, const std::string& reason) {
  return kSource + ": " + path + ": " + reason;
}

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

// ---------------------------------------------------------------------------------------------
// The document: syntax, nesting, structure

TEST(ProjectSyntax, EmptyFile) {
  EXPECT_EQ(parseError(std::string()), "x.tuft.json: top level: the file is empty");
  EXPECT_EQ(parseError(std::string(" \n\t\r\n")), "x.tuft.json: top level: the file is empty");
}

TEST(ProjectSyntax, ErrorsGiveLineAndColumn) {
  const std::string text = "{\n  \"format\": \"tuft-project\",\n  \"version\": tru\n}\n";
  EXPECT_EQ(parseError(text), "x.tuft.json: line 3, column 17: syntax error while parsing value - "
                              "invalid literal; last read: '\"version\": tru<U+000A>'");
  EXPECT_EQ(parseError(std::string("{\"a\" 1}")),
            "x.tuft.json: line 1, column 6: syntax error while parsing object separator - "
            "unexpected number literal; expected ':'");
  EXPECT_EQ(parseError(std::string("{\"format\": \"tuft-project\",}")),
            "x.tuft.json: line 1, column 27: syntax error while parsing object key - unexpected "
            "'}'; expected string literal");
}

TEST(ProjectSyntax, TrailingTextAndComments) {
  EXPECT_EQ(parseError(std::string("{} x")),
            "x.tuft.json: line 1, column 4: syntax error while parsing value - invalid literal; "
            "last read: '{} x'; expected end of input");
  EXPECT_EQ(parseError(std::string("// note\n{}")),
            "x.tuft.json: line 1, column 1: syntax error while parsing value - invalid literal; "
            "last read: '/'");
}

TEST(ProjectSyntax, TruncatedFile) {
  const std::string full = serializeProject(richProject());
  const std::string cut = full.substr(0, full.find("\"profile\""));
  const std::size_t lines = static_cast<std::size_t>(std::count(cut.begin(), cut.end(), '\n'));
  const std::size_t column = cut.size() - cut.rfind('\n');
  EXPECT_EQ(parseError(cut), "x.tuft.json: line " + std::to_string(lines + 1) + ", column " +
                                 std::to_string(column) +
                                 ": syntax error while parsing object key - unexpected end of "
                                 "input; expected string literal");
  EXPECT_EQ(parseError(std::string("{\"format\": \"tuft-pro")),
            "x.tuft.json: line 1, column 21: syntax error while parsing value - invalid string: "
            "missing closing quote; last read: '\"tuft-pro'");
  // Every prefix of a valid file is refused with a message, never a crash.
  for (std::size_t n = 0; n <= full.rfind('}'); n += 7) {
    const std::string error = parseError(full.substr(0, n));
    EXPECT_EQ(error.rfind("x.tuft.json: ", 0), 0u) << n;
    EXPECT_NE(error, "no error") << n;
  }
}

TEST(ProjectSyntax, InvalidUtf8) {
  // The byte is quoted as text, so that the message itself is valid UTF-8.
  EXPECT_EQ(parseError(std::string("{\"name\": \"a\xff\"}")),
            "x.tuft.json: line 1, column 12: syntax error while parsing value - invalid string: "
            "ill-formed UTF-8 byte; last read: '\"a\\xFF'");
  // A valid multi-byte character stays as it is.
  EXPECT_EQ(parseError(std::string("{\"name\": \"\xc3\xa9\x01")),
            "x.tuft.json: line 1, column 13: syntax error while parsing value - invalid string: "
            "control character U+0001 (SOH) must be escaped to \\u0001; last read: "
            "'\"\xc3\xa9<U+0001>'");
}

TEST(ProjectSyntax, BinaryGarbageGivesATextMessage) {
  // The first bytes of tests/hostile/projects/garbage.tuft.json.
  EXPECT_EQ(parseError(std::string("\xa5\x4d\xca\x18\x25\x30")),
            "x.tuft.json: line 1, column 1: syntax error while parsing value - invalid literal; "
            "last read: '\\xA5'");
  const std::string control = parseError(std::string("\x01\x02"));
  EXPECT_EQ(control, "x.tuft.json: line 1, column 1: syntax error while parsing value - invalid "
                     "literal; last read: '<U+0001>'");
  // Every message is valid UTF-8, whatever bytes the file holds.
  for (int byte = 0x80; byte <= 0xff; ++byte) {
    const std::string error = parseError(std::string(1, static_cast<char>(byte)) + "xyz");
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02X", byte);
    EXPECT_NE(error.find(hex), std::string::npos) << error;
    for (const char c : error) EXPECT_LT(static_cast<unsigned char>(c), 0x80) << error;
  }
}

TEST(ProjectSyntax, DeepNesting) {
  const std::string reason = ": arrays and objects nest deeper than 64 levels";
  EXPECT_EQ(parseError(std::string(100, '[')), "x.tuft.json: line 1, column 65" + reason);
  // A million levels: refused at level 65, without recursion or a huge document.
  EXPECT_EQ(parseError(std::string(1000000, '[') + std::string(1000000, ']')),
            "x.tuft.json: line 1, column 65" + reason);
  std::string objects;
  for (int i = 0; i < 200; ++i) objects += "{\"a\":";
  EXPECT_EQ(parseError(objects), "x.tuft.json: line 1, column 321" + reason);
  // Inside a real file, the location points at the bracket; brackets in strings do not count.
  const std::string deep = "{\"format\": \"tuft-project\", \"version\": 1,\n \"name\": \"[[[{{\",\n"
                           " \"tufts\": " +
                           std::string(70, '[');
  EXPECT_EQ(parseError(deep), "x.tuft.json: line 3, column 74" + reason);
  // 64 levels are read (and then refused for what they are).
  EXPECT_EQ(parseError(std::string(64, '[') + std::string(64, ']')),
            "x.tuft.json: top level: expected an object, got an array");
}

TEST(ProjectSyntax, DuplicateKeys) {
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project", "format": "tuft-project"})")),
            "x.tuft.json: format: duplicate key");
  std::string text = serializeProject(validProject());
  text.replace(text.find("\"d\": 50"), 7, "\"d\": 50, \"d\": 60");
  EXPECT_EQ(parseError(text), "x.tuft.json: tufts[0].d: duplicate key");
}

TEST(ProjectSyntax, TopLevelMustBeAnObject) {
  EXPECT_EQ(parseError(std::string("[]")),
            message("top level", "expected an object, got an array"));
  EXPECT_EQ(parseError(std::string("42")), message("top level", "expected an object, got 42"));
  EXPECT_EQ(parseError(std::string("\"tuft\"")),
            message("top level", "expected an object, got \"tuft\""));
  EXPECT_EQ(parseError(std::string("null")), message("top level", "expected an object, got null"));
}

TEST(ProjectSyntax, FormatAndVersion) {
  EXPECT_EQ(parseError(std::string("{}")),
            message("format", "required key is missing (is this a tuft project?)"));
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft", "version": 1})")),
            message("format", "expected \"tuft-project\", got \"tuft\""));
  EXPECT_EQ(parseError(std::string(R"({"format": 1})")),
            message("format", "expected \"tuft-project\", got 1"));
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project"})")),
            message("version", "required key is missing"));
  const auto version = [](const std::string& v) {
    return parseError(R"({"format": "tuft-project", "version": )" + v + "}");
  };
  EXPECT_EQ(version("7"), message("version", "unknown format version 7 (this program reads 1)"));
  EXPECT_EQ(version("0"), message("version", "unknown format version 0 (this program reads 1)"));
  EXPECT_EQ(version("1e20"),
            message("version", "unknown format version 1e20 (this program reads 1)"));
  EXPECT_EQ(version("99999999999999999999"),
            message("version", "unknown format version 1e20 (this program reads 1)"));
  EXPECT_EQ(version("\"1\""), message("version", "expected an integer, got \"1\""));
  EXPECT_EQ(version("1.5"), message("version", "expected an integer, got 1.5"));
  // A newer version is reported as such, not as its unknown keys.
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project", "version": 2, "hair": {}})")),
            message("version", "unknown format version 2 (this program reads 1)"));
}

TEST(ProjectSyntax, UnknownKeys) {
  Json json = validJson();
  json["colour"] = "red";
  EXPECT_EQ(parseError(json),
            message("colour", "unknown key (expected one of: format, version, name, head, "
                              "settings, tufts, fills)"));
  json = validJson();
  json["settings"]["diamterScale"] = 0.1;
  EXPECT_EQ(parseError(json),
            message("settings.diamterScale", "unknown key (did you mean \"diameterScale\"?)"));
  json = validJson();
  json["tufts"][2]["Colour"] = "#000000";
  EXPECT_EQ(parseError(json), message("tufts[2].Colour", "unknown key (did you mean \"color\"?)"));
  json = validJson();
  json["tufts"][0]["width"] = 3;
  EXPECT_EQ(parseError(json),
            message("tufts[0].width", "unknown key (expected one of: id, name, points, d, p, "
                                      "profile, color, fill, profileCurve, shape, flatness, "
                                      "twist, curl)"));
  json = validJson();
  json["fills"][0]["mw"] = 3;
  EXPECT_EQ(parseError(json), message("fills[0].mw", "unknown key (did you mean \"mW\"?)"));
  json = validJson();
  json["settings"]["sampling"]["maxdepth"] = 3; // near misses ignore case
  EXPECT_EQ(parseError(json),
            message("settings.sampling.maxdepth", "unknown key (did you mean \"maxDepth\"?)"));
  json = validJson();
  json["head"]["centre"] = {0, 0, 0};
  EXPECT_EQ(parseError(json), message("head.centre", "unknown key (did you mean \"center\"?)"));
  json = validJson();
  json["head"]["threads"] = 2;
  EXPECT_EQ(parseError(json), message("head.threads", "unknown key (expected one of: builtin, "
                                                      "path, up, front, transform, center)"));
}

TEST(ProjectSyntax, WrongContainers) {
  Json json = validJson();
  json["head"] = "mannequin";
  EXPECT_EQ(parseError(json), message("head", "expected an object, got \"mannequin\""));
  json = validJson();
  json["settings"] = Json::array();
  EXPECT_EQ(parseError(json), message("settings", "expected an object, got an array"));
  json = validJson();
  json["settings"]["sampling"] = 6;
  EXPECT_EQ(parseError(json), message("settings.sampling", "expected an object, got 6"));
  json = validJson();
  json["tufts"] = Json::object();
  EXPECT_EQ(parseError(json), message("tufts", "expected an array, got an object"));
  json = validJson();
  json["tufts"][1] = 5;
  EXPECT_EQ(parseError(json), message("tufts[1]", "expected an object, got 5"));
  json = validJson();
  json["fills"] = nullptr;
  EXPECT_EQ(parseError(json), message("fills", "expected an array, got null"));
  json = validJson();
  json["fills"][0] = Json::array();
  EXPECT_EQ(parseError(json), message("fills[0]", "expected an object, got an array"));
}

TEST(ProjectSyntax, StringsWhereStringsGo) {
  Json json = validJson();
  json["name"] = 5;
  EXPECT_EQ(parseError(json), message("name", "expected a string, got 5"));
  json = validJson();
  json["tufts"][0]["name"] = false;
  EXPECT_EQ(parseError(json), message("tufts[0].name", "expected a string, got false"));
  json = validJson();
  json["fills"][0]["name"] = Json::object();
  EXPECT_EQ(parseError(json), message("fills[0].name", "expected a string, got an object"));
  // Long values are cut in messages.
  json = validJson();
  json["head"]["up"] = std::string(100, 'u');
  EXPECT_EQ(parseError(json), message("head.up", "expected one of +x, -x, +y, -y, +z, -z, got \"" +
                                                     std::string(40, 'u') + "...\""));
}

// ---------------------------------------------------------------------------------------------
// Numbers

TEST(ProjectNumbers, CoordinatesMustBeFiniteNumbers) {
  const std::string where = "tufts[0].points[2][1]";
  for (const Json& bad : {Json("NaN"), Json("Inf"), Json("1e999"), Json(true), Json(nullptr),
                          Json::array(), Json("0.5")}) {
    Json json = validJson();
    json["tufts"][0]["points"][2][1] = bad;
    EXPECT_EQ(parseError(json), message(where, "expected a finite number")) << bad.dump();
  }
}

TEST(ProjectNumbers, OverflowingNumbers) {
  std::string text = serializeProject(validProject());
  const std::string first = "[0.1, -1.8, 0.2]";
  ASSERT_NE(text.find(first), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find(first), first.size(), "[0.1, 1e999, 0.2]");
  EXPECT_EQ(parseError(bad), message("tufts[0].points[2][1]", "expected a finite number"));
  bad = text;
  bad.replace(bad.find(first), first.size(), "[0.1, -1.8, -2E+400]");
  EXPECT_EQ(parseError(bad), message("tufts[0].points[2][2]", "expected a finite number"));
  bad = text;
  bad.replace(bad.find("\"d\": 50"), 7, "\"d\": 1e999");
  EXPECT_EQ(parseError(bad), message("tufts[0].d", "expected a finite number"));
  bad = text;
  bad.replace(bad.find("\"f\": 1.0"), 8, "\"f\": 1e400");
  EXPECT_EQ(parseError(bad), message("settings.f", "expected a finite number"));
}

TEST(ProjectNumbers, HugeFiniteNumbers) {
  Json json = validJson();
  json["tufts"][0]["points"][1][0] = 1e300;
  EXPECT_EQ(parseError(json), message("tufts[0].points[1][0]", "1e300 is outside -1e9..1e9"));
  json = validJson();
  json["tufts"][0]["points"][1][2] = -1.5e9;
  EXPECT_EQ(parseError(json), message("tufts[0].points[1][2]", "-1.5e9 is outside -1e9..1e9"));
  json = validJson();
  json["tufts"][3]["d"] = 1000000000000LL;
  EXPECT_EQ(parseError(json), message("tufts[3].d", "1000000000000 is outside 1..100"));
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project", "version": 1, "tufts": [)"
                                   R"({"id": 18446744073709551615, "points": []}]})")),
            message("tufts[0].id", "18446744073709551615 is outside 1..2147483647"));
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project", "version": 1, "tufts": [)"
                                   R"({"id": 123456789012345678901234567890}]})")),
            message("tufts[0].id", "1.2345678901234568e29 is outside 1..2147483647"));
  EXPECT_EQ(parseError(std::string(R"({"format": "tuft-project", "version": 1, "tufts": [)"
                                   R"({"id": -9223372036854775808}]})")),
            message("tufts[0].id", "-9223372036854775808 is outside 1..2147483647"));
  json = validJson();
  json["fills"][0]["seed"] = 4294967296LL;
  EXPECT_EQ(parseError(json), message("fills[0].seed", "4294967296 is outside 0..4294967295"));
  json = validJson();
  json["fills"][0]["seed"] = -1;
  EXPECT_EQ(parseError(json), message("fills[0].seed", "-1 is outside 0..4294967295"));
  json = validJson();
  json["settings"]["f"] = 1e308;
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectNumbers, IntegersWhereIntegersGo) {
  Json json = validJson();
  json["tufts"][0]["d"] = "abc";
  EXPECT_EQ(parseError(json), message("tufts[0].d", "expected an integer, got \"abc\""));
  json = validJson();
  json["tufts"][0]["d"] = 50.5;
  EXPECT_EQ(parseError(json), message("tufts[0].d", "expected an integer, got 50.5"));
  json = validJson();
  json["tufts"][1]["p"] = true;
  EXPECT_EQ(parseError(json), message("tufts[1].p", "expected an integer, got true"));
  json = validJson();
  json["tufts"][1]["id"] = "2";
  EXPECT_EQ(parseError(json), message("tufts[1].id", "expected an integer, got \"2\""));
  json = validJson();
  json["settings"]["sides"] = Json::array({12});
  EXPECT_EQ(parseError(json), message("settings.sides", "expected an integer, got an array"));
  json = validJson();
  json["fills"][0]["mW"] = nullptr;
  EXPECT_EQ(parseError(json), message("fills[0].mW", "expected an integer, got null"));
  json = validJson();
  json["fills"][0]["seed"] = 0.25;
  EXPECT_EQ(parseError(json), message("fills[0].seed", "expected an integer, got 0.25"));
}

TEST(ProjectNumbers, Booleans) {
  Json json = validJson();
  json["fills"][0]["random"] = "yes";
  EXPECT_EQ(parseError(json), message("fills[0].random", "expected true or false, got \"yes\""));
  json = validJson();
  json["fills"][0]["resample"] = 1;
  EXPECT_EQ(parseError(json), message("fills[0].resample", "expected true or false, got 1"));
  json = validJson();
  json["fills"][0]["followScalp"] = "no";
  EXPECT_EQ(parseError(json),
            message("fills[0].followScalp", "expected true or false, got \"no\""));
}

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
// The head

TEST(ProjectStyles, DefaultsAreNotWrittenAndReadBack) {
  // A round, straight tuft writes exactly the keys it did before styles existed.
  const std::string text = serializeProject(validProject());
  for (const char* key : {"profileCurve", "shape", "flatness", "twist", "curl"})
    EXPECT_EQ(text.find(std::string("\"") + key + "\""), std::string::npos) << key;
  const Project back = parseProject(text, kSource);
  for (const Tuft& t : back.tufts) {
    EXPECT_TRUE(t.profileCurve.empty());
    EXPECT_TRUE(t.style == TuftStyle{});
  }
}

TEST(ProjectStyles, KeysAreRead) {
  Json json = validJson();
  json["tufts"][1]["profile"] = "curve";
  json["tufts"][1]["profileCurve"] = {0.5, 1, 0.25};
  json["tufts"][1]["shape"] = "diamond";
  json["tufts"][1]["flatness"] = 0.75;
  json["tufts"][1]["twist"] = -90;
  json["tufts"][1]["curl"] = {{"kind", "wave"}, {"amplitude", 1.5}, {"turns", 3}, {"start", 0.5}};
  const Project p = parseProject(json.dump(), kSource);
  const Tuft& t = p.tufts[1];
  EXPECT_EQ(t.profile, ProfileShape::Curve);
  EXPECT_EQ(t.profileCurve, (std::vector<double>{0.5, 1.0, 0.25}));
  EXPECT_EQ(t.style.shape, CrossSectionShape::Diamond);
  EXPECT_EQ(t.style.flatness, 0.75);
  EXPECT_EQ(t.style.twist, -90.0);
  EXPECT_EQ(t.style.curl, (Curl{CurlKind::Wave, 1.5, 3.0, 0.5}));
  // Only the curl's kind is required; the rest default to 0.
  json["tufts"][1]["curl"] = {{"kind", "spiral"}};
  EXPECT_EQ(parseProject(json.dump(), kSource).tufts[1].style.curl,
            (Curl{CurlKind::Spiral, 0, 0, 0}));
  // The written form, in the order of the tables, after the keys of a plain tuft.
  Project q = validProject();
  q.tufts.resize(1);
  q.fills.clear();
  q.tufts[0].style.twist = 45;
  q.tufts[0].style.curl = {CurlKind::Spiral, 0.5, 2, 0.25};
  const std::string text = serializeProject(q);
  EXPECT_NE(text.find("      \"color\": \"#4a3b8c\",\n      \"twist\": 45.0,\n      \"curl\": {\n"
                      "        \"kind\": \"spiral\",\n        \"amplitude\": 0.5,\n"
                      "        \"turns\": 2.0,\n        \"start\": 0.25\n      }\n"),
            std::string::npos)
      << text;
}

TEST(ProjectStyles, BadValuesGiveTheirMessages) {
  const auto with = [](const char* key, const Json& value, std::size_t index = 0) {
    Json json = validJson();
    json["tufts"][index][key] = value;
    return parseError(json);
  };
  EXPECT_EQ(with("shape", "square", 3),
            message("tufts[3].shape", "expected \"round\", \"ellipse\", \"triangle\", "
                                      "\"diamond\" or \"crescent\", got \"square\""));
  EXPECT_EQ(with("shape", 2), message("tufts[0].shape", "expected \"round\", \"ellipse\", "
                                                        "\"triangle\", \"diamond\" or "
                                                        "\"crescent\", got 2"));
  EXPECT_EQ(with("flatness", 1.5), message("tufts[0].flatness", "1.5 is outside 0..1"));
  EXPECT_EQ(with("flatness", -0.25), message("tufts[0].flatness", "-0.25 is outside 0..1"));
  EXPECT_EQ(with("flatness", "flat"), message("tufts[0].flatness", "expected a finite number"));
  EXPECT_EQ(with("flatness", 1), "no error");
  EXPECT_EQ(with("twist", 3600.5, 3), message("tufts[3].twist", "3600.5 is outside -3600..3600"));
  EXPECT_EQ(with("twist", -3600), "no error");
  EXPECT_EQ(with("profileCurve", Json::array()),
            message("tufts[0].profileCurve", "a profile curve needs at least 1 value"));
  EXPECT_EQ(with("profileCurve", 0.5),
            message("tufts[0].profileCurve", "expected an array, got 0.5"));
  EXPECT_EQ(with("profileCurve", Json(std::vector<double>(17, 0.5))),
            message("tufts[0].profileCurve", "17 values, at most 16 are allowed"));
  EXPECT_EQ(with("profileCurve", {0.5, 1.25}),
            message("tufts[0].profileCurve[1]", "1.25 is outside (0, 1]"));
  EXPECT_EQ(with("profileCurve", {0.5, -0.0}),
            message("tufts[0].profileCurve[1]", "-0 is outside (0, 1]"));
  EXPECT_EQ(with("profileCurve", {0.5, "x"}),
            message("tufts[0].profileCurve[1]", "expected a finite number"));
  EXPECT_EQ(with("profile", "curve"),
            message("tufts[0].profileCurve", "required when profile is \"curve\""));
  EXPECT_EQ(with("curl", "spiral"), message("tufts[0].curl", "expected an object, got \"spiral\""));
  EXPECT_EQ(with("curl", Json::object()), message("tufts[0].curl.kind", "required key is missing"));
  EXPECT_EQ(
      with("curl", {{"kind", "zigzag"}}),
      message("tufts[0].curl.kind", "expected \"none\", \"wave\" or \"spiral\", got \"zigzag\""));
  EXPECT_EQ(with("curl", {{"kind", "wave"}, {"turn", 2}}),
            message("tufts[0].curl.turn", "unknown key (did you mean \"turns\"?)"));
  EXPECT_EQ(with("curl", {{"kind", "wave"}, {"amplitude", 10.5}}),
            message("tufts[0].curl.amplitude", "10.5 is outside 0..10"));
  EXPECT_EQ(with("curl", {{"kind", "wave"}, {"turns", -25}}),
            message("tufts[0].curl.turns", "-25 is outside -20..20"));
  EXPECT_EQ(with("curl", {{"kind", "wave"}, {"start", 1}}),
            message("tufts[0].curl.start", "1 is outside [0, 1)"));
  EXPECT_EQ(with("curl", {{"kind", "wave"}, {"start", -0.5}}),
            message("tufts[0].curl.start", "-0.5 is outside [0, 1)"));
  EXPECT_EQ(with("curl", {{"kind", "none"}, {"amplitude", 10}, {"turns", 20}, {"start", 0.99}}),
            "no error");
}

TEST(ProjectStyles, GeometryCarriesTheStyle) {
  Tuft tuft = makeTuft(3, 0.5);
  tuft.profile = ProfileShape::Curve;
  tuft.profileCurve = {0.5, 1.0};
  tuft.style.shape = CrossSectionShape::Ellipse;
  tuft.style.flatness = 0.5;
  tuft.style.twist = 30;
  tuft.style.curl = {CurlKind::Wave, 1, 2, 0.5};
  const TuftGeometry geometry = tuftGeometry(tuft, ProjectSettings{});
  EXPECT_EQ(geometry.profile, ProfileShape::Curve);
  EXPECT_EQ(geometry.profileCurve, tuft.profileCurve);
  EXPECT_TRUE(geometry.style == tuft.style);
}

TEST(ProjectHead, BuiltinOrPath) {
  Json json = validJson();
  json["head"]["path"] = "heads/x.obj";
  EXPECT_EQ(parseError(json), message("head", "give either builtin or path, not both"));
  json["head"].erase("path");
  json["head"].erase("builtin");
  EXPECT_EQ(parseError(json), message("head", "give either builtin or path"));
  // An empty name is no name, as in a Project whose builtin is cleared.
  json["head"]["builtin"] = "";
  EXPECT_EQ(parseError(json), message("head", "give either builtin or path"));
  json["head"]["builtin"] = "../mannequin";
  EXPECT_EQ(parseError(json),
            message("head.builtin", "\"../mannequin\" is not a builtin head name (letters, "
                                    "digits, '-' and '_')"));
  json["head"]["builtin"] = 1;
  EXPECT_EQ(parseError(json), message("head.builtin", "expected a string, got 1"));
  json["head"].erase("builtin");
  json["head"]["path"] = "";
  EXPECT_EQ(parseError(json), message("head", "give either builtin or path"));
  json["head"]["path"] = Json::array();
  EXPECT_EQ(parseError(json), message("head.path", "expected a string, got an array"));
}

TEST(ProjectHead, PathIsRelativeAndInside) {
  Json json = validJson();
  json["head"].erase("builtin");
  json["head"]["path"] = "/etc/passwd";
  EXPECT_EQ(parseError(json), message("head.path", "'/etc/passwd' is absolute (give it relative "
                                                   "to the project folder)"));
  json["head"]["path"] = "../heads/x.obj";
  EXPECT_EQ(parseError(json), message("head.path", "'../heads/x.obj' leaves the project folder "
                                                   "('..' is not allowed)"));
  json["head"]["path"] = "heads/../../x.obj";
  EXPECT_EQ(parseError(json), message("head.path", "'heads/../../x.obj' leaves the project "
                                                   "folder ('..' is not allowed)"));
  json["head"]["path"] = std::string("heads/x\0.obj", 12);
  EXPECT_EQ(parseError(json), message("head.path", "contains a NUL character"));
  // Without a folder, no file is looked at.
  json["head"]["path"] = "heads/x.obj";
  EXPECT_EQ(parseError(json), "no error");
  // "..." and "..x" are names, not the parent.
  json["head"]["path"] = "heads/..x/.../x.obj";
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectHead, PathFileChecks) {
  TempDir dir;
  fs::create_directories(dir.path() / "heads" / "sub.obj");
  writeFile(dir.file("heads/x.obj"), "v 0 0 0\n");
  TempDir outside;
  writeFile(outside.file("y.obj"), "v 0 0 0\n");
  fs::create_symlink(outside.file("y.obj"), dir.path() / "heads" / "link.obj");
  fs::create_symlink(dir.file("heads/x.obj"), dir.path() / "heads" / "inner.obj");
  fs::create_symlink(dir.file("heads/gone.obj"), dir.path() / "heads" / "dangling.obj");

  const std::string base = dir.path().string();
  Json json = validJson();
  json["head"].erase("builtin");
  const auto with = [&](const std::string& path) {
    json["head"]["path"] = path;
    return parseError(json, base);
  };
  EXPECT_EQ(with("heads/x.obj"), "no error");
  EXPECT_EQ(with("./heads/x.obj"), "no error");
  EXPECT_EQ(with("heads/inner.obj"), "no error");
  EXPECT_EQ(with("heads/none.obj"), message("head.path", "no such file 'heads/none.obj'"));
  EXPECT_EQ(with("heads/dangling.obj"), message("head.path", "no such file 'heads/dangling.obj'"));
  EXPECT_EQ(with("heads"), message("head.path", "'heads' is a directory"));
  EXPECT_EQ(with("heads/sub.obj"), message("head.path", "'heads/sub.obj' is a directory"));
  EXPECT_EQ(with("heads/link.obj"),
            message("head.path", "'heads/link.obj' points outside the project folder"));
  // A base folder given with a trailing separator or as a relative path works the same.
  json["head"]["path"] = "heads/x.obj";
  EXPECT_EQ(parseError(json, base + "/"), "no error");
  json["head"]["path"] = "heads/none.obj";
  EXPECT_EQ(parseError(json, base + "/"), message("head.path", "no such file 'heads/none.obj'"));
}

TEST(ProjectHead, Orientation) {
  Json json = validJson();
  json["head"]["up"] = "up";
  EXPECT_EQ(parseError(json),
            message("head.up", "expected one of +x, -x, +y, -y, +z, -z, got \"up\""));
  json["head"]["up"] = "z";
  EXPECT_EQ(parseError(json),
            message("head.up", "expected one of +x, -x, +y, -y, +z, -z, got \"z\""));
  json["head"]["up"] = "+y";
  json["head"]["front"] = "+Z";
  EXPECT_EQ(parseError(json),
            message("head.front", "expected one of +x, -x, +y, -y, +z, -z, got \"+Z\""));
  json["head"]["front"] = "-y";
  EXPECT_EQ(parseError(json), message("head.front", "\"-y\" is parallel to head.up \"+y\""));
  json["head"]["front"] = "+y";
  EXPECT_EQ(parseError(json), message("head.front", "\"+y\" is parallel to head.up \"+y\""));
  json["head"]["front"] = "+x";
  EXPECT_EQ(parseError(json), "no error");
  json["head"]["front"] = 3;
  EXPECT_EQ(parseError(json), message("head.front", "expected a string, got 3"));
}

TEST(ProjectHead, Transform) {
  Json json = validJson();
  json["head"]["transform"] = {1, 0, 0};
  EXPECT_EQ(parseError(json), message("head.transform", "expected 16 numbers (a row-major 4x4 "
                                                        "matrix), got an array of length 3"));
  json["head"]["transform"] = "identity";
  EXPECT_EQ(parseError(json), message("head.transform", "expected 16 numbers (a row-major 4x4 "
                                                        "matrix), got \"identity\""));
  json = validJson();
  json["head"]["transform"][5] = "1";
  EXPECT_EQ(parseError(json), message("head.transform[5]", "expected a finite number"));
  json = validJson();
  json["head"]["transform"][14] = 0.5;
  EXPECT_EQ(parseError(json),
            message("head.transform", "the last row must be 0, 0, 0, 1 (an affine transform)"));
  json = validJson();
  json["head"]["transform"][10] = 0;
  EXPECT_EQ(parseError(json),
            message("head.transform", "the linear part is singular (it flattens the head)"));
  // Scale, rotation, mirror and translation are all fine; so is a uniformly tiny scale.
  json = validJson();
  json["head"]["transform"] = {0, -2, 0, 5, 2, 0, 0, -1, 0, 0, -2, 3, 0, 0, 0, 1};
  EXPECT_EQ(parseError(json), "no error");
  json["head"]["transform"] = {1e-6, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 1e-6, 0, 0, 0, 0, 1};
  EXPECT_EQ(parseError(json), "no error");
}

TEST(ProjectHead, Center) {
  Json json = validJson();
  json["head"]["center"] = {0, 0};
  EXPECT_EQ(parseError(json),
            message("head.center", "expected [x, y, z], got an array of length 2"));
  json["head"]["center"] = {0, "0", 0};
  EXPECT_EQ(parseError(json), message("head.center[1]", "expected a finite number"));
  json["head"]["center"] = {0, 0, 2e9};
  EXPECT_EQ(parseError(json), message("head.center[2]", "2e9 is outside -1e9..1e9"));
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

// ---------------------------------------------------------------------------------------------
// Files

std::string loadError(const std::string& path) {
  try {
    loadProject(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(ProjectFiles, LoadMissingFileOrFolder) {
  TempDir dir;
  const std::string missing = dir.file("none.tuft.json");
  EXPECT_EQ(loadError(missing), missing + ": no such file");
  EXPECT_EQ(loadError(dir.file("none/x.tuft.json")),
            dir.file("none/x.tuft.json") + ": no such file");
  EXPECT_EQ(loadError(dir.path().string()), dir.path().string() + ": is a directory");
  const std::string fifo = dir.file("pipe.tuft.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadError(fifo), fifo + ": not a regular file");
}

TEST(ProjectFiles, LoadUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  TempDir dir;
  const std::string path = dir.file("locked.tuft.json");
  writeFile(path, serializeProject(validProject()));
  fs::permissions(path, fs::perms::none);
  EXPECT_EQ(loadError(path), path + ": cannot read: Permission denied");
}

TEST(ProjectFiles, LoadReportsContentProblemsWithThePath) {
  TempDir dir;
  const std::string path = dir.file("bad.tuft.json");
  writeFile(path, "");
  EXPECT_EQ(loadError(path), path + ": top level: the file is empty");
  Json json = validJson();
  json["tufts"][3]["d"] = 0;
  writeFile(path, json.dump(2));
  EXPECT_EQ(loadError(path), path + ": tufts[3].d: 0 is outside 1..100");
}

TEST(ProjectFiles, LoadResolvesTheHeadNextToTheFile) {
  TempDir dir;
  fs::create_directories(dir.path() / "p" / "heads");
  Project project = validProject();
  project.head.builtin.clear();
  project.head.path = "heads/x.obj";
  const std::string path = (dir.path() / "p" / "x.tuft.json").string();
  saveProject(project, path);
  EXPECT_EQ(loadError(path), path + ": head.path: no such file 'heads/x.obj'");
  writeFile((dir.path() / "p" / "heads" / "x.obj").string(), "v 0 0 0\n");
  EXPECT_TRUE(loadProject(path) == project);
  // A relative file name resolves against the current folder.
  const fs::path previous = fs::current_path();
  fs::current_path(dir.path() / "p");
  const std::string error = loadError("x.tuft.json");
  fs::current_path(previous);
  EXPECT_EQ(error, "no error");
}

TEST(ProjectFiles, SaveReplacesTheOldFile) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old content");
  const Project project = validProject();
  saveProject(project, path);
  EXPECT_EQ(readFile(path), serializeProject(project));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveKeepsThePermissions) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  saveProject(validProject(), path);
  EXPECT_EQ(fs::status(path).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(ProjectFiles, SaveThroughASymlinkWritesTheTarget) {
  TempDir dir;
  const std::string target = dir.file("real.tuft.json");
  const std::string link = dir.file("link.tuft.json");
  writeFile(target, "old");
  fs::create_symlink(target, link);
  saveProject(validProject(), link);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(readFile(target), serializeProject(validProject()));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"link.tuft.json", "real.tuft.json"}));
}

TEST(ProjectFiles, SaveOverADirectoryFails) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  fs::create_directory(path);
  writeFile(dir.file("x.tuft.json/inside"), "keep");
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot save: Is a directory");
  }
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(readFile(dir.file("x.tuft.json/inside")), "keep");
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveIntoAReadOnlyFolderLeavesTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into folders whatever their permissions";
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  const std::string old = "{\"old\": true}\n";
  writeFile(path, old);
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot save: Permission denied");
  }
  fs::permissions(dir.path(), fs::perms::owner_all);
  EXPECT_EQ(readFile(path), old);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveFailureBeforeWritingLeavesTheOldFile) {
  // A name at the file system's limit leaves no room for the temporary's suffix: the save
  // fails after everything was prepared, as a full or read-only folder would.
  TempDir dir;
  const std::string path = dir.file(std::string(250, 'n'));
  const std::string old = "{\"old\": true}\n";
  writeFile(path, old);
  ASSERT_EQ(readFile(path), old);
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot save: File name too long");
  }
  EXPECT_EQ(readFile(path), old);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{std::string(250, 'n')});
}

TEST(ProjectFiles, SaveIntoAMissingFolderFails) {
  TempDir dir;
  const std::string path = dir.file("none/x.tuft.json");
  try {
    saveProject(validProject(), path);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot save: folder " + dir.file("none") + " does not exist");
  }
  EXPECT_TRUE(listDir(dir.path()).empty());
}

TEST(ProjectFiles, SaveRefusesAnInvalidProject) {
  TempDir dir;
  const std::string path = dir.file("x.tuft.json");
  writeFile(path, "old");
  Project project = validProject();
  project.tufts[3].d = 0;
  try {
    saveProject(project, path);
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), path + ": tufts[3].d: 0 is outside 1..100");
  }
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"x.tuft.json"});
}

TEST(ProjectFiles, SaveToAnEmptyPathFails) {
  EXPECT_THROW(saveProject(validProject(), ""), IoError);
}

} // namespace
