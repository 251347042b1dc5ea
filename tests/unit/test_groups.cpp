// Groups of tufts (tuft/groups.h): the edits, the edits of edits.h that keep groups consistent,
// and the "groups" key of the project file (docs/project-format.md) with every message.
#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/groups.h"
#include "tuft/presets.h"
#include "tuft/symmetry.h"

#include "mannequin.h"
#include "messages.h"
#include "projects.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

using Ids = std::vector<std::int32_t>;

TuftGroup group(std::int32_t id, const std::string& name, const Ids& tufts, bool hidden = false,
                bool locked = false) {
  TuftGroup g;
  g.id = id;
  g.name = name;
  g.tufts = tufts;
  g.hidden = hidden;
  g.locked = locked;
  return g;
}

// validProject() (tufts 1..4, a fill from 1 to 2) with tufts 1 and 2 in group 1 "Fringe"
// (hidden) and 3 in group 4 "Back" (locked).
Project grouped() {
  Project project = validProject();
  project.groups = {group(1, "Fringe", {1, 2}, true), group(4, "Back", {3}, false, true)};
  return project;
}

// A tuft rooted on the mannequin's scalp in the direction `direction` from H.
Tuft scalpTuft(std::int32_t id, const Vec3& direction) {
  const Vec3 root = mannequinSurface().scalpPoint(direction)->point;
  Tuft tuft;
  tuft.id = id;
  tuft.name = "tuft " + std::to_string(id);
  tuft.points = {root, root + 1.5 * direction, root + 2.5 * direction + Vec3(0, 0, -1)};
  return tuft;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The edits of groups.h

TEST(Groups, GroupOfHiddenLocked) {
  const Project project = grouped();
  ASSERT_NE(groupOf(project, 2), nullptr);
  EXPECT_EQ(groupOf(project, 2)->id, 1);
  EXPECT_EQ(groupOf(project, 3)->id, 4);
  EXPECT_EQ(groupOf(project, 4), nullptr);
  EXPECT_EQ(groupOf(project, 99), nullptr);
  EXPECT_TRUE(isTuftHidden(project, 1));
  EXPECT_FALSE(isTuftLocked(project, 1));
  EXPECT_FALSE(isTuftHidden(project, 3));
  EXPECT_TRUE(isTuftLocked(project, 3));
  EXPECT_FALSE(isTuftHidden(project, 4));
  EXPECT_FALSE(isTuftLocked(project, 4));
}

TEST(Groups, CreateGroupTakesTuftsOutOfTheirGroups) {
  const Project project = grouped();
  const EditResult result = createGroup(project, "", {4, 2, 4, 3});
  EXPECT_EQ(result.id, 5); // one past the largest group id
  Project expected = project;
  expected.groups[0].tufts = {1};
  expected.groups[1].tufts = {}; // left empty, and kept
  expected.groups.push_back(group(5, "Group 5", {4, 2, 3}));
  EXPECT_EQ(result.project, expected);
  EXPECT_EQ(project, grouped()); // the input untouched

  const EditResult named = createGroup(validProject(), "Crown", {3});
  EXPECT_EQ(named.id, 1);
  EXPECT_EQ(named.project.groups, std::vector<TuftGroup>{group(1, "Crown", {3})});

  EXPECT_EQ(invalidInputMessage([&] { createGroup(project, "x", {}); }),
            "a new group needs at least one tuft");
  EXPECT_EQ(invalidInputMessage([&] {
              createGroup(project, "x", {1, 9});
            }),
            "tuft 9 does not exist");
}

TEST(Groups, UngroupRenameHideLock) {
  const Project project = grouped();
  Project expected = project;
  expected.groups.erase(expected.groups.begin());
  EXPECT_EQ(ungroup(project, 1), expected);
  EXPECT_EQ(groupOf(ungroup(project, 1), 1), nullptr);
  EXPECT_EQ(project.findTuft(1) != nullptr, true);

  expected = project;
  expected.groups[1].name = "Nape";
  EXPECT_EQ(renameGroup(project, 4, "Nape"), expected);
  expected.groups[1].name = "Group 4";
  EXPECT_EQ(renameGroup(project, 4, ""), expected);

  expected = project;
  expected.groups[0].hidden = false;
  expected.groups[1].hidden = true;
  EXPECT_EQ(setGroupHidden(setGroupHidden(project, 1, false), 4, true), expected);
  expected = project;
  expected.groups[0].locked = true;
  expected.groups[1].locked = false;
  EXPECT_EQ(setGroupLocked(setGroupLocked(project, 1, true), 4, false), expected);

  for (const std::string& message : {invalidInputMessage([&] { ungroup(project, 2); }),
                                     invalidInputMessage([&] { renameGroup(project, 2, "a"); }),
                                     invalidInputMessage([&] { setGroupHidden(project, 2, true); }),
                                     invalidInputMessage([&] { setGroupLocked(project, 2, true); }),
                                     invalidInputMessage([&] { addToGroup(project, 2, {1}); })})
    EXPECT_EQ(message, "group 2 does not exist");
}

TEST(Groups, AddToGroupAndRemoveFromGroups) {
  const Project project = grouped();
  Project expected = project;
  expected.groups[0].tufts = {1, 2, 4, 3}; // 2 stays where it was; 3 leaves "Back"
  expected.groups[1].tufts = {};
  EXPECT_EQ(addToGroup(project, 1, {4, 2, 3, 4}), expected);
  EXPECT_EQ(addToGroup(project, 1, {}), project);
  EXPECT_EQ(invalidInputMessage([&] { addToGroup(project, 1, {4, 8}); }), "tuft 8 does not exist");

  expected = project;
  expected.groups[0].tufts = {2};
  expected.groups[1].tufts = {};
  EXPECT_EQ(removeFromGroups(project, {1, 3, 4}), expected);
  EXPECT_EQ(invalidInputMessage([&] { removeFromGroups(project, {0}); }), "tuft 0 does not exist");
}

// ---------------------------------------------------------------------------------------------
// The edits of edits.h and presets.h

TEST(Groups, DeleteTuftLeavesItsGroup) {
  const Project project = grouped();
  const EditResult result = deleteTuft(project, 1);
  EXPECT_EQ(result.project.groups[0].tufts, Ids{2});
  const Project second = deleteTuft(result.project, 2).project;
  EXPECT_EQ(second.groups[0], group(1, "Fringe", {}, true)); // empty, and kept
  EXPECT_EQ(second.groups[1], project.groups[1]);
  EXPECT_EQ(validateError(second), "no error");
}

TEST(Groups, CopiesJoinTheSourcesGroup) {
  Project project;
  project.tufts = {scalpTuft(1, Vec3(0.5, -0.5, 0.7)), scalpTuft(2, Vec3(-0.2, 0.8, 0.5)),
                   scalpTuft(3, Vec3(0.1, -0.9, 0.3))};
  project.groups = {group(1, "a", {1, 3}), group(2, "b", {})};
  const HeadSurface& head = mannequinSurface();
  const EditResult copy = duplicateTuft(project, 1, head);
  EXPECT_EQ(copy.id, 4);
  EXPECT_EQ(copy.project.groups[0].tufts, (Ids{1, 3, 4}));
  EXPECT_EQ(copy.project.groups[1].tufts, Ids{});
  const EditResult mirrored = mirrorTuft(copy.project, 3, head);
  EXPECT_EQ(mirrored.id, 5);
  EXPECT_EQ(mirrored.project.groups[0].tufts, (Ids{1, 3, 4, 5}));
  // A tuft in no group: its copy is in none either.
  const EditResult loose = duplicateTuft(project, 2, head);
  EXPECT_EQ(loose.project.groups, project.groups);
  EXPECT_EQ(groupOf(mirrorTuft(project, 2, head).project, 4), nullptr);
  EXPECT_EQ(validateError(mirrored.project), "no error");
}

TEST(Groups, TwinsFollowTheRules) {
  // Symmetry's edits (symmetry.h) are made of mirrorTuft and deleteTuft: a twin joins its
  // source's group; deleting a tuft with its twin takes both out.
  Project project;
  project.tufts = {scalpTuft(1, Vec3(0.5, -0.5, 0.7)), scalpTuft(2, Vec3(-0.2, 0.8, 0.5))};
  project.groups = {group(3, "right", {1}), group(4, "back", {2})};
  const HeadSurface& head = mannequinSurface();
  const EditResult twin = addTwin(project, 1, head);
  EXPECT_EQ(twin.id, 3);
  EXPECT_EQ(twin.project.groups[0].tufts, (Ids{1, 3}));
  EXPECT_EQ(twin.project.groups[1].tufts, Ids{2});
  const EditResult gone = deleteWithTwin(twin.project, 3);
  EXPECT_EQ(gone.project.groups,
            (std::vector<TuftGroup>{group(3, "right", {}), project.groups[1]}));
}

TEST(Groups, BakingAndPresetsAddNoGroup) {
  Project project;
  project.tufts = {scalpTuft(1, Vec3(0.5, -0.5, 0.7)), scalpTuft(2, Vec3(-0.5, -0.5, 0.7))};
  Fill fill;
  fill.id = 1;
  fill.start = 1;
  fill.end = 2;
  project.fills = {fill};
  project.groups = {group(1, "sides", {1, 2}, true, true)};
  const HeadSurface& head = mannequinSurface();
  const Project baked = bakeFill(project, 1, head);
  EXPECT_GT(baked.tufts.size(), 2u);
  EXPECT_EQ(baked.groups, project.groups);
  EXPECT_EQ(bakeAllFills(project, head).groups, project.groups);
  EXPECT_EQ(validateError(baked), "no error");

  const Preset preset = makePreset(project, {1, 2}, head, "p");
  const PresetInsertion inserted = insertPreset(project, preset, head);
  EXPECT_EQ(inserted.tufts, (Ids{3, 4}));
  EXPECT_EQ(inserted.project.groups, project.groups);
  EXPECT_EQ(serializePreset(preset).find("groups"), std::string::npos);
  EXPECT_EQ(validateError(inserted.project), "no error");

  EXPECT_EQ(withAbsoluteHeadPath(project, "/a").groups, project.groups);
  EXPECT_EQ(withHeadPathRelativeTo(project, "/a").groups, project.groups);
  EXPECT_EQ(relocateProject(project, "/a", "/b/c.tuft.json").groups, project.groups);
}

// ---------------------------------------------------------------------------------------------
// The file

TEST(GroupsFile, RoundTrip) {
  const Project project = grouped();
  const std::string text = serializeProject(project);
  EXPECT_EQ(parseProject(text, "x"), project);
  const std::string tail = text.substr(text.find("  \"groups\""));
  EXPECT_EQ(tail, "  \"groups\": [\n"
                  "    {\n"
                  "      \"id\": 1,\n"
                  "      \"name\": \"Fringe\",\n"
                  "      \"tufts\": [1, 2],\n"
                  "      \"hidden\": true\n"
                  "    },\n"
                  "    {\n"
                  "      \"id\": 4,\n"
                  "      \"name\": \"Back\",\n"
                  "      \"tufts\": [3],\n"
                  "      \"locked\": true\n"
                  "    }\n"
                  "  ]\n"
                  "}\n");
  // An empty group, and the keys that are left out (name, hidden, locked) read as their
  // defaults.
  Json json = validJson();
  json["groups"] = Json::array({Json{{"id", 2}, {"tufts", Json::array()}}});
  const Project read = parseProject(json.dump(), "x");
  EXPECT_EQ(read.groups, std::vector<TuftGroup>{group(2, "", {})});
  EXPECT_EQ(parseProject(serializeProject(read), "x"), read);
  json["groups"] = Json::array();
  EXPECT_TRUE(parseProject(json.dump(), "x").groups.empty());
}

TEST(GroupsFile, NoGroupsNoKey) {
  // A project without groups is written as before: the samples byte for byte, also after a
  // group was made and taken away again.
  std::size_t samples = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TUFT_TEST_DATA_DIR) / "samples")) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 10 || name.substr(name.size() - 10) != ".tuft.json") continue;
    ++samples;
    const std::string bytes = readFile(entry.path());
    const Project project = loadProject(entry.path().string());
    ASSERT_FALSE(project.tufts.empty()) << name;
    EXPECT_EQ(serializeProject(project), bytes) << name;
    const EditResult made = createGroup(project, "", {project.tufts.front().id});
    const std::string withGroup = serializeProject(made.project);
    EXPECT_EQ(withGroup, bytes.substr(0, bytes.size() - 3) + ",\n  \"groups\": [\n    {\n" +
                             "      \"id\": 1,\n      \"name\": \"Group 1\",\n      \"tufts\": [" +
                             std::to_string(project.tufts.front().id) + "]\n    }\n  ]\n}\n")
        << name;
    EXPECT_EQ(serializeProject(ungroup(made.project, made.id)), bytes) << name;
  }
  EXPECT_GE(samples, 10u);
}

