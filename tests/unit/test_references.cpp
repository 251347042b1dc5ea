// Reference images (tuft/references.h, docs/project-format.md "references"): the key written
// only when there are images, read back exactly, every bad value refused with its path, the
// list kept one per view in view order, and the paths made absolute, relative and relocated
// like head paths (but allowed outside the project's folder).
#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/project.h"
#include "tuft/references.h"

#include "projects.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace tuft;
using namespace tuft::test;

ReferenceImage image(const std::string& view, const std::string& file) {
  ReferenceImage reference;
  reference.view = view;
  reference.image = file;
  return reference;
}

// validProject() as JSON with `references` as its references key.
Json withReferences(const Json& references) {
  Json json = Json::parse(serializeProject(validProject()));
  json["references"] = references;
  return json;
}

TEST(References, AbsentKeyLeavesTheFileAsBefore) {
  const Project project = validProject();
  const std::string text = serializeProject(project);
  EXPECT_EQ(text.find("references"), std::string::npos);
  EXPECT_TRUE(parseProject(text, "x").references.empty());
  // A paper sample is written back byte for byte.
  std::ifstream in(std::string(TUFT_TEST_DATA_DIR) + "/samples/fig9.tuft.json");
  std::stringstream sample;
  sample << in.rdbuf();
  ASSERT_FALSE(sample.str().empty());
  EXPECT_EQ(serializeProject(parseProject(sample.str(), "fig9")), sample.str());
}

TEST(References, WrittenExactlyAndReadBack) {
  Project project = validProject();
  ReferenceImage front = image("front", "refs/front.png");
  ReferenceImage left = image("left", "../sheet side.jpg");
  left.opacity = 0.25;
  left.height = 3.5;
  left.offset = {0.5, -1.25};
  project.references = {front, left};
  const std::string text = serializeProject(project);
  const Json json = Json::parse(text);
  EXPECT_EQ(json["references"].dump(),
            R"([{"view":"front","image":"refs/front.png","opacity":0.5},)"
            R"({"view":"left","image":"../sheet side.jpg","opacity":0.25,"height":3.5,)"
            R"("offset":[0.5,-1.25]}])");
  // Last key of the file.
  EXPECT_EQ(std::prev(json.end()).key(), "references");
  const Project back = parseProject(text, "x");
  EXPECT_TRUE(back == project);
  ASSERT_EQ(back.references.size(), 2u);
  EXPECT_EQ(back.references[1].offset[1], -1.25);
  EXPECT_EQ(*back.references[1].height, 3.5);
  // Projects that differ only in a reference differ.
  Project other = project;
  other.references[0].opacity = 0.75;
  EXPECT_FALSE(other == project);
}

TEST(References, DefaultsOfAMinimalEntry) {
  const Project project = parseProject(
      withReferences(Json::parse(R"([{"view":"back","image":"b.jpeg"}])")).dump(), "x");
  ASSERT_EQ(project.references.size(), 1u);
  EXPECT_EQ(project.references[0].view, "back");
  EXPECT_EQ(project.references[0].image, "b.jpeg");
  EXPECT_EQ(project.references[0].opacity, 0.5);
  EXPECT_FALSE(project.references[0].height.has_value());
  EXPECT_EQ(project.references[0].offset, (std::array<double, 2>{0, 0}));
}

