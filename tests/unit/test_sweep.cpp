// The sweep (docs/method.md, docs/architecture.md): adaptive samples, rotation-minimising frames,
// closed tuft meshes.
#include "mesh_checks.h"
#include "tuft/error.h"
#include "tuft/sweep.h"
#include "tufts.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace tuft;
using tuft::test::straightTuft;

namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kH{0, 0, 0};

TuftGeometry hairpinTuft(int id = 3) {
  TuftGeometry t;
  t.id = id;
  t.controlPoints = {{0, 0, 10}, {3, 0, 9}, {4, 0, 5}, {3.2, 0, 2}, {2.8, 0, 2.05}, {3.5, 0, 4}};
  t.maxDiameter = 1.2;
  t.peak = 0.3;
  return t;
}

// A helix around Z: radius 3, pitch 2 per turn, 3 turns, 25 points.
std::vector<Vec3> helix() {
  std::vector<Vec3> p;
  for (int i = 0; i <= 36; ++i) {
    const double a = 2 * kPi * 3 * i / 36.0;
    p.push_back({3 * std::cos(a), 3 * std::sin(a), 10 + 2.0 * a / (2 * kPi)});
  }
  return p;
}

std::vector<Frame> framesOf(const Stroke& s, int n) {
  std::vector<Vec3> points, tangents;
  for (int i = 0; i <= n; ++i) {
    const double t = s.parameterBegin() + (s.parameterEnd() - s.parameterBegin()) * i / n;
    points.push_back(strokePoint(s, t));
    tangents.push_back(strokeTangent(s, t));
  }
  return rotationMinimizingFrames(points, tangents, {0, 0, 1});
}

} // namespace

TEST(Frames, OrthonormalAndRightHanded) {
  const Stroke s = makeCurve(helix());
  for (const Frame& f : framesOf(s, 500)) {
    EXPECT_NEAR(glm::length(f.tangent), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0, 1e-12);
    const Vec3 b = glm::cross(f.tangent, f.normal);
    EXPECT_NEAR(glm::length(b - f.binormal), 0.0, 1e-12);
  }
}

TEST(Frames, NoTwistAlongAPlanarCurve) {
  // A wiggly curve in the XY plane, the first normal the plane's normal: an RMF keeps it
  // exactly (any twist would tilt it into the plane).
  const Stroke s = makeCurve({{0, 0, 0}, {3, 2, 0}, {5, -1, 0}, {9, 3, 0}, {10, 8, 0}});
  for (const Frame& f : framesOf(s, 400)) {
    EXPECT_NEAR(f.normal.z, 1.0, 1e-12);
    EXPECT_NEAR(f.binormal.z, 0.0, 1e-12);
  }
}

TEST(Frames, NoFlipAlongAHelix) {
  const Stroke s = makeCurve(helix());
  const std::vector<Frame> frames = framesOf(s, 2000);
  // The tangent turns by about 2 pi * 3 * cos(pitch angle) over 2000 steps: a normal that
  // follows it smoothly turns by a fraction of a degree per step; a flip would turn ~180.
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_GT(glm::dot(frames[i - 1].normal, frames[i].normal), std::cos(kPi / 180.0)) << i;
  // An RMF of a helix rotates against the Frenet frame at the torsion rate; its normal's
  // component along the helix axis is bounded and never changes sign abruptly.
}

TEST(Frames, NoFlipAroundASharpHairpin) {
  const TuftGeometry t = hairpinTuft();
  const Stroke s = makeStroke(t.controlPoints, kH, 1.0);
  const std::vector<Frame> frames = framesOf(s, 3000);
  for (std::size_t i = 1; i < frames.size(); ++i)
    EXPECT_GT(glm::dot(frames[i - 1].normal, frames[i].normal), std::cos(3 * kPi / 180.0)) << i;
}

TEST(Sampling, EndsHaveZeroRadiusAndTheInsideDoesNot) {
  const TuftGeometry t = hairpinTuft();
  const Stroke s = makeStroke(t.controlPoints, kH, 1.0);
  const auto samples = sampleStroke(s, t.profile, t.maxDiameter, t.peak);
  ASSERT_GE(samples.size(), 3u);
  EXPECT_EQ(samples.front().s, 0.0);
  EXPECT_EQ(samples.back().s, 1.0);
  EXPECT_EQ(samples.front().radius, 0.0);
  EXPECT_EQ(samples.back().radius, 0.0);
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
    EXPECT_GT(samples[i].radius, 0.0);
    EXPECT_GT(samples[i].s, samples[i - 1].s);
    EXPECT_GT(samples[i].t, samples[i - 1].t);
    EXPECT_NEAR(samples[i].radius,
                0.5 * profileDiameter(t.profile, samples[i].s, t.maxDiameter, t.peak), 1e-15);
  }
}

