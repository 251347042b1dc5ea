// Tuft styles on the swept mesh (docs/styles.md): the plain style is the paper's tube to the
// bit; cross-sections, twist, curl and the profile curve as the rings show them; every style a
// closed, manifold, outward, unfolded tuft; bad styles refused.
#include "tuft/cross_section.h"
#include "tuft/curl.h"
#include "tuft/error.h"
#include "tuft/profile.h"
#include "tuft/style.h"
#include "tuft/sweep.h"

#include "mesh_checks.h"
#include "messages.h"
#include "self_intersection.h"
#include "tufts.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

using namespace tuft;

using tuft::test::invalidInputMessage;
using tuft::test::straightTuft;
using tuft::test::trianglesAgainstTheirNormals;

namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kH{0, 0, 0};

// FNV-1a over the bytes of every array: the identity of a mesh, to the last bit.
std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
template <class T> std::uint64_t hashArray(std::uint64_t h, const MeshArray<T>& v) {
  return fnv(h, v.data(), v.size() * sizeof(T));
}
std::uint64_t hashMesh(const HairMesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  h = hashArray(h, m.positions);
  h = hashArray(h, m.normals);
  h = hashArray(h, m.texCoords);
  h = hashArray(h, m.radius);
  h = hashArray(h, m.arcFraction);
  h = hashArray(h, m.vertexTuft);
  h = hashArray(h, m.triangles);
  h = hashArray(h, m.triangleTuft);
  return h;
}

constexpr double kStraightRoot = 1.0 / 9.0;

// A tuft rising from the top of a head of radius 10.2 around H and sweeping over it in the
// plane y = 0: a gentle stroke of the kind every hairstyle has. (Its plain, round mesh has no
// fold; a stroke that turns sharply at its root, as the buried part meets a lock lying flat on
// the scalp, can fold slightly there whatever its style.)
TuftGeometry lyingTuft(int id = 2) {
  TuftGeometry t;
  t.id = id;
  const double angle[5] = {0.0, 0.25, 0.5, 0.75, 0.95}, height[5] = {10.2, 11.2, 11.8, 12.1, 12.2};
  for (int i = 0; i < 5; ++i)
    t.controlPoints.push_back(
        {height[i] * std::sin(angle[i]), 0.0, height[i] * std::cos(angle[i])});
  t.maxDiameter = 1.5;
  t.peak = 0.4;
  return t;
}

HairMesh sweepOne(const TuftGeometry& t, int sides = 12) {
  SweepOptions o;
  o.sides = sides;
  HairMesh m;
  sweepTuft(t, kH, 1.0, o, m);
  return m;
}

// The ring k (0-based, root apex excluded) of a single-tuft mesh with M sides.
const glm::vec3& ringVertex(const HairMesh& m, std::uint32_t k, std::uint32_t j, std::uint32_t M) {
  return m.positions[1 + k * M + j];
}

const CrossSectionShape kShapes[] = {CrossSectionShape::Round, CrossSectionShape::Ellipse,
                                     CrossSectionShape::Triangle, CrossSectionShape::Diamond,
                                     CrossSectionShape::Crescent};

} // namespace

// --- the default style is the paper's tube, to the bit ---------------------------------------

