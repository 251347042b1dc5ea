// Valid inputs that failed badly (docs/reliability.md, "Limits"): a stroke that turns straight
// back has no Catmull-Rom direction at that point and is swept as a cusp; settings outside what
// the sweep can do are refused at load with their key.

#include "tuft/error.h"
#include "tuft/project.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"

#include "projects.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace tuft;
using tuft::test::Json;
using tuft::test::message;
using tuft::test::parseError;
using tuft::test::validateError;
using tuft::test::validJson;
using tuft::test::validProject;

namespace {

// Whether every position and normal of the mesh is finite.
bool allFinite(const HairMesh& mesh) {
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  for (const auto& n : mesh.normals)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
  return true;
}

HairMesh swept(const std::vector<Vec3>& points, const Vec3& h) {
  TuftGeometry t;
  t.id = 1;
  t.controlPoints = points;
  t.maxDiameter = 0.5;
  HairMesh mesh;
  sweepTuft(t, h, 1.0, SweepOptions{}, mesh);
  return mesh;
}

} // namespace

TEST(DegenerateStroke, ATuftDoublingBackOnItselfIsSweptAsACusp) {
  // S_3 = S_1: at S_2 the stroke turns straight back; its Catmull-Rom tangent is exactly 0
  // and the mesh was NaN from there on.
  const Vec3 a(4.0958, 7.0941, 5.7358), b(5.1683, 8.9518, 3.7622);
  const Stroke stroke = makeStroke({a, b, a}, Vec3(0.0), 1.0);
  for (const auto& segment : stroke.segments)
    for (const Vec3& p : segment) EXPECT_TRUE(std::isfinite(glm::length(p)));
  const HairMesh mesh = swept({a, b, a}, Vec3(0.0));
  EXPECT_GT(mesh.triangleCount(), 0u);
  EXPECT_TRUE(allFinite(mesh));
}

TEST(DegenerateStroke, ASecondPointAtHIsSweptAsACusp) {
  // S_2 = H: P_0 lies on the segment from S_1 to H, so the tangent at S_1 is exactly 0.
  const Vec3 h(0.0), a(4.0958, 7.0941, 5.7358), c(5.75, 9.9593, 0.0);
  const HairMesh mesh = swept({a, h, c}, h);
  EXPECT_GT(mesh.triangleCount(), 0u);
  EXPECT_TRUE(allFinite(mesh));
  // Any second point on the ray from S_1 towards H does the same.
  EXPECT_TRUE(allFinite(swept({a, 0.5 * a, c}, h)));
}

TEST(DegenerateStroke, SettingsBeyondWhatTheSweepCanDoAreRefusedWithTheirKey) {
  Json json = validJson();
  json["settings"]["diameterScale"] = 1e100; // D = 5e101: the mesh beyond float range
  EXPECT_EQ(parseError(json), message("settings.diameterScale", "1e100 is outside (0, 1e6]"));
  json = validJson();
  json["settings"]["f"] = 1e-300; // P_0 = S_1
  EXPECT_EQ(parseError(json), message("settings.f", "1e-300 is outside 1e-6..1e9"));
  json = validJson();
  json["settings"]["f"] = 1e300; // |P_0 - S_1| squared overflows
  EXPECT_EQ(parseError(json), message("settings.f", "1e300 is outside 1e-6..1e9"));
  // The ends themselves are inside.
  json = validJson();
  json["settings"]["f"] = 1e-6;
  json["settings"]["diameterScale"] = 1e6;
  EXPECT_EQ(parseError(json), "no error");
  Project project = validProject();
  project.settings.f = 2e9;
  EXPECT_EQ(validateError(project), message("settings.f", "2e9 is outside 1e-6..1e9"));
}
