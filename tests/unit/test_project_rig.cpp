// The project file's rig and spring keys (docs/project-format.md, "rig and spring"): absent,
// they change nothing that is saved; set, they round-trip exactly; settings.spring fills in the
// defaults; every value out of range gets its exact message naming the whole key path, in
// settings, a tuft and a fill alike.
#include "tuft/error.h"
#include "tuft/project.h"

#include "files.h"
#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;

const std::string kSamples = std::string(TUFT_TEST_DATA_DIR) + "/samples/";

// validJson() with `value` at the key path `where` ("settings", "tufts/2" or "fills/0") under
// `object` ("rig" or "spring").
Json withAt(const std::string& where, const char* object, const Json& value) {
  Json json = validJson();
  Json* at = &json[where.substr(0, where.find('/'))];
  if (where.find('/') != std::string::npos)
    at = &(*at)[static_cast<std::size_t>(std::stoul(where.substr(where.find('/') + 1)))];
  (*at)[object] = value;
  return json;
}

// The message parsing gives for one bad rig or spring object at `where`.
std::string rigError(const std::string& where, const Json& rig) {
  return parseError(withAt(where, "rig", rig));
}
std::string springError(const std::string& where, const Json& spring) {
  return parseError(withAt(where, "spring", spring));
}

// The project-file path of `where` ("tufts/2" -> "tufts[2]").
std::string pathOf(const std::string& where) {
  const std::size_t slash = where.find('/');
  if (slash == std::string::npos) return where;
  return where.substr(0, slash) + "[" + where.substr(slash + 1) + "]";
}

// Every key set: the hairstyle's rig and spring, a tuft's and a fill's overrides.
Project riggedProject() {
  Project project = richProject();
  project.settings.rig = RigSettings{std::nullopt, 2.5};
  SpringSettings all;
  all.stiffness = 0.7;
  all.gravityPower = 1.0 / 3.0;
  all.gravityDir = Vec3(0.6, 0.0, -0.8);
  all.dragForce = 0.125;
  all.hitRadiusScale = 3.75;
  project.settings.spring = all;
  project.tufts[0].rig = RigSettings{12, std::nullopt};
  project.tufts[0].spring = SpringOverrides{0.1, std::nullopt, Vec3(0.0, 1.0, 0.0), 1.0, 0.0};
  project.tufts[1].rig = RigSettings{}; // {}: sets neither, still written
  project.fills[0].rig = RigSettings{std::nullopt, 1e6};
  project.fills[0].spring = SpringOverrides{std::nullopt, 2.0, std::nullopt, std::nullopt, 4.0};
  project.fills[1].spring = SpringOverrides{};
  return project;
}

// ---------------------------------------------------------------------------------------------
// Absent keys

TEST(ProjectRig, SamplesWithoutTheKeysSaveByteForByteAndLoadUnset) {
  for (const char* name : {"anime-bob.tuft.json", "fig9.tuft.json", "styles-hairstyle.tuft.json"}) {
    const std::string path = kSamples + name;
    const std::string text = readFile(path);
    ASSERT_FALSE(text.empty()) << path;
    ASSERT_EQ(text.find("\"rig\""), std::string::npos) << path;
    ASSERT_EQ(text.find("\"spring\""), std::string::npos) << path;
    const Project project = loadProject(path);
    EXPECT_FALSE(project.settings.rig.has_value()) << path;
    EXPECT_FALSE(project.settings.spring.has_value()) << path;
    for (const Tuft& tuft : project.tufts) {
      EXPECT_FALSE(tuft.rig.has_value()) << path << " tuft " << tuft.id;
      EXPECT_FALSE(tuft.spring.has_value()) << path << " tuft " << tuft.id;
    }
    for (const Fill& fill : project.fills) {
      EXPECT_FALSE(fill.rig.has_value()) << path << " fill " << fill.id;
      EXPECT_FALSE(fill.spring.has_value()) << path << " fill " << fill.id;
    }
    EXPECT_EQ(serializeProject(project), text) << path;
  }
}