// The meshes of four fixed tufts (the straight, hairpin and helix tufts of test_sweep.cpp and
// a thick tuft on the side of the head), hashed over every array. First taken before tuft
// styles were added (commit 7f802ce); taken again when the plain ring moved to single
// precision and the arc length to the squared-speed quartic (same vertex counts, coordinates
// within a few float roundings). A different hash means the plain path changed: if that is
// meant (a better sampler, say), the new hashes are printed by this test's failure.
TEST(StyledSweep, RoundFlatnessZeroNoTwistNoCurlGivesExactlyTodaysMesh) {
  std::vector<TuftGeometry> tufts(4);
  tufts[0] = straightTuft(1);
  tufts[1].id = 2;
  tufts[1].controlPoints = {{0, 0, 10},  {3, 0, 9},      {4, 0, 5},
                            {3.2, 0, 2}, {2.8, 0, 2.05}, {3.5, 0, 4}};
  tufts[1].maxDiameter = 1.2;
  tufts[1].peak = 0.3;
  tufts[2].id = 3;
  for (int i = 0; i <= 36; ++i) {
    const double a = 2 * kPi * 3 * i / 36.0;
    tufts[2].controlPoints.push_back({3 * std::cos(a), 3 * std::sin(a), 10 + 2.0 * a / (2 * kPi)});
  }
  tufts[2].maxDiameter = 0.8;
  tufts[2].peak = 0.7;
  tufts[2].profile = ProfileShape::Linear;
  tufts[3].id = 4;
  tufts[3].controlPoints = {{1, -9, 3}, {1.5, -10, 1}, {1.2, -10.5, -2}, {2, -10, -5}};
  tufts[3].maxDiameter = 3.5;
  tufts[3].peak = 0.25;
  // Style fields that say "plain" in every way a user can: round ignores its flatness, and a
  // curl with a kind but no turns, or turns but no amplitude, does nothing.
  std::vector<TuftGeometry> styled = tufts;
  styled[0].style.flatness = 0.0;
  styled[1].style.flatness = 0.8;
  styled[2].style.curl = {CurlKind::Spiral, 2.0, 0.0, 0.5};
  styled[3].style.curl = {CurlKind::Wave, 0.0, 3.0, 0.0};
  styled[3].profileCurve = {0.5, 1.0}; // kept, but the profile is smooth
  const std::uint64_t expected[2] = {0x7c5e6f111a6af95aull, 0xd1efabf7557218caull};
  int i = 0;
  for (int sides : {12, 5}) {
    SweepOptions o;
    o.sides = sides;
    o.threads = 1;
    const HairMesh a = sweepHairstyle(tufts, kH, 1.0, o);
    const HairMesh b = sweepHairstyle(styled, kH, 1.0, o);
    EXPECT_EQ(a.vertexCount(), sides == 12 ? 5588u : 2333u);
    EXPECT_EQ(a.triangleCount(), sides == 12 ? 11160u : 4650u);
    EXPECT_EQ(hashMesh(a), expected[i]) << "sides " << sides;
    EXPECT_EQ(hashMesh(b), expected[i]) << "sides " << sides;
    ++i;
  }
}

// --- cross-sections on the mesh ------------------------------------------------------------

TEST(StyledSweep, RingsOfAStraightStrokeMatchTheirShape) {
  const double r3 = std::sqrt(3.0);
  struct Expect {
    CrossSectionShape shape;
    double flatness;
    std::vector<std::pair<int, Vec2>> points; // j -> (x, y) for unit radius, by hand
  };
  const Expect cases[] = {
      {CrossSectionShape::Round,
       0.0,
       {{0, {1, 0}}, {1, {r3 / 2, 0.5}}, {3, {0, 1}}, {7, {-r3 / 2, -0.5}}}},
      {CrossSectionShape::Ellipse,
       0.5,
       {{0, {0.55, 0}}, {1, {0.55 * r3 / 2, 0.5}}, {3, {0, 1}}, {6, {-0.55, 0}}}},
      {CrossSectionShape::Triangle,
       0.0,
       {{0, {1, 0}}, {1, {0.5, 0.5 / r3}}, {3, {0, 1 / r3}}, {4, {-0.5, r3 / 2}}, {6, {-0.5, 0}}}},
      {CrossSectionShape::Diamond,
       0.0,
       {{0, {1, 0}},
        {1, {(r3 / 2) / (r3 / 2 + 0.5), 0.5 / (r3 / 2 + 0.5)}},
        {3, {0, 1}},
        {9, {0, -1}}}},
      {CrossSectionShape::Crescent,
       0.0,
       {{0, {0.75, 0}}, {2, {0.125, r3 / 2}}, {3, {-0.25, 1}}, {6, {-0.25, 0}}, {9, {-0.25, -1}}}},
  };
  for (const Expect& e : cases) {
    TuftGeometry t = straightTuft();
    t.style.shape = e.shape;
    t.style.flatness = e.flatness;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    ASSERT_GT(rings, 10u);
    // No twist, no curl: the same samples as the round tuft.
    EXPECT_EQ(m.vertexCount(), sweepOne(straightTuft()).vertexCount());
    for (std::uint32_t k = 0; k < rings; ++k) {
      const float r = m.radius[1 + k * 12];
      const float z = ringVertex(m, k, 0, 12).z;
      for (const auto& [j, p] : e.points) {
        const glm::vec3& v = ringVertex(m, k, std::uint32_t(j), 12);
        EXPECT_NEAR(v.x, r * p.x, 2e-6) << crossSectionName(e.shape) << " ring " << k << " j " << j;
        EXPECT_NEAR(v.y, r * p.y, 2e-6) << crossSectionName(e.shape) << " ring " << k << " j " << j;
        EXPECT_EQ(v.z, z); // the ring lies in its plane
      }
    }
  }
}