TEST(Sampling, ArcFractionIsTheTrueArcLengthFraction) {
  const TuftGeometry t = hairpinTuft();
  const Stroke s = makeStroke(t.controlPoints, kH, 1.0);
  const double length = strokeLength(s);
  for (const StrokeSample& sample : sampleStroke(s, t.profile, t.maxDiameter, t.peak))
    EXPECT_NEAR(sample.s, strokeLength(s, s.parameterBegin(), sample.t) / length, 1e-10);
}

TEST(Sampling, TangentTurnsAtMostTheMaximumAngleBetweenSamples) {
  const TuftGeometry t = hairpinTuft();
  const Stroke s = makeStroke(t.controlPoints, kH, 1.0);
  SweepOptions o;
  o.maxAngleDegrees = 5.0;
  o.maxDepth = 10;
  const auto samples = sampleStroke(s, t.profile, t.maxDiameter, t.peak, o);
  for (std::size_t i = 1; i < samples.size(); ++i)
    EXPECT_GE(glm::dot(samples[i - 1].tangent, samples[i].tangent),
              std::cos(5.0 * kPi / 180) - 1e-12);
}

TEST(Sampling, AdaptsToCurvature) {
  // Same number of control points; the straight tuft needs only the uniform start
  // (4 per segment), the hairpin many more.
  const TuftGeometry straight = straightTuft(), bent = hairpinTuft();
  SweepOptions o;
  o.radiusTolerance = 1.0; // isolate the curvature criterion
  const auto a = sampleStroke(makeStroke(straight.controlPoints, kH, 1.0), straight.profile,
                              straight.maxDiameter, straight.peak, o);
  const auto b = sampleStroke(makeStroke(bent.controlPoints, kH, 1.0), bent.profile,
                              bent.maxDiameter, bent.peak, o);
  EXPECT_EQ(a.size(), 3u * 4u + 1u); // 3 segments (P_0 S_1, S_1 S_2, S_2 S_3), 4 each, plus start
  EXPECT_GT(b.size(), 2 * (6u * 4u + 1u));
}

TEST(Sampling, RejectsBadOptions) {
  const TuftGeometry t = straightTuft();
  const Stroke s = makeStroke(t.controlPoints, kH, 1.0);
  SweepOptions o;
  o.sides = 2;
  try {
    HairMesh m;
    sweepTuft(t, kH, 1.0, o, m);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "sweep: sides 2 is outside 3..64");
  }
  o = {};
  o.maxAngleDegrees = 0;
  EXPECT_THROW(sampleStroke(s, t.profile, 1.0, 0.5, o), InvalidInput);
}

