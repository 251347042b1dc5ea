#pragma once
// Internal to libtuft: what the three files of the sweep (paper section 3; the steps are those
// of docs/architecture.md, "The sweep") share.
// - sweep_sampler.cpp: the adaptive samples of one stroke (sampleStroke);
// - sweep_tube.cpp: rotation-minimising frames, and the rings, apexes and triangles of one
//   planned tuft written into its range of the output arrays (the tube writer);
// - sweep.cpp: the checks, the plan of one tuft, and the driver that sizes the output once and
//   plans and writes the tufts of a hairstyle in parallel (tuft/parallel.h).
// Only per-tuft calls cross these files: the per-sample and per-vertex loops stay inside one
// translation unit each, so splitting them costs no inlining.

#include "styled_sweep.h"
#include "tuft/mesh.h"
#include "tuft/profile.h"
#include "tuft/stroke.h"
#include "tuft/sweep.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tuft::detail {

// Throws InvalidInput for options outside their documented ranges (tuft/sweep.h).
void checkSweepOptions(const SweepOptions& options);

// sampleStroke without the option check, into `out` (emptied first). Throws InvalidInput for a
// stroke without length and LimitExceeded for more samples than kMaxHairTriangles allows.
void sampleInto(const Stroke& stroke, ProfileShape profile, const std::vector<double>& curve,
                double maxDiameter, double peak, const SweepOptions& options,
                std::vector<StrokeSample>& out);

// What sweeping one tuft needs before anything is written: its samples. The frames are
// computed from them while the tuft is written, into a buffer each thread reuses, so that a
// hairstyle's frames never sit in memory all at once.
struct TuftPlan {
  std::vector<StrokeSample> samples;
  std::size_t root = 0;      //!< the first sample at or after S_1
  Vec3 away{0.0};            //!< S_1 - H
  detail::StyledPlan styled; //!< cross-section, twist and curl; inactive for a plain tuft
  std::uint32_t vertexCount = 0, triangleCount = 0;
};

// Per ring vertex j: the direction cos/sin of its angle and its texture coordinate u; and
// the vertex indices of the band of 2M triangles between ring 0 and ring 1, relative to
// ring 0's first vertex (band k is the same plus k M).
struct RingTables {
  std::vector<float> cos, sin; // single precision: the ring is computed in the output's floats
  std::vector<float> u;
  std::vector<std::uint32_t> band;
  explicit RingTables(int sides);
};

// Where one tuft's vertices and triangles are written: its part of every output array.
struct TuftArrays {
  glm::vec3* positions;
  glm::vec3* normals;
  glm::vec2* texCoords;
  float* radius;
  float* arcFraction;
  std::int32_t* vertexTuft;
  std::uint32_t* triangles; // three per triangle
  std::int32_t* triangleTuft;
};

inline TuftArrays arraysAt(HairMesh& m, std::uint32_t firstVertex, std::uint32_t firstTriangle) {
  return {m.positions.data() + firstVertex,
          m.normals.data() + firstVertex,
          m.texCoords.data() + firstVertex,
          m.radius.data() + firstVertex,
          m.arcFraction.data() + firstVertex,
          m.vertexTuft.data() + firstVertex,
          m.triangles.data() + 3 * std::size_t(firstTriangle),
          m.triangleTuft.data() + firstTriangle};
}

// Writes one planned tuft into `out`; its vertex indices count from firstVertex. `frames`
// is scratch space.
void writeTuft(const TuftGeometry& tuft, const TuftPlan& plan, const RingTables& tables,
               std::uint32_t firstVertex, const TuftArrays& out, std::vector<Frame>& frames);

} // namespace tuft::detail