TEST(StyledSweep, FlatSideLiesAgainstTheScalp) {
  // At the root the frame's normal is the direction away from H made perpendicular to the
  // tangent, and along a stroke over the head it stays on the side away from H: an ellipse's
  // minor axis points away from H, a triangle's flat side (vertex 6) is nearer H
  // than its corner (vertex 0), and a crescent's horns (vertices 3 and 9) bend towards the head.
  for (CrossSectionShape shape :
       {CrossSectionShape::Ellipse, CrossSectionShape::Triangle, CrossSectionShape::Crescent}) {
    TuftGeometry t = lyingTuft();
    t.style.shape = shape;
    t.style.flatness = 0.7;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    // From the root S_1 on (the buried part before it stands on the scalp).
    const Stroke stroke = makeStroke(t.controlPoints, kH, 1.0);
    const double root =
        strokeLength(stroke, stroke.knots[0], stroke.knots[1]) / strokeLength(stroke);
    int checked = 0;
    for (std::uint32_t k = 0; k + 2 < rings; ++k) {
      const double s = m.arcFraction[1 + k * 12];
      if (s < root) continue;
      ++checked;
      glm::dvec3 centre(0.0);
      for (std::uint32_t j = 0; j < 12; ++j) centre += glm::dvec3(ringVertex(m, k, j, 12));
      centre /= 12.0;
      const glm::dvec3 away = glm::normalize(centre);
      const glm::dvec3 top(ringVertex(m, k, 0, 12)), bottom(ringVertex(m, k, 6, 12));
      const glm::dvec3 horn(ringVertex(m, k, 3, 12));
      if (shape == CrossSectionShape::Ellipse) {
        // The frame's normal of a planar stroke stays in its plane (y = 0), on the side away
        // from H.
        const glm::dvec3 minor = glm::normalize(top - bottom);
        EXPECT_NEAR(minor.y, 0.0, 1e-6) << k;
        EXPECT_GT(glm::dot(minor, away), 0.5) << k;
      }
      if (shape == CrossSectionShape::Triangle) {
        EXPECT_LT(glm::length(bottom), glm::length(top)) << k;
      }
      if (shape == CrossSectionShape::Crescent) {
        EXPECT_LT(glm::dot(horn - centre, away), glm::dot(top - centre, away)) << k;
        EXPECT_LT(glm::dot(horn - centre, away), glm::dot(bottom - centre, away)) << k;
      }
      // On S_1 itself the minor axis is exactly the direction away from H (the root at
      // (0, 0, 10.2)) made perpendicular to the tangent.
      if (std::abs(s - root) < 1e-7 && shape == CrossSectionShape::Ellipse) {
        const glm::dvec3 tangent = glm::normalize(strokeTangent(stroke, stroke.knots[1]));
        const glm::dvec3 expected =
            glm::normalize(glm::dvec3(0, 0, 1) - tangent.z * tangent); // away = +z there
        EXPECT_NEAR(glm::dot(glm::normalize(top - bottom), expected), 1.0, 1e-6);
        ++checked;
      }
    }
    EXPECT_GT(checked, 8);
  }
}

// --- twist --------------------------------------------------------------------------------

