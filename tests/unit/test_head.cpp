#include "tuft/error.h"
#include "tuft/head.h"

#include "messages.h"
#include "shapes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

using tuft::Axis;
using tuft::HeadMesh;
using tuft::HeadSurface;
using tuft::InvalidInput;
using tuft::Vec3;

using tuft::test::invalidInputMessage;
using tuft::test::signedVolume6;

namespace {

// Brute-force ray casting over every triangle (plain Moller-Trumbore, no acceleration).
struct BruteHit {
  bool hit = false;
  double t = 0;
};
BruteHit bruteForce(const HeadMesh& mesh, const Vec3& origin, const Vec3& dirIn, bool farthest) {
  const Vec3 dir = glm::normalize(dirIn);
  BruteHit best;
  for (const auto& tri : mesh.triangles) {
    const Vec3 v0 = mesh.vertices[tri[0]];
    const Vec3 e1 = mesh.vertices[tri[1]] - v0;
    const Vec3 e2 = mesh.vertices[tri[2]] - v0;
    const Vec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (det == 0) continue;
    const Vec3 s = origin - v0;
    const double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = glm::dot(e2, q) / det;
    if (t <= 0) continue;
    if (!best.hit || (farthest ? t > best.t : t < best.t)) best = {true, t};
  }
  return best;
}

// The smallest distance from `c` to the plane of any triangle: no point of a convex mesh
// around `c` is closer than this.
double minPlaneDistance(const HeadMesh& mesh, const Vec3& c) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vec3 n = glm::normalize(glm::cross(mesh.vertices[t[1]] - mesh.vertices[t[0]],
                                             mesh.vertices[t[2]] - mesh.vertices[t[0]]));
    d = std::min(d, std::abs(glm::dot(mesh.vertices[t[0]] - c, n)));
  }
  return d;
}

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v;
  do v = Vec3(g(rng), g(rng), g(rng));
  while (glm::length(v) < 1e-6);
  return glm::normalize(v);
}

} // namespace

// --- shapes ---------------------------------------------------------------------------------

TEST(Shapes, IcosphereCountsAndOrientation) {
  for (int s = 0; s <= 3; ++s) {
    const HeadMesh m = tuft::test::icosphere(s, 2.0, Vec3(1, 2, 3));
    const std::size_t f = std::size_t(20) << (2 * s);
    EXPECT_EQ(m.triangles.size(), f);
    EXPECT_EQ(m.vertices.size(), f / 2 + 2);
    for (const Vec3& v : m.vertices) EXPECT_NEAR(glm::length(v - Vec3(1, 2, 3)), 2.0, 1e-14);
    tuft::HeadMesh centred = tuft::test::icosphere(s, 2.0);
    EXPECT_GT(signedVolume6(centred), 0.0);
  }
}

TEST(Shapes, UvSphereAndBoxOrientation) {
  const HeadMesh uv = tuft::test::uvSphere(12, 6, 1.5);
  EXPECT_EQ(uv.triangles.size(), 2u * 12u * 5u);
  EXPECT_EQ(uv.vertices.size(), 12u * 5u + 2u);
  EXPECT_GT(signedVolume6(uv), 0.0);
  const HeadMesh b = tuft::test::box(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  // 6 V = 6 * 2 * 4 * 6 for an outward box.
  EXPECT_NEAR(signedVolume6(b), 6.0 * 48.0, 1e-12);
}

// --- validateHead ---------------------------------------------------------------------------

TEST(ValidateHead, EmptyMeshHasNoTriangles) {
  HeadMesh m;
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "scan.obj"); }),
            "scan.obj: no triangles");
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "scan.obj"); }),
            "scan.obj: no triangles");
}

TEST(ValidateHead, NonFiniteVertexIsNamed) {
  HeadMesh m = tuft::test::icosphere(1);
  m.vertices[17].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "head"); }),
            "head: vertex 17 is not finite");
  m.vertices[17].y = 0;
  m.vertices[5].z = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "head"); }),
            "head: vertex 5 is not finite");
}

TEST(ValidateHead, OutOfRangeIndexIsNamed) {
  HeadMesh m;
  for (int i = 0; i < 50; ++i) m.vertices.push_back(Vec3(i, i * i, 1));
  m.triangles = {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 99}, {5, 50, 6}};
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "a.ply"); }),
            "a.ply: triangle 3 refers to vertex 99 of 50");
  m.triangles[3][2] = 49;
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "a.ply"); }),
            "a.ply: triangle 4 refers to vertex 50 of 50");
}