TEST(ProjectRig, TheRiggedSampleSavesByteForByte) {
  const std::string path = kSamples + "anime-bob-rig.tuft.json";
  const std::string text = readFile(path);
  const Project project = loadProject(path);
  ASSERT_TRUE(project.settings.rig.has_value());
  EXPECT_EQ(*project.settings.rig, (RigSettings{std::nullopt, 2.5}));
  ASSERT_TRUE(project.settings.spring.has_value());
  EXPECT_EQ(project.settings.spring->gravityPower, 0.3);
  EXPECT_EQ(project.settings.spring->dragForce, 0.45);
  EXPECT_EQ(serializeProject(project), text);
}

// ---------------------------------------------------------------------------------------------
// Every key set

TEST(ProjectRig, EveryKeyRoundTripsExactly) {
  const Project project = riggedProject();
  const std::string text = serializeProject(project);
  const Project back = parseProject(text, kSource, "");
  EXPECT_TRUE(back == project);
  EXPECT_EQ(back.settings.rig, project.settings.rig);
  EXPECT_EQ(back.settings.spring, project.settings.spring);
  for (std::size_t i = 0; i < project.tufts.size(); ++i) {
    EXPECT_EQ(back.tufts[i].rig, project.tufts[i].rig) << i;
    EXPECT_EQ(back.tufts[i].spring, project.tufts[i].spring) << i;
  }
  for (std::size_t i = 0; i < project.fills.size(); ++i) {
    EXPECT_EQ(back.fills[i].rig, project.fills[i].rig) << i;
    EXPECT_EQ(back.fills[i].spring, project.fills[i].spring) << i;
  }
  EXPECT_EQ(serializeProject(back), text);

  // The saved keys: settings.spring with all five, overrides with the keys given, in order.
  const Json json = Json::parse(text);
  EXPECT_EQ(json["settings"]["rig"].dump(), R"({"jointSpacing":2.5})");
  EXPECT_EQ(json["settings"]["spring"].dump(),
            R"({"stiffness":0.7,"gravityPower":0.3333333333333333,"gravityDir":[0.6,0.0,-0.8],)"
            R"("dragForce":0.125,"hitRadiusScale":3.75})");
  EXPECT_EQ(json["tufts"][0]["rig"].dump(), R"({"joints":12})");
  EXPECT_EQ(json["tufts"][0]["spring"].dump(),
            R"({"stiffness":0.1,"gravityDir":[0.0,1.0,0.0],"dragForce":1.0,"hitRadiusScale":0.0})");
  EXPECT_EQ(json["tufts"][1]["rig"].dump(), "{}");
  EXPECT_FALSE(json["tufts"][1].contains("spring"));
  EXPECT_EQ(json["fills"][0]["rig"].dump(), R"({"jointSpacing":1000000.0})");
  EXPECT_EQ(json["fills"][0]["spring"].dump(), R"({"gravityPower":2.0,"hitRadiusScale":4.0})");
  EXPECT_FALSE(json["fills"][1].contains("rig"));
  EXPECT_EQ(json["fills"][1]["spring"].dump(), "{}");
  // The keys come last in their objects, after the keys that were there before them.
  const std::vector<std::string> settingsKeys = [&] {
    std::vector<std::string> keys;
    for (const auto& item : json["settings"].items()) keys.push_back(item.key());
    return keys;
  }();
  ASSERT_GE(settingsKeys.size(), 2u);
  EXPECT_EQ(settingsKeys[settingsKeys.size() - 2], "rig");
  EXPECT_EQ(settingsKeys.back(), "spring");
  EXPECT_EQ(validateError(project), "no error");
}

