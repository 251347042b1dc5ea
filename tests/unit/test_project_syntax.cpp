// The project file (docs/project-format.md): the exact message of every document it refuses for
// its syntax, nesting, structure, keys and numbers.
#include "tuft/error.h"
#include "tuft/project.h"

#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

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
                              "settings, tufts, fills, references, groups)"));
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
                                      "twist, curl, keepOutside, rig, spring, mirrorOf)"));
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
  json["settings"]["f"] = 1e308; // the range the sweep can do (docs/project-format.md)
  EXPECT_EQ(parseError(json), message("settings.f", "1e308 is outside 1e-6..1e9"));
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

} // namespace