TEST(ValidateHead, DegenerateTrianglesAreAllowed) {
  HeadMesh m = tuft::test::box();
  m.triangles.push_back({0, 0, 1}); // repeated corner
  m.vertices.push_back(Vec3(0.5, 0.5, 0.5));
  m.vertices.push_back(Vec3(0.0, 0.0, 0.0));
  m.triangles.push_back({8, 9, 7}); // collinear corners: (0.5,0.5,0.5), (0,0,0), (1,1,1)
  EXPECT_NO_THROW(tuft::validateHead(m, "box"));
}

TEST(ValidateHead, OnlyDegenerateTrianglesIsNoSurface) {
  HeadMesh m = tuft::test::box();
  for (auto& t : m.triangles) t[2] = t[1]; // every triangle keeps a repeated corner
  EXPECT_EQ(invalidInputMessage([&] { tuft::validateHead(m, "flat.obj"); }),
            "flat.obj: no triangle with a non-zero area: all 12 are degenerate");
  m.triangles.push_back({0, 1, 2}); // one with an area is enough
  const HeadMesh box = tuft::test::box();
  m.triangles.back() = box.triangles[3];
  EXPECT_NO_THROW(tuft::validateHead(m, "flat.obj"));
}

TEST(HeadBounds, BoxBoundsAreExact) {
  const tuft::Bounds b = tuft::headBounds(tuft::test::box(Vec3(-1, -2, -3), Vec3(4, 5, 6)));
  EXPECT_EQ(b.min, Vec3(-1, -2, -3));
  EXPECT_EQ(b.max, Vec3(4, 5, 6));
  EXPECT_TRUE(tuft::headBounds(HeadMesh{}).empty());
}

// --- axes and orientation -------------------------------------------------------------------

TEST(Axis, ParsesEveryForm) {
  EXPECT_EQ(tuft::parseAxis("+x", "up"), Axis::PosX);
  EXPECT_EQ(tuft::parseAxis("-x", "up"), Axis::NegX);
  EXPECT_EQ(tuft::parseAxis("+y", "up"), Axis::PosY);
  EXPECT_EQ(tuft::parseAxis("-y", "up"), Axis::NegY);
  EXPECT_EQ(tuft::parseAxis("+z", "up"), Axis::PosZ);
  EXPECT_EQ(tuft::parseAxis("-z", "up"), Axis::NegZ);
  EXPECT_EQ(tuft::parseAxis("x", "up"), Axis::PosX);
  EXPECT_EQ(tuft::parseAxis("y", "up"), Axis::PosY);
  EXPECT_EQ(tuft::parseAxis("z", "up"), Axis::PosZ);
  EXPECT_EQ(tuft::parseAxis("-Y", "up"), Axis::NegY);
  for (Axis a : {Axis::PosX, Axis::NegX, Axis::PosY, Axis::NegY, Axis::PosZ, Axis::NegZ})
    EXPECT_EQ(tuft::parseAxis(tuft::axisName(a), "front"), a);
  EXPECT_EQ(tuft::axisName(Axis::NegZ), "-z");
}

TEST(Axis, RejectsOtherText) {
  EXPECT_EQ(invalidInputMessage([] { tuft::parseAxis("w", "head.up"); }),
            "head.up: \"w\" is not an axis (expected one of +x, -x, +y, -y, +z, -z)");
  for (const char* bad : {"", "+", "++x", "xy", "-", "+w", "1"})
    EXPECT_NE(invalidInputMessage([&] { tuft::parseAxis(bad, "head.front"); }).find("head.front"),
              std::string::npos)
        << bad;
}

TEST(OrientHead, YUpFaceTowardsPlusZ) {
  // A typical Y-up export with the face looking along +Z.
  HeadMesh m;
  m.vertices = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {2, 3, 4}};
  m.center = Vec3(1, 2, 3);
  tuft::orientHead(m, Axis::PosY, Axis::PosZ);
  EXPECT_EQ(m.vertices[0], Vec3(0, 0, 1));  // up -> +Z
  EXPECT_EQ(m.vertices[1], Vec3(0, -1, 0)); // front -> -Y
  EXPECT_EQ(m.vertices[2], Vec3(1, 0, 0));  // the right-handed rest
  EXPECT_EQ(m.vertices[3], Vec3(2, -4, 3));
  EXPECT_EQ(m.center, Vec3(1, -3, 2));
}

TEST(OrientHead, ModellingFrameIsIdentity) {
  HeadMesh m = tuft::test::icosphere(1, 1.0, Vec3(0.5, -0.25, 2));
  const HeadMesh before = m;
  tuft::orientHead(m, Axis::PosZ, Axis::NegY);
  EXPECT_EQ(m.vertices, before.vertices);
  EXPECT_EQ(m.center, before.center);
}

