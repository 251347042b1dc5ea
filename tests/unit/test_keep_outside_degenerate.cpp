// Keeping strokes outside the head (tuft/keep_outside.h) where the push along the normal is
// degenerate: two control points inside the sphere head of tests/support/fills.h that lie on
// one line along a face's normal are pushed out to (nearly) the same place. The chord between
// them must not shrink to (almost) nothing: exactly on the line, the stroke was refused
// (makeStroke: a point coincides with the previous one); beside it, it kept a chord of the
// distance apart (1e-11 and up), a degenerate segment for the curve and the sweep.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/keep_outside.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"

#include "../support/fills.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace tuft {
namespace {

bool finite(const Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The root on top of the head, then two points deep inside it on the normal line through the
// centre of the face at the front (-y) of the head, the second `apart` from that line across
// the face (both past the margin's ramp).
std::vector<Vec3> intoTheSide(double apart) {
  const HeadSurface& head = test::sphereHead();
  const HeadMesh& mesh = head.mesh();
  Vec3 centre(0.0), normal(0.0), across(0.0);
  for (const auto& t : mesh.triangles) {
    const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    if (c.y < centre.y) {
      centre = c;
      normal = glm::normalize(glm::cross(mesh.vertices[t[1]] - mesh.vertices[t[0]],
                                         mesh.vertices[t[2]] - mesh.vertices[t[0]]));
      across = glm::normalize(mesh.vertices[t[1]] - mesh.vertices[t[0]]);
    }
  }
  const Vec3 root = head.scalpPoint({0, 0, 1})->point;
  return {root, centre - 3.0 * normal, centre - 4.0 * normal + apart * across};
}

void expectSweptFinite(const std::vector<Vec3>& drawn, double apart) {
  SCOPED_TRACE(apart);
  const HeadSurface& head = test::sphereHead();
  std::vector<Vec3> kept;
  ASSERT_NO_THROW(kept = keepOutside(drawn, head, 1.0, {0.2}));
  ASSERT_GE(kept.size(), 2u);
  for (const Vec3& p : kept) EXPECT_TRUE(finite(p));
  for (std::size_t i = 1; i < kept.size(); ++i)
    EXPECT_GT(glm::length(kept[i] - kept[i - 1]), 1e-6) << i;
  EXPECT_EQ(kept.front(), drawn.front());
  Tuft tuft;
  tuft.points = kept;
  HairMesh mesh;
  ASSERT_NO_THROW(
      sweepTuft(tuftGeometry(tuft, ProjectSettings{}), head.center(), 1.0, SweepOptions{}, mesh));
  ASSERT_GT(mesh.vertexCount(), 0u);
  for (const glm::vec3& p : mesh.positions)
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(KeepOutsideDegenerate, PointsPushedOntoOneAnotherKeepAChord) {
  // On the face's normal line (both pushed to the same point), and a hair beside it.
  for (double apart : {0.0, 1e-11, 1e-9, 1e-7}) expectSweptFinite(intoTheSide(apart), apart);
}

} // namespace
} // namespace tuft
