// The cranium fit's tolerance is relative to the head's size (docs/reliability.md, "Limits"):
// a perfect sphere of any radius, anywhere in the coordinate range a project allows, is a
// sphere; points in a plane are refused at any size.

#include "tuft/error.h"
#include "tuft/head.h"

#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using tuft::HeadMesh;
using tuft::Vec3;
using tuft::test::invalidInputMessage;

TEST(FitCraniumScale, ASphereOfAnyRadiusIsFitted) {
  // Radius 1e6 (a head in micrometres) and 1e-7 were refused as planar: one tolerance for the
  // centre's columns (lengths squared) and the constant's (no unit).
  for (const double radius : {1e-7, 1e-3, 9.5, 1e3, 1e6, 1e8}) {
    const Vec3 c(0.25 * radius, -0.5 * radius, 2.0 * radius);
    const Vec3 fitted = tuft::fitCraniumCenter(tuft::test::icosphere(3, radius, c));
    EXPECT_LT(glm::length(fitted - c), 1e-9 * radius) << "radius " << radius;
  }
}

TEST(FitCraniumScale, ASphereFarFromTheOriginIsFitted) {
  // 1e8 away, inside the -1e9..1e9 of a project's coordinates, in double precision.
  const Vec3 c(1e8, -3e8, 5e8);
  const Vec3 fitted = tuft::fitCraniumCenter(tuft::test::icosphere(3, 10.0, c));
  EXPECT_LT(glm::length(fitted - c), 1e-5);
}

TEST(FitCraniumScale, PointsInAPlaneAreRefusedAtAnySize) {
  for (const double scale : {1e-7, 1.0, 1e6}) {
    HeadMesh flat;
    flat.name = "plane";
    for (int i = 0; i < 10; ++i) flat.vertices.push_back(scale * Vec3(i, i % 3, i < 5 ? 0.0 : 1.0));
    EXPECT_EQ(invalidInputMessage([&] { tuft::fitCraniumCenter(flat); }),
              "plane: cannot fit the cranium: the upper vertices lie in a plane")
        << "scale " << scale;
  }
}