TEST(OrientHead, EveryPairIsAProperRotation) {
  const Axis all[] = {Axis::PosX, Axis::NegX, Axis::PosY, Axis::NegY, Axis::PosZ, Axis::NegZ};
  const Vec3 vec[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  int rotations = 0;
  for (int u = 0; u < 6; ++u) {
    for (int f = 0; f < 6; ++f) {
      HeadMesh m;
      m.vertices = {vec[u], vec[f], glm::cross(vec[u], vec[f]), {1, 2, 3}};
      if (u / 2 == f / 2) {
        EXPECT_EQ(invalidInputMessage([&] { tuft::orientHead(m, all[u], all[f]); }),
                  "head orientation: up " + tuft::axisName(all[u]) + " and front " +
                      tuft::axisName(all[f]) + " are parallel");
        continue;
      }
      tuft::orientHead(m, all[u], all[f]);
      EXPECT_EQ(m.vertices[0], Vec3(0, 0, 1));
      EXPECT_EQ(m.vertices[1], Vec3(0, -1, 0));
      // A rotation keeps cross products: map(u x f) = map(u) x map(f) = +Z x -Y = +X.
      EXPECT_EQ(m.vertices[2], Vec3(1, 0, 0));
      EXPECT_DOUBLE_EQ(glm::length(m.vertices[3]), std::sqrt(14.0));
      ++rotations;
    }
  }
  EXPECT_EQ(rotations, 24);
}

// --- fitCraniumCenter -----------------------------------------------------------------------

TEST(FitCraniumCenter, RecoversASphereCentre) {
  const Vec3 c(1.5, -2.25, 30.0);
  const HeadMesh m = tuft::test::icosphere(3, 9.5, c);
  const Vec3 fitted = tuft::fitCraniumCenter(m);
  EXPECT_NEAR(fitted.x, c.x, 1e-9);
  EXPECT_NEAR(fitted.y, c.y, 1e-9);
  EXPECT_NEAR(fitted.z, c.z, 1e-9);
}

TEST(FitCraniumCenter, IgnoresTheLowerHalf) {
  const Vec3 c(0.0, 0.0, 0.0);
  HeadMesh m = tuft::test::icosphere(3, 10.0, c);
  // A "neck" far off the sphere below the middle of the Z extent: (10 - 29) / 2 = -9.5.
  for (int i = 0; i < 40; ++i)
    m.vertices.push_back(Vec3(3.0 * std::cos(i * 0.3), 3.0 * std::sin(i * 0.3), -29.0 + 0.4 * i));
  const Vec3 fitted = tuft::fitCraniumCenter(m);
  EXPECT_NEAR(glm::length(fitted - c), 0.0, 1e-9);
}

TEST(FitCraniumCenter, FlatOrTinyInputIsRejected) {
  HeadMesh flat;
  for (int i = 0; i < 10; ++i) flat.vertices.push_back(Vec3(i, i % 3, i < 5 ? 0.0 : 1.0));
  flat.name = "plane";
  // Above z = 0.5 lie 5 points, all at z = 1: a plane, no sphere.
  EXPECT_EQ(invalidInputMessage([&] { tuft::fitCraniumCenter(flat); }),
            "plane: cannot fit the cranium: the upper vertices lie in a plane");
  HeadMesh tiny;
  tiny.name = "tiny";
  tiny.vertices = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}};
  EXPECT_NE(invalidInputMessage([&] { tuft::fitCraniumCenter(tiny); }).find("fewer than 4"),
            std::string::npos);
}

// --- HeadSurface ----------------------------------------------------------------------------

TEST(HeadSurface, ScalpPointsLieOnTheIcosphere) {
  const Vec3 c(0.5, -1.0, 2.0);
  const double r = 2.0;
  const HeadMesh m = tuft::test::icosphere(3, r, c);
  const HeadSurface surface(m);
  const double inner = minPlaneDistance(m, c);
  ASSERT_GT(inner, 0.99 * r); // the faceting tolerance of a level-3 icosphere
  EXPECT_EQ(surface.center(), c);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 500; ++i) {
    const Vec3 dir = randomUnit(rng);
    const auto hit = surface.scalpPoint(3.0 * dir); // a direction need not be unit
    ASSERT_TRUE(hit);
    const double d = glm::length(hit->point - c);
    EXPECT_GE(d, inner - 1e-12);
    EXPECT_LE(d, r + 1e-12);
    EXPECT_NEAR(hit->distance, d, 1e-12);
    EXPECT_NEAR(glm::length(hit->point - (c + hit->distance * dir)), 0.0, 1e-12);
    // On the plane of the triangle it names, with that triangle's outward unit normal.
    const auto& t = m.triangles[hit->triangle];
    EXPECT_NEAR(glm::dot(hit->point - m.vertices[t[0]], hit->normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(hit->normal), 1.0, 1e-12);
    EXPECT_GT(glm::dot(hit->normal, dir), 0.9);
  }
}