TEST(Sweep, StraightTuftRingsLieAtTheirRadius) {
  const TuftGeometry t = straightTuft();
  HairMesh m;
  SweepOptions o;
  sweepTuft(t, kH, 1.0, o, m);
  ASSERT_EQ(m.tufts.size(), 1u);
  const TuftRange& r = m.tufts[0];
  const std::uint32_t rings = (r.vertexCount - 2) / 12;
  EXPECT_EQ(r.vertexCount, rings * 12 + 2);
  EXPECT_EQ(r.triangleCount, 2 * rings * 12);
  // Root apex is P_0 = (0, 0, 9); tip apex is S_3.
  EXPECT_FLOAT_EQ(m.positions[0].z, 9.0f);
  EXPECT_FLOAT_EQ(m.positions[r.vertexCount - 1].z, 18.0f);
  EXPECT_FLOAT_EQ(m.normals[0].z, -1.0f);
  EXPECT_FLOAT_EQ(m.normals[r.vertexCount - 1].z, 1.0f);
  for (std::uint32_t k = 0; k < rings; ++k)
    for (std::uint32_t j = 0; j < 12; ++j) {
      const std::uint32_t v = 1 + k * 12 + j;
      const glm::vec3& p = m.positions[v];
      EXPECT_NEAR(std::hypot(p.x, p.y), m.radius[v], 1e-6);
      // Arc fraction of a straight stroke from z = 9 to 18.
      EXPECT_NEAR(m.arcFraction[v], (p.z - 9.0) / 9.0, 1e-6);
      EXPECT_FLOAT_EQ(m.texCoords[v].x, float(j) / 12.0f);
      EXPECT_FLOAT_EQ(m.texCoords[v].y, m.arcFraction[v]);
      EXPECT_NEAR(m.radius[v], 0.5 * profileDiameter(t.profile, m.arcFraction[v], 2.0, 0.4), 1e-6);
      // Outward: the normal points away from the axis (and along -z where the tuft widens).
      const glm::vec3 radial = glm::normalize(glm::vec3(p.x, p.y, 0));
      EXPECT_GT(glm::dot(m.normals[v], radial), 0.0f);
      EXPECT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-6);
    }
  // The first frame's normal lies along the direction away from H made perpendicular to
  // the tangent; for a tuft standing straight up from H any perpendicular will do, so only
  // check the ring is a regular 12-gon: neighbours are 2 r sin(pi/12) apart.
  const std::uint32_t mid = 1 + (rings / 2) * 12;
  EXPECT_NEAR(glm::distance(m.positions[mid], m.positions[mid + 1]),
              2 * m.radius[mid] * std::sin(kPi / 12), 1e-5);
}

TEST(Sweep, EveryTuftIsClosedManifoldAndOutward) {
  std::vector<TuftGeometry> tufts = {straightTuft(1), hairpinTuft(2)};
  TuftGeometry h;
  h.id = 3;
  h.controlPoints = helix();
  h.maxDiameter = 0.8;
  h.peak = 0.7;
  h.profile = ProfileShape::Linear;
  tufts.push_back(h);
  for (int sides : {3, 5, 12, 32}) {
    SweepOptions o;
    o.sides = sides;
    const HairMesh m = sweepHairstyle(tufts, {0, 0, 0}, 1.0, o);
    ASSERT_EQ(m.tufts.size(), 3u);
    EXPECT_TRUE(test::allFinite(m));
    for (const TuftRange& r : m.tufts) {
      const test::TopologyReport topo = test::checkTopology(m, r);
      EXPECT_TRUE(topo.closedManifold()) << "tuft " << r.tuftId << " sides " << sides;
      EXPECT_EQ(topo.vertices - topo.edges + topo.faces, 2u); // a sphere
      EXPECT_GT(test::signedVolume(m, r), 0.0) << "tuft " << r.tuftId;
    }
  }
}

TEST(Sweep, VolumeOfAStraightTuftMatchesTheProfile) {
  // Volume of a 12-sided tube: integral of (12/2) sin(2 pi/12) r(l)^2 dl along the stroke.
  TuftGeometry t = straightTuft();
  SweepOptions o;
  o.radiusTolerance = 0.001;
  o.maxDepth = 10;
  HairMesh m;
  sweepTuft(t, kH, 1.0, o, m);
  double expected = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n;
    const double r = 0.5 * profileDiameter(t.profile, s, t.maxDiameter, t.peak);
    expected += 6.0 * std::sin(2 * kPi / 12) * r * r * 9.0 / n;
  }
  EXPECT_NEAR(test::signedVolume(m, m.tufts[0]), expected, 2e-3 * expected);
}

TEST(Sweep, ArraysHaveTheRightSizesAndIds) {
  const HairMesh m = sweepHairstyle({straightTuft(11), hairpinTuft(12)}, kH, 1.0);
  const std::size_t v = m.vertexCount(), t = m.triangleCount();
  EXPECT_EQ(m.normals.size(), v);
  EXPECT_EQ(m.texCoords.size(), v);
  EXPECT_EQ(m.radius.size(), v);
  EXPECT_EQ(m.arcFraction.size(), v);
  EXPECT_EQ(m.vertexTuft.size(), v);
  EXPECT_EQ(m.triangleTuft.size(), t);
  EXPECT_EQ(m.tufts[0].vertexCount + m.tufts[1].vertexCount, v);
  EXPECT_EQ(m.tufts[1].firstVertex, m.tufts[0].vertexCount);
  EXPECT_EQ(m.tufts[1].firstTriangle, m.tufts[0].triangleCount);
  for (const TuftRange& r : m.tufts) {
    for (std::uint32_t i = r.firstVertex; i < r.firstVertex + r.vertexCount; ++i)
      ASSERT_EQ(m.vertexTuft[i], r.tuftId);
    for (std::uint32_t i = r.firstTriangle; i < r.firstTriangle + r.triangleCount; ++i)
      ASSERT_EQ(m.triangleTuft[i], r.tuftId);
  }
  for (std::uint32_t index : m.triangles) ASSERT_LT(index, v);
  EXPECT_EQ(m.byteSize(), v * (12 + 12 + 8 + 4 + 4 + 4) + t * (12 + 4));
}