TEST(StyledSweep, TwistAtTheTipEqualsTheGivenTwist) {
  for (double twist : {90.0, -270.0, 720.0, 3600.0}) {
    TuftGeometry t = straightTuft();
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.8;
    t.style.twist = twist;
    const HairMesh m = sweepOne(t);
    const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
    // Vertex 0 lies on the minor axis: its angle about the stroke is the cross-section's turn.
    // Unwrapped from ring to ring (the sweep turns it at most 6 degrees per ring).
    double previous = 0.0, unwrapped = 0.0;
    for (std::uint32_t k = 0; k < rings; ++k) {
      const glm::vec3& v = ringVertex(m, k, 0, 12);
      const double angle = std::atan2(v.y, v.x);
      if (k > 0) {
        const double step = std::remainder(angle - previous, 2 * kPi);
        EXPECT_LE(std::abs(step), 6.0 * kPi / 180.0 + 1e-6) << twist << " ring " << k;
        unwrapped += step;
      } else {
        unwrapped = angle;
      }
      previous = angle;
      const double s = m.arcFraction[1 + k * 12];
      const double expected =
          s <= kStraightRoot ? 0.0
                             : twist * kPi / 180.0 * (s - kStraightRoot) / (1.0 - kStraightRoot);
      EXPECT_NEAR(unwrapped, expected, 1e-5) << twist << " ring " << k;
    }
    // At the tip (s = 1), extrapolated linearly from the last ring.
    const double sLast = m.arcFraction[1 + (rings - 1) * 12];
    EXPECT_GT(sLast, 0.9);
    const double atTip = unwrapped / ((sLast - kStraightRoot) / (1.0 - kStraightRoot));
    EXPECT_NEAR(atTip * 180.0 / kPi, twist, 1e-3) << twist;
  }
}

TEST(StyledSweep, TwistedRoundTuftTurnsItsVertices) {
  // A round tuft has nothing to show of a twist but its vertex order (and so its texture).
  TuftGeometry t = straightTuft();
  t.style.twist = 180;
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  const glm::vec3& v = ringVertex(m, rings - 1, 0, 12);
  const double s = m.arcFraction[1 + (rings - 1) * 12];
  EXPECT_NEAR(std::atan2(v.y, v.x), kPi * (s - kStraightRoot) / (1 - kStraightRoot), 1e-5);
  for (std::uint32_t k = 0; k < rings; ++k)
    for (std::uint32_t j = 0; j < 12; ++j) {
      const glm::vec3& p = ringVertex(m, k, j, 12);
      EXPECT_NEAR(std::hypot(p.x, p.y), m.radius[1 + k * 12], 1e-6);
    }
}

// --- curl -----------------------------------------------------------------------------------

TEST(StyledSweep, CurlDistanceFollowsTheAmplitude) {
  for (CurlKind kind : {CurlKind::Spiral, CurlKind::Wave})
    for (double start : {0.0, 0.6}) {
      // A = 0.1 D = 0.2, well inside what the tube can follow (so it is not brought down).
      TuftGeometry t = straightTuft();
      t.style.curl = {kind, 0.1, start == 0.0 ? 1.5 : 0.75, start};
      const HairMesh m = sweepOne(t);
      const TuftRange& r = m.tufts[0];
      const std::uint32_t rings = (r.vertexCount - 2) / 12;
      const double from = kStraightRoot + start * (1 - kStraightRoot);
      const double amplitude = 0.1 * t.maxDiameter;
      // The ramp the sweep chose: curlRamp for the widest ring of the curled part.
      double widest = 0.0;
      for (std::uint32_t k = 0; k < rings; ++k)
        if (m.arcFraction[1 + k * 12] > from)
          widest = std::max(widest, double(m.radius[1 + k * 12]));
      const double ramp = curlRamp(t.style.curl, amplitude, 8.0 * (1 - start), widest);
      double largest = 0.0;
      bool sawRoot = false;
      for (std::uint32_t k = 0; k < rings; ++k) {
        // A round ring's centre is the mean of its vertices.
        glm::dvec3 c(0.0);
        for (std::uint32_t j = 0; j < 12; ++j) c += glm::dvec3(ringVertex(m, k, j, 12));
        c /= 12.0;
        const double s = m.arcFraction[1 + k * 12];
        const double u = std::max(0.0, (s - from) / (1 - from));
        const Vec2 expected = curlOffset(t.style.curl, u, amplitude, ramp);
        // The stroke is the z axis and the frame is (+x, +y) all along it.
        EXPECT_NEAR(c.x, expected.x, 2e-6) << curlName(kind) << " ring " << k;
        EXPECT_NEAR(c.y, expected.y, 2e-6) << curlName(kind) << " ring " << k;
        EXPECT_NEAR(std::hypot(c.x, c.y), glm::length(expected), 2e-6);
        largest = std::max(largest, std::hypot(c.x, c.y));
        if (s <= from) {
          EXPECT_NEAR(std::hypot(c.x, c.y), 0.0, 1e-6) << k;
        }
        if (std::abs(s - kStraightRoot) < 1e-9) {
          sawRoot = true;
          EXPECT_NEAR(c.z, 10.0, 1e-5); // the ring on S_1 is where it always was
        }
      }
      EXPECT_TRUE(sawRoot);
      EXPECT_NEAR(largest, amplitude, 0.02 * amplitude) << curlName(kind) << " " << start;
      // Starts at its root (P_0 buried below S_1), ends near its tip: within A of S_3.
      EXPECT_EQ(glm::dvec3(m.positions[0]), glm::dvec3(0, 0, 9));
      const glm::dvec3 tip(m.positions[r.vertexCount - 1]);
      const Vec2 atTip = curlOffset(t.style.curl, 1.0, amplitude, ramp);
      EXPECT_NEAR(glm::length(tip - glm::dvec3(atTip.x, atTip.y, 18)), 0.0, 1e-5);
      EXPECT_LE(glm::length(tip - glm::dvec3(0, 0, 18)), amplitude + 1e-6);
    }
}