TEST(HeadSurface, FirstAndLastHitFromOutsideThroughThePoles) {
  // The UV sphere's poles are vertices on the Z axis, so the hits are known exactly.
  const Vec3 c(1.0, 2.0, 3.0);
  const HeadMesh m = tuft::test::uvSphere(24, 12, 1.5, c);
  const HeadSurface surface(m);
  const Vec3 origin = c + Vec3(0, 0, -10);
  const auto first = surface.firstHit(origin, Vec3(0, 0, 2));
  const auto last = surface.lastHit(origin, Vec3(0, 0, 2));
  ASSERT_TRUE(first);
  ASSERT_TRUE(last);
  EXPECT_NEAR(first->distance, 10.0 - 1.5, 1e-12);
  EXPECT_NEAR(last->distance, 10.0 + 1.5, 1e-12);
  EXPECT_NEAR(glm::length(first->point - (c - Vec3(0, 0, 1.5))), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(last->point - (c + Vec3(0, 0, 1.5))), 0.0, 1e-12);
  EXPECT_LT(first->normal.z, 0.0);
  EXPECT_GT(last->normal.z, 0.0);
  // The south pole's fan is the last slice of triangles, the north pole's the first.
  EXPECT_GE(first->triangle, m.triangles.size() - 24);
  EXPECT_LT(last->triangle, 24u);
}

TEST(HeadSurface, FromInsideFirstAndLastHitAgreeOnAConvexMesh) {
  const HeadMesh m = tuft::test::icosphere(2, 1.0);
  const HeadSurface surface(m);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 dir = randomUnit(rng);
    const auto a = surface.firstHit(Vec3(0.1, -0.2, 0.3), dir);
    const auto b = surface.lastHit(Vec3(0.1, -0.2, 0.3), dir);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->distance, b->distance, 1e-12);
  }
}

TEST(HeadSurface, LastHitFindsTheOutermostLayer) {
  // Two nested spheres: from H the first hit is the inner one, the last the outer one.
  HeadMesh m = tuft::test::uvSphere(16, 8, 1.0);
  const HeadMesh outer = tuft::test::uvSphere(16, 8, 2.0);
  const auto offset = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), outer.vertices.begin(), outer.vertices.end());
  for (auto t : outer.triangles)
    m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const HeadSurface surface(m);
  const auto scalp = surface.scalpPoint(Vec3(0, 0, 1));
  ASSERT_TRUE(scalp);
  EXPECT_NEAR(scalp->distance, 2.0, 1e-12);
  EXPECT_GE(scalp->triangle, 2u * 16u * 7u);
  const auto first = surface.firstHit(Vec3(0.0), Vec3(0, 0, -1));
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->distance, 1.0, 1e-12);
}

TEST(HeadSurface, MissesAreNullopt) {
  const HeadSurface surface(tuft::test::icosphere(2, 1.0));
  EXPECT_FALSE(surface.firstHit(Vec3(0, 0, 5), Vec3(0, 0, 1))); // pointing away
  EXPECT_FALSE(surface.lastHit(Vec3(0, 0, 5), Vec3(0, 0, 1)));
  EXPECT_FALSE(surface.firstHit(Vec3(3, 0, -5), Vec3(0, 0, 1))); // passing beside
  EXPECT_FALSE(surface.lastHit(Vec3(3, 0, -5), Vec3(0, 0, 1)));
  EXPECT_FALSE(surface.firstHit(Vec3(0, 0, 1.5), Vec3(1, 0, 0)));
}

TEST(HeadSurface, RayThroughAHoleMisses) {
  // A box without its top face: straight up from the centre there is nothing.
  HeadMesh m = tuft::test::box();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4); // the z = +1 face
  const HeadSurface surface(m);
  EXPECT_FALSE(surface.scalpPoint(Vec3(0, 0, 1)));
  const auto down = surface.scalpPoint(Vec3(0, 0, -1));
  ASSERT_TRUE(down);
  EXPECT_DOUBLE_EQ(down->distance, 1.0);
  EXPECT_EQ(down->normal, Vec3(0, 0, -1));
}