TEST(References, BadValuesAreRefusedByPath) {
  const auto error = [](const char* references) {
    return parseError(withReferences(Json::parse(references)));
  };
  EXPECT_EQ(error(R"({"view":"front"})"),
            message("references", "expected an array, got an object"));
  EXPECT_EQ(error(R"([3])"), message("references[0]", "expected an object, got 3"));
  EXPECT_EQ(error(R"([{"image":"a.png"}])"),
            message("references[0].view", "required key is missing"));
  EXPECT_EQ(error(R"([{"view":"front"}])"),
            message("references[0].image", "required key is missing"));
  EXPECT_EQ(error(R"([{"view":"side","image":"a.png"}])"),
            message("references[0].view",
                    "\"side\" is not a view (expected one of: front, back, left, right, top)"));
  EXPECT_EQ(error(R"([{"view":"three-quarter","image":"a.png"}])"),
            message("references[0].view", "\"three-quarter\" is not a view (expected one of: "
                                          "front, back, left, right, top)"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png"},{"view":"front","image":"b.png"}])"),
            message("references[1].view",
                    "a second image for \"front\" (references[0] has one; one image per view)"));
  EXPECT_EQ(error(R"([{"view":"front","image":""}])"),
            message("references[0].image", "is empty (give the image file)"));
  EXPECT_EQ(error(R"([{"view":"front","image":7}])"),
            message("references[0].image", "expected a string, got 7"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","opacity":1.5}])"),
            message("references[0].opacity", "1.5 is outside 0..1"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","opacity":-0.1}])"),
            message("references[0].opacity", "-0.1 is outside 0..1"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","height":0}])"),
            message("references[0].height", "0 is outside (0, 1e9]"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","offset":[1]}])"),
            message("references[0].offset", "expected [right, up], got an array of length 1"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","offset":[1,2e9]}])"),
            message("references[0].offset[1]", "2e9 is outside -1e9..1e9"));
  EXPECT_EQ(error(R"([{"view":"front","image":"a.png","opacty":1}])"),
            message("references[0].opacty", "unknown key (did you mean \"opacity\"?)"));
  // The same rules on an in-memory project.
  Project project = validProject();
  project.references = {image("front", "a.png"), image("front", "b.png")};
  EXPECT_EQ(validateError(project),
            message("references[1].view",
                    "a second image for \"front\" (references[0] has one; one image per view)"));
  project.references = {image("top", "a.png")};
  project.references[0].opacity = 2;
  EXPECT_EQ(validateError(project), message("references[0].opacity", "2 is outside 0..1"));
  project.references[0].opacity = 1;
  EXPECT_EQ(validateError(project), "no error");
}

TEST(References, OnePerViewInViewOrder) {
  Project project = validProject();
  project = setReferenceImage(project, image("back", "b.png"));
  project = setReferenceImage(project, image("top", "t.png"));
  project = setReferenceImage(project, image("front", "f.png"));
  ASSERT_EQ(project.references.size(), 3u);
  EXPECT_EQ(project.references[0].view, "front");
  EXPECT_EQ(project.references[1].view, "back");
  EXPECT_EQ(project.references[2].view, "top");
  ReferenceImage replaced = image("back", "b2.png");
  replaced.opacity = 1;
  project = setReferenceImage(project, replaced);
  ASSERT_EQ(project.references.size(), 3u);
  EXPECT_EQ(project.references[1], replaced);
  EXPECT_EQ(findReferenceImage(project, "back")->image, "b2.png");
  EXPECT_EQ(findReferenceImage(project, "left"), nullptr);
  project = removeReferenceImage(project, "front");
  ASSERT_EQ(project.references.size(), 2u);
  EXPECT_EQ(project.references[0].view, "back");
  EXPECT_TRUE(removeReferenceImage(project, "left") == project);
  EXPECT_THROW(setReferenceImage(project, image("side", "s.png")), InvalidInput);
  EXPECT_THROW(setReferenceImage(project, image("left", "")), InvalidInput);
}

TEST(References, PathsFollowTheProjectLikeHeadPaths) {
  Project project = validProject();
  project.references = {image("front", "refs/f.png"), image("back", "../b.png")};
  const Project absolute = withAbsoluteHeadPath(project, "/a/b");
  EXPECT_EQ(absolute.references[0].image, "/a/b/refs/f.png");
  EXPECT_EQ(absolute.references[1].image, "/a/b.png");
  EXPECT_TRUE(withAbsoluteHeadPath(absolute, "/x") == absolute);
  EXPECT_EQ(withHeadPathRelativeTo(absolute, "/a/c").references[0].image, "../b/refs/f.png");
  EXPECT_EQ(withHeadPathRelativeTo(absolute, "/a/c").references[1].image, "../b.png");
  // Save As: relative to the new folder, "../" allowed (a head file outside is refused).
  const Project moved = relocateProject(project, "/a/b", "/a/b/c/d/y.tuft.json");
  EXPECT_EQ(moved.references[0].image, "../../refs/f.png");
  EXPECT_EQ(moved.references[1].image, "../../../b.png");
  EXPECT_EQ(relocateProject(absolute, "", "/a/x.tuft.json").references[0].image, "b/refs/f.png");
  EXPECT_EQ(relocateProject(absolute, "", "/a/x.tuft.json").references[1].image, "b.png");
  // The head path is still handled as before.
  Project onFile = project;
  onFile.head.builtin.clear();
  onFile.head.path = "heads/h.obj";
  const Project relocated = relocateProject(onFile, "/a/b", "/a/x.tuft.json");
  EXPECT_EQ(relocated.head.path, "b/heads/h.obj");
  EXPECT_EQ(relocated.references[0].image, "b/refs/f.png");
}

} // namespace