TEST(GroupsFile, Messages) {
  // Each message from the file and, for the rules, from validateProject alike.
  const auto both = [](const std::vector<TuftGroup>& groups, const std::string& expected) {
    Project project = validProject();
    project.groups = groups;
    EXPECT_EQ(validateError(project), expected);
    EXPECT_EQ(parseError(serializeProject(project)), expected);
  };
  both({group(0, "a", {1})}, message("groups[0].id", "0 is outside 1..2147483647"));
  both({group(2, "a", {1}), group(2, "b", {3})},
       message("groups[1].id", "duplicate id 2 (also groups[0])"));
  both({group(1, "a", {1, 9})}, message("groups[0].tufts[1]", "no tuft with id 9"));
  both({group(1, "a", {-3})}, message("groups[0].tufts[0]", "-3 is outside 1..2147483647"));
  both({group(1, "a", {2, 3}), group(5, "b", {4, 3})},
       message("groups[1].tufts[1]", "tuft 3 is in group 5 and in group 1 (groups[0].tufts[1]); "
                                     "a tuft is in one group at most"));
  both(
      {group(1, "a", {3, 2, 3})},
      message("groups[0].tufts[2]", "tuft 3 is listed twice in group 1 (also groups[0].tufts[0])"));
  Project badName = validProject();
  badName.groups = {group(1, "bad \xff", {})}; // the writer replaces it: validateProject's
  EXPECT_EQ(validateError(badName), message("groups[0].name", "not valid UTF-8"));
  both({group(1, "", {}), group(2, "", {})}, "no error");

  // What only the file can get wrong.
  const auto parsed = [](const Json& groups) {
    Json json = validJson();
    json["groups"] = groups;
    return parseError(json);
  };
  EXPECT_EQ(parsed(Json::object()), message("groups", "expected an array, got an object"));
  EXPECT_EQ(parsed(Json::array({3})), message("groups[0]", "expected an object, got 3"));
  EXPECT_EQ(parsed(Json::array({Json{{"tufts", Json::array()}}})),
            message("groups[0].id", "required key is missing"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}}})),
            message("groups[0].tufts", "required key is missing"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", 2}}})),
            message("groups[0].tufts", "expected an array, got 2"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", Json::array({"a"})}}})),
            message("groups[0].tufts[0]", "expected an integer, got \"a\""));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1.5}, {"tufts", Json::array()}}})),
            message("groups[0].id", "expected an integer, got 1.5"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"name", 7}, {"tufts", Json::array()}}})),
            message("groups[0].name", "expected a string, got 7"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", Json::array()}, {"hidden", 1}}})),
            message("groups[0].hidden", "expected true or false, got 1"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", Json::array()}, {"locked", "yes"}}})),
            message("groups[0].locked", "expected true or false, got \"yes\""));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", Json::array()}, {"hiden", true}}})),
            message("groups[0].hiden", "unknown key (did you mean \"hidden\"?)"));
  EXPECT_EQ(parsed(Json::array({Json{{"id", 1}, {"tufts", Json::array()}, {"colour", 1}}})),
            message("groups[0].colour",
                    "unknown key (expected one of: id, name, tufts, hidden, locked)"));
  // false is the default, and may be written.
  Json json = validJson();
  json["groups"] = Json::array(
      {Json{{"id", 1}, {"tufts", Json::array({1})}, {"hidden", false}, {"locked", false}}});
  EXPECT_EQ(parseProject(json.dump(), "x").groups, std::vector<TuftGroup>{group(1, "", {1})});
  // The top-level key is known (a typo of it is suggested).
  json = validJson();
  json["group"] = Json::array();
  EXPECT_EQ(parseError(json), message("group", "unknown key (did you mean \"groups\"?)"));
}