TEST(HeadSurface, DegenerateTrianglesAreSkipped) {
  HeadMesh m;
  m.vertices = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2}};
  m.triangles = {{0, 1, 2}, {0, 0, 1}, {3, 4, 5}};
  m.name = "slivers";
  const HeadSurface surface(m);
  const auto hit = surface.firstHit(Vec3(0.25, 0, 0), Vec3(0, 0, 1));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->triangle, 2u);
  EXPECT_DOUBLE_EQ(hit->distance, 2.0);
  // With no face to hit there is no surface at all: refused (validateHead).
  HeadMesh onlyDegenerate;
  onlyDegenerate.vertices = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  onlyDegenerate.triangles = {{0, 1, 2}};
  onlyDegenerate.name = "line";
  EXPECT_EQ(invalidInputMessage([&] { HeadSurface empty(onlyDegenerate); }),
            "line: no triangle with a non-zero area: all 1 are degenerate");
}

TEST(HeadSurface, ZeroDirectionIsInvalid) {
  const HeadSurface surface(tuft::test::icosphere(1));
  EXPECT_THROW(surface.scalpPoint(Vec3(0.0)), InvalidInput);
  EXPECT_THROW(surface.firstHit(Vec3(0.0), Vec3(0, std::nan(""), 0)), InvalidInput);
}

TEST(HeadSurface, ConstructionValidates) {
  HeadMesh m;
  m.name = "nothing";
  EXPECT_EQ(invalidInputMessage([&] { HeadSurface s(m); }), "nothing: no triangles");
}

TEST(HeadSurface, MovedSurfaceStillAnswers) {
  HeadSurface a(tuft::test::icosphere(2, 3.0));
  HeadSurface b(std::move(a));
  ASSERT_TRUE(b.scalpPoint(Vec3(1, 1, 1)));
  HeadSurface c(tuft::test::box());
  c = std::move(b);
  EXPECT_EQ(c.mesh().triangles.size(), 320u);
  EXPECT_LE(c.scalpPoint(Vec3(0, 0, 1))->distance, 3.0);
}

TEST(HeadSurface, AgreesWithBruteForceOnRandomRays) {
  // Three overlapping spheres of different resolution and a box: many layers, many overlaps.
  HeadMesh m;
  auto append = [&](const HeadMesh& part) {
    const auto offset = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (auto t : part.triangles)
      m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  };
  append(tuft::test::icosphere(3, 1.0, Vec3(0, 0, 0)));
  append(tuft::test::icosphere(2, 0.6, Vec3(0.8, 0.1, 0.3)));
  append(tuft::test::uvSphere(20, 10, 0.4, Vec3(-0.5, 0.7, -0.2)));
  append(tuft::test::box(Vec3(-0.3, -1.2, -0.4), Vec3(0.3, -0.6, 0.1)));
  m.name = "cluster";
  const HeadSurface surface(m);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> box(-2.0, 2.0);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 origin = i % 3 == 0 ? Vec3(0.1 * box(rng), 0.1 * box(rng), 0.1 * box(rng))
                                   : Vec3(box(rng), box(rng), box(rng));
    // Aim every other ray at the cluster so that most of them hit something.
    const Vec3 dir =
        i % 2 == 0 ? randomUnit(rng) : glm::normalize(0.5 * randomUnit(rng) - origin + Vec3(1e-3));
    for (bool farthest : {false, true}) {
      const BruteHit expected = bruteForce(m, origin, dir, farthest);
      const auto got = farthest ? surface.lastHit(origin, dir) : surface.firstHit(origin, dir);
      ASSERT_EQ(bool(got), expected.hit) << "ray " << i << (farthest ? " last" : " first");
      if (got) {
        EXPECT_NEAR(got->distance, expected.t, 1e-12) << "ray " << i;
        ++hits;
      }
    }
  }
  EXPECT_GT(hits, 3000); // the test must exercise hits, not only misses
}

TEST(HeadSurface, ConcurrentQueriesAgree) {
  const HeadSurface surface(tuft::test::icosphere(4, 9.0, Vec3(0.0, 0.5, -0.25)));
  std::mt19937_64 rng(99);
  std::vector<Vec3> dirs(400);
  for (Vec3& d : dirs) d = randomUnit(rng);
  std::vector<double> expected;
  for (const Vec3& d : dirs) expected.push_back(surface.scalpPoint(d)->distance);
  std::vector<std::vector<double>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 5; ++rep)
        for (const Vec3& d : dirs) got[t].push_back(surface.scalpPoint(d)->distance);
    });
  for (std::thread& t : threads) t.join();
  for (const auto& g : got) {
    ASSERT_EQ(g.size(), 5 * dirs.size());
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i], expected[i % dirs.size()]);
  }
}