TEST(Sweep, ParallelGivesTheSameMeshAsSerial) {
  std::vector<TuftGeometry> tufts;
  for (int i = 0; i < 200; ++i) {
    TuftGeometry t = i % 2 ? hairpinTuft(i) : straightTuft(i);
    for (Vec3& p : t.controlPoints) p += Vec3(0.1 * i, 0.05 * i, 0);
    tufts.push_back(t);
  }
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const HairMesh a = sweepHairstyle(tufts, kH, 1.0, one), b = sweepHairstyle(tufts, kH, 1.0, two);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertexTuft, b.vertexTuft);
}

TEST(Sweep, RejectsBadTufts) {
  TuftGeometry t = straightTuft(5);
  t.maxDiameter = 0;
  HairMesh m;
  try {
    sweepTuft(t, kH, 1.0, {}, m);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "tuft 5: the diameter must be positive and finite");
  }
  t = straightTuft(6);
  t.controlPoints[1] = t.controlPoints[0];
  try {
    sweepTuft(t, kH, 1.0, {}, m);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "tuft 6: point 2 coincides with the previous point");
  }
  EXPECT_TRUE(m.positions.empty()); // nothing was appended
}

// Sampling at the extremes the settings allow: 64 sides, 64 starting samples per segment and
// a tangent turn of at most 0.001 degrees along a helix of three turns (over a million
// samples). A tuft or a hairstyle beyond kMaxHairTriangles is refused before its mesh is
// allocated, with the reason.
TuftGeometry helixTuft(int id) {
  TuftGeometry t;
  t.id = id;
  t.controlPoints = helix();
  t.maxDiameter = 0.5;
  return t;
}

SweepOptions extremeSampling(double maxAngleDegrees) {
  SweepOptions o;
  o.sides = 64;
  o.minSamplesPerSegment = 64;
  o.maxDepth = 12;
  o.maxAngleDegrees = maxAngleDegrees;
  return o;
}

TEST(Sweep, OneTuftBeyondTheTriangleLimitIsRefused) {
  HairMesh m;
  try {
    sweepTuft(helixTuft(4), kH, 1.0, extremeSampling(0.001), m);
    FAIL();
  } catch (const LimitExceeded& e) { // an InvalidInput the budget can tell apart
    EXPECT_STREQ(e.what(),
                 "tuft 4: the sampling settings (settings.sides, settings.sampling) would make "
                 "more than 50000000 triangles, at most 50000000 are allowed");
  }
  EXPECT_TRUE(m.positions.empty());
}

TEST(Sweep, AHairstyleBeyondTheTriangleLimitIsRefusedBeforeItsMesh) {
  // Each tuft alone is within the limit, three are not.
  const SweepOptions o = extremeSampling(0.006);
  const TuftGeometry t = helixTuft(1);
  const std::size_t samples =
      sampleStroke(makeStroke(t.controlPoints, kH, 1.0), t.profile, t.maxDiameter, t.peak, o)
          .size();
  const std::size_t each = 2 * (samples - 2) * 64; // rings of 64 sides between the two apexes
  ASSERT_LT(each, kMaxHairTriangles);
  ASSERT_GT(3 * each, kMaxHairTriangles);
  HairMesh m;
  try {
    sweepHairstyle({helixTuft(1), helixTuft(2), helixTuft(3)}, kH, 1.0, o, m);
    FAIL();
  } catch (const LimitExceeded& e) { // an InvalidInput the budget can tell apart
    EXPECT_EQ(std::string(e.what()),
              "the hairstyle would have " + std::to_string(3 * each) +
                  " triangles (settings.sides, settings.sampling), at most 50000000 are allowed");
  }
  EXPECT_TRUE(m.positions.empty());
  EXPECT_TRUE(m.tufts.empty());
}
