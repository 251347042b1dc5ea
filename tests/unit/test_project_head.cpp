// The project file (docs/project-format.md, docs/styles.md): the keys of a tuft's style, and the
// head: builtin or a path inside the project's folder, its orientation, transform and centre.
#include "tuft/error.h"
#include "tuft/project.h"

#include "files.h"
#include "projects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace tuft;
using namespace tuft::test;
namespace fs = std::filesystem;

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

} // namespace