// The error example of docs/project-format.md ("Errors") for groups is the real message.
TEST(GroupsFile, TheDocumentedMessageIsTheRealOne) {
  const std::string line = "x.tuft.json: groups[1].tufts[0]: tuft 3 is in group 2 and in group 1 "
                           "(groups[0].tufts[1]); a tuft is in one group at most";
  Project project = validProject();
  project.groups = {group(1, "Fringe", {4, 3}), group(2, "Back", {3})};
  EXPECT_EQ(parseError(serializeProject(project)), line);
  const std::string docs =
      readFile(fs::path(TUFT_TEST_DATA_DIR) / ".." / "docs" / "project-format.md");
  EXPECT_NE(docs.find(line + "\n"), std::string::npos);
}

TEST(Groups, LabelIsTheNameOrGroupAndItsId) {
  tuft::TuftGroup group;
  group.id = 3;
  EXPECT_EQ(tuft::groupLabel(group), "Group 3");
  group.name = "Fringe";
  EXPECT_EQ(tuft::groupLabel(group), "Fringe");
}

TEST(Groups, HiddenTuftsAreTheHiddenGroupsAndFillsBetweenThem) {
  // The user tufts 1..4, then two tufts generated by fill 1 (from 1 to 2).
  Project project = grouped();
  Hairstyle hairstyle;
  for (const Tuft& t : project.tufts) hairstyle.tufts.push_back(t);
  hairstyle.userTufts = hairstyle.tufts.size();
  for (std::int32_t id : {5, 6}) {
    Tuft made;
    made.id = id;
    made.fill = 1;
    hairstyle.tufts.push_back(made);
  }
  ASSERT_EQ(project.fills[0].start, 1);
  ASSERT_EQ(project.fills[0].end, 2);
  EXPECT_EQ(hiddenTufts(project, hairstyle), (Ids{1, 2, 5, 6}));
  // Only one end hidden: the fill's tufts are shown.
  project.groups[0].tufts = {1};
  EXPECT_EQ(hiddenTufts(project, hairstyle), (Ids{1}));
  // No hidden group: nothing.
  project.groups[0].hidden = false;
  EXPECT_EQ(hiddenTufts(project, hairstyle), Ids{});
}
