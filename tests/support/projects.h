#pragma once
//! \file projects.h
//! Projects for the tests of the project file (tuft/project.h, docs/project-format.md): a valid
//! base that the bad-input cases change one thing of, a project with every field away from its
//! default, and the message that parsing or validating gives.

#include "tuft/error.h"
#include "tuft/project.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <string>

namespace tuft::test {

//! The project file's JSON, keys kept in the order they are written.
using Json = nlohmann::ordered_json;

//! The file name the messages of parseError() and validateError() start with.
inline const std::string kSource = "x.tuft.json";

//! The message parseProject throws, or "no error".
inline std::string parseError(const std::string& json, const std::string& baseDir = "") {
  try {
    parseProject(json, kSource, baseDir);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

//! parseError of the JSON as text.
inline std::string parseError(const Json& json, const std::string& baseDir = "") {
  return parseError(json.dump(), baseDir);
}

//! The message validateProject throws, or "no error".
inline std::string validateError(const Project& project, const std::string& source = kSource) {
  try {
    validateProject(project, source);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

//! A tuft of three points at x, below and in front of H, named "tuft <id>".
inline Tuft makeTuft(std::int32_t id, double x) {
  Tuft tuft;
  tuft.id = id;
  tuft.name = "tuft " + std::to_string(id);
  tuft.points = {{x, -1.0, 1.0}, {x, -1.5, 0.8}, {x, -1.8, 0.2}};
  return tuft;
}

//! Four tufts (ids 1..4) and one fill between tufts 1 and 2, on the builtin head with H at
//! the origin: the base that the bad-input cases change one thing of.
inline Project validProject() {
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

//! validProject() as JSON.
inline Json validJson() {
  return Json::parse(serializeProject(validProject()));
}

//! Every field away from its default, numbers that are hard to print exactly, and names that
//! need escaping.
inline Project richProject() {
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

//! The message parseError() gives for `reason` at `path` in the document.
inline std::string message(const std::string& path, const std::string& reason) {
  return kSource + ": " + path + ": " + reason;
}

} // namespace tuft::test