TEST(StyledSweep, CurlPhaseAdvancesAtMostTheMaximumAnglePerRing) {
  TuftGeometry t = straightTuft();
  t.style.curl = {CurlKind::Spiral, 0.3, 12.0, 0.0};
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  EXPECT_GT(rings, std::uint32_t(12 * 360 / 6));
  // The amplitude and ramp the sweep used (a narrow spiral: nothing folds, so its first try).
  const double amplitude = safeCurlAmplitude(t.style.curl, 0.6, 8.0, 1.0);
  const double ramp = curlRamp(t.style.curl, amplitude, 8.0, 1.0);
  const auto phase = [&](double s) {
    return curlPhase(t.style.curl, std::max(0.0, (s - kStraightRoot) / (1 - kStraightRoot)), ramp);
  };
  for (std::uint32_t k = 1; k < rings; ++k) {
    const double step = phase(m.arcFraction[1 + k * 12]) - phase(m.arcFraction[1 + (k - 1) * 12]);
    // (arc fractions are floats in the mesh: 1e-3 covers their rounding)
    EXPECT_LE(step, 6.0 * kPi / 180.0 * (1 + 1e-3)) << k;
    EXPECT_GE(step, 0.0) << k;
  }
}

TEST(StyledSweep, TooTightACurlIsBroughtDownToWhatTheTubeCanFollow) {
  // 20 turns over 8 units with a D = 2 tube (reach 1): a wave of amplitude 10 D would fold
  // over; the amplitude used is the safe one (about 0.5 / w^2 = 0.004).
  TuftGeometry t = straightTuft();
  t.style.curl = {CurlKind::Wave, 10.0, 20.0, 0.0};
  const HairMesh m = sweepOne(t);
  const double w = 2 * kPi * 20 / 8.0;
  const double limit = safeCurlAmplitude(t.style.curl, 20.0, 8.0, 1.0);
  EXPECT_NEAR(limit, 0.5 / (w * w), 1e-15);
  double largest = 0.0;
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  for (std::uint32_t k = 0; k < rings; ++k) {
    glm::dvec3 c(0.0);
    for (std::uint32_t j = 0; j < 12; ++j) c += glm::dvec3(ringVertex(m, k, j, 12));
    largest = std::max(largest, std::hypot(c.x / 12, c.y / 12));
  }
  EXPECT_LE(largest, limit * (1 + 1e-4));
  EXPECT_GT(largest, 0.9 * limit);
  EXPECT_EQ(test::selfIntersections(m, m.tufts[0]), 0u);
}

// --- profile curve ------------------------------------------------------------------------