TEST(ProjectRig, SettingsSpringTakesTheDefaultsForTheKeysLeftOut) {
  Json json = validJson();
  json["settings"]["spring"] = {{"gravityPower", 1.5}, {"gravityDir", {1.0, 0.0, 0.0}}};
  const Project project = parseProject(json.dump(), kSource, "");
  ASSERT_TRUE(project.settings.spring.has_value());
  const SpringSettings& s = *project.settings.spring;
  EXPECT_EQ(s.stiffness, 1.0);
  EXPECT_EQ(s.gravityPower, 1.5);
  EXPECT_EQ(s.gravityDir, Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(s.dragForce, 0.4);
  EXPECT_EQ(s.hitRadiusScale, 1.0);
  // Written back with all five.
  EXPECT_EQ(Json::parse(serializeProject(project))["settings"]["spring"].dump(),
            R"({"stiffness":1.0,"gravityPower":1.5,"gravityDir":[1.0,0.0,0.0],)"
            R"("dragForce":0.4,"hitRadiusScale":1.0})");

  // {} is every default, and is still set.
  json["settings"]["spring"] = Json::object();
  const Project empty = parseProject(json.dump(), kSource, "");
  ASSERT_TRUE(empty.settings.spring.has_value());
  EXPECT_EQ(*empty.settings.spring, SpringSettings{});

  // A tuft's or a fill's spring keeps only the keys given.
  json = validJson();
  json["tufts"][2]["spring"] = {{"dragForce", 0.9}};
  json["fills"][0]["spring"] = {{"stiffness", 2.0}};
  const Project overrides = parseProject(json.dump(), kSource, "");
  EXPECT_EQ(overrides.tufts[2].spring,
            (SpringOverrides{std::nullopt, std::nullopt, std::nullopt, 0.9, std::nullopt}));
  EXPECT_EQ(overrides.fills[0].spring,
            (SpringOverrides{2.0, std::nullopt, std::nullopt, std::nullopt, std::nullopt}));
  EXPECT_FALSE(overrides.settings.spring.has_value());
}

// ---------------------------------------------------------------------------------------------
// Ranges, in every place the objects may be

TEST(ProjectRig, RigValuesOutOfRange) {
  for (const std::string where : {"settings", "tufts/2", "fills/0"}) {
    const std::string at = pathOf(where) + ".rig";
    EXPECT_EQ(rigError(where, {{"joints", 2}}), message(at + ".joints", "2 is outside 3..64"));
    EXPECT_EQ(rigError(where, {{"joints", 65}}), message(at + ".joints", "65 is outside 3..64"));
    EXPECT_EQ(rigError(where, {{"joints", 3.5}}),
              message(at + ".joints", "expected an integer, got 3.5"));
    EXPECT_EQ(rigError(where, {{"jointSpacing", 0}}),
              message(at + ".jointSpacing", "0 is outside (0, 1e6]"));
    EXPECT_EQ(rigError(where, {{"jointSpacing", -1}}),
              message(at + ".jointSpacing", "-1 is outside (0, 1e6]"));
    EXPECT_EQ(rigError(where, {{"jointSpacing", 1e7}}),
              message(at + ".jointSpacing", "1e7 is outside (0, 1e6]"));
    EXPECT_EQ(rigError(where, {{"joints", 8}, {"jointSpacing", 2.0}}),
              message(at, "give either joints or jointSpacing, not both"));
    EXPECT_EQ(rigError(where, {{"joint", 8}}),
              message(at + ".joint", "unknown key (did you mean \"joints\"?)"));
    EXPECT_EQ(rigError(where, 3), message(at, "expected an object, got 3"));
    // The ends of the ranges are accepted.
    EXPECT_EQ(rigError(where, {{"joints", 3}}), "no error");
    EXPECT_EQ(rigError(where, {{"joints", 64}}), "no error");
    EXPECT_EQ(rigError(where, {{"jointSpacing", 1e6}}), "no error");
    EXPECT_EQ(rigError(where, Json::object()), "no error");
  }
}

TEST(ProjectRig, SpringValuesOutOfRange) {
  for (const std::string where : {"settings", "tufts/2", "fills/0"}) {
    const std::string at = pathOf(where) + ".spring";
    EXPECT_EQ(springError(where, {{"stiffness", -0.1}}),
              message(at + ".stiffness", "-0.1 is outside 0..4"));
    EXPECT_EQ(springError(where, {{"stiffness", 4.1}}),
              message(at + ".stiffness", "4.1 is outside 0..4"));
    EXPECT_EQ(springError(where, {{"gravityPower", 2.1}}),
              message(at + ".gravityPower", "2.1 is outside 0..2"));
    EXPECT_EQ(springError(where, {{"dragForce", 1.1}}),
              message(at + ".dragForce", "1.1 is outside 0..1"));
    EXPECT_EQ(springError(where, {{"hitRadiusScale", 5}}),
              message(at + ".hitRadiusScale", "5 is outside 0..4"));
    EXPECT_EQ(springError(where, {{"gravityDir", {0, 0, -2}}}),
              message(at + ".gravityDir", "must be a unit vector, its length is 2"));
    EXPECT_EQ(springError(where, {{"gravityDir", {0, 0, "x"}}}),
              message(at + ".gravityDir[2]", "expected a finite number"));
    EXPECT_EQ(springError(where, {{"gravityDir", {0, -1}}}),
              message(at + ".gravityDir", "expected [x, y, z], got an array of length 2"));
    EXPECT_EQ(springError(where, {{"drag", 0.5}}),
              message(at + ".drag", "unknown key (expected one of: stiffness, gravityPower, "
                                    "gravityDir, dragForce, hitRadiusScale)"));
    EXPECT_EQ(springError(where, {{"stiffness", "stiff"}}),
              message(at + ".stiffness", "expected a finite number"));
    // The ends of the ranges are accepted.
    EXPECT_EQ(springError(where, {{"stiffness", 0},
                                  {"gravityPower", 2},
                                  {"dragForce", 1},
                                  {"hitRadiusScale", 4},
                                  {"gravityDir", {0, 1, 0}}}),
              "no error");
    EXPECT_EQ(springError(
                  where,
                  {{"stiffness", 4}, {"gravityPower", 0}, {"dragForce", 0}, {"hitRadiusScale", 0}}),
              "no error");
  }
}

// validateProject gives the same words for a project in memory.
TEST(ProjectRig, ValidateProjectGivesTheSameMessages) {
  Project project = validProject();
  project.tufts[2].rig = RigSettings{65, std::nullopt};
  EXPECT_EQ(validateError(project), message("tufts[2].rig.joints", "65 is outside 3..64"));
  project.tufts[2].rig = RigSettings{8, 2.0};
  EXPECT_EQ(validateError(project),
            message("tufts[2].rig", "give either joints or jointSpacing, not both"));
  project.tufts[2].rig.reset();
  project.settings.spring = SpringSettings{};
  project.settings.spring->gravityDir = Vec3(0, 0, -2);
  EXPECT_EQ(validateError(project),
            message("settings.spring.gravityDir", "must be a unit vector, its length is 2"));
  project.settings.spring.reset();
  project.fills[0].spring = SpringOverrides{};
  project.fills[0].spring->dragForce = 1.5;
  EXPECT_EQ(validateError(project), message("fills[0].spring.dragForce", "1.5 is outside 0..1"));
  project.fills[0].spring->dragForce.reset();
  project.fills[0].rig = RigSettings{std::nullopt, 0.0};
  EXPECT_EQ(validateError(project), message("fills[0].rig.jointSpacing", "0 is outside (0, 1e6]"));
}

// The error examples of docs/project-format.md ("Errors") for these keys are the real messages.
TEST(ProjectRig, TheDocumentedMessagesAreTheRealOnes) {
  EXPECT_EQ(rigError("settings", {{"joints", 8}, {"jointSpacing", 2.0}}),
            "x.tuft.json: settings.rig: give either joints or jointSpacing, not both");
  EXPECT_EQ(rigError("tufts/0", {{"joints", 65}}),
            "x.tuft.json: tufts[0].rig.joints: 65 is outside 3..64");
  EXPECT_EQ(springError("settings", {{"gravityDir", {0, 0, 2}}}),
            "x.tuft.json: settings.spring.gravityDir: must be a unit vector, its length is 2");
  EXPECT_EQ(springError("fills/0", {{"dragForce", 1.5}}),
            "x.tuft.json: fills[0].spring.dragForce: 1.5 is outside 0..1");
  const std::string docs = readFile(std::string(TUFT_TEST_DATA_DIR) + "/../docs/project-format.md");
  for (const char* line :
       {"x.tuft.json: settings.rig: give either joints or jointSpacing, not both\n",
        "x.tuft.json: tufts[0].rig.joints: 65 is outside 3..64\n",
        "x.tuft.json: settings.spring.gravityDir: must be a unit vector, its length is 2\n",
        "x.tuft.json: fills[0].spring.dragForce: 1.5 is outside 0..1\n"})
    EXPECT_NE(docs.find(line), std::string::npos) << line;
}

} // namespace