TEST(StyledSweep, ProfileCurveSetsTheRadius) {
  TuftGeometry t = straightTuft();
  t.profile = ProfileShape::Curve;
  t.profileCurve = {0.4, 1.0, 0.3, 0.6};
  const HairMesh m = sweepOne(t);
  const std::uint32_t rings = (m.tufts[0].vertexCount - 2) / 12;
  for (std::uint32_t k = 0; k < rings; ++k) {
    const std::uint32_t v = 1 + k * 12;
    EXPECT_NEAR(m.radius[v], 0.5 * curveDiameter(t.profileCurve, m.arcFraction[v], 2.0), 1e-6);
    EXPECT_NEAR(std::hypot(m.positions[v].x, m.positions[v].y), m.radius[v], 1e-6);
  }
  // The sampler follows the curve: between neighbouring rings the radius is close to linear.
  const Stroke stroke = makeStroke(t.controlPoints, kH, 1.0);
  const auto samples = sampleStroke(stroke, t.profile, t.profileCurve, 2.0, 0.4);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double mid = 0.5 * (samples[i - 1].s + samples[i].s);
    EXPECT_NEAR(0.5 * curveDiameter(t.profileCurve, mid, 2.0),
                0.5 * (samples[i - 1].radius + samples[i].radius), 0.5 * 0.02 * 2.0 + 1e-12);
  }
}

// --- every style is a closed, manifold, outward, unfolded tuft -------------------------------

TEST(StyledSweep, ClosedManifoldOutwardAndUnfoldedForEveryStyle) {
  const Curl curls[] = {Curl{},
                        {CurlKind::Wave, 1.5, 3.0, 0.0},
                        {CurlKind::Spiral, 1.0, 4.0, 0.3},
                        {CurlKind::Spiral, 0.6, -2.0, 0.7},
                        {CurlKind::Spiral, 10.0, 20.0, 0.0}}; // far too tight: brought down
  std::size_t checked = 0;
  for (CrossSectionShape shape : kShapes)
    for (double flatness : {0.0, 0.5, 1.0})
      for (double twist : {0.0, 200.0, -720.0})
        for (const Curl& curl : curls)
          for (int sides : {5, 12}) {
            if (shape == CrossSectionShape::Round && flatness > 0) continue; // the same tuft
            TuftGeometry t = lyingTuft(7);
            t.style.shape = shape;
            t.style.flatness = flatness;
            t.style.twist = twist;
            t.style.curl = curl;
            const HairMesh m = sweepOne(t, sides);
            const TuftRange& r = m.tufts[0];
            const std::string what =
                std::string(crossSectionName(shape)) + " flatness " + std::to_string(flatness) +
                " twist " + std::to_string(twist) + " curl " + curlName(curl.kind) + " " +
                std::to_string(curl.amplitude) + " sides " + std::to_string(sides);
            ASSERT_TRUE(test::allFinite(m)) << what;
            const test::TopologyReport topo = test::checkTopology(m, r);
            EXPECT_TRUE(topo.closedManifold()) << what;
            EXPECT_EQ(topo.vertices - topo.edges + topo.faces, 2u) << what;
            EXPECT_GT(test::signedVolume(m, r), 0.0) << what;
            EXPECT_EQ(trianglesAgainstTheirNormals(m, r), 0u) << what;
            for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << what;
            EXPECT_EQ(test::selfIntersections(m, r), 0u) << what;
            ++checked;
          }
  EXPECT_EQ(checked, (4 * 3 + 1) * 3 * 5 * 2u);
}

// --- bad values ------------------------------------------------------------------------------

TEST(StyledSweep, BadStylesAreRefusedWithTheirMessages) {
  const auto sweepError = [](auto change) {
    TuftGeometry t = straightTuft(5);
    change(t);
    HairMesh m;
    const std::string message = invalidInputMessage([&] { sweepTuft(t, kH, 1.0, {}, m); });
    if (!message.empty()) {
      EXPECT_TRUE(m.positions.empty()); // nothing appended
    }
    return message;
  };
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.twist = 5000; }),
            "tuft 5: twist 5000 is outside -3600..3600");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.flatness = -1; }),
            "tuft 5: flatness -1 is outside 0..1");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.curl.turns = 30; }),
            "tuft 5: curl turns 30 is outside -20..20");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.style.curl.amplitude = std::nan(""); }),
            "tuft 5: curl amplitude is not a finite number");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.profile = ProfileShape::Curve; }),
            "tuft 5: the profile curve has 0 values, it needs 1 to 16");
  EXPECT_EQ(sweepError([](TuftGeometry& t) {
              t.profile = ProfileShape::Curve;
              t.profileCurve = {0.5, 0.0};
            }),
            "tuft 5: a profile curve value is outside (0, 1]");
  EXPECT_EQ(sweepError([](TuftGeometry& t) { t.profileCurve = {0.5, 0.0}; }), "");
}
