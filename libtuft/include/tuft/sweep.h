#pragma once
//! \file sweep.h
//! The tuft's surface (docs/method.md): the stroke swept into a variable-radius tube. Samples are
//! placed adaptively along the stroke (more where it bends or where the radius changes fast),
//! each sample carries a ring of `sides` vertices oriented by a rotation-minimising frame
//! (double reflection, Wang et al. 2008), and both ends close on single apex vertices.

#include "tuft/mesh.h"
#include "tuft/profile.h"
#include "tuft/stroke.h"
#include "tuft/style.h"
#include "tuft/types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tuft {

//! The most triangles one sweep makes (one tuft or a whole hairstyle): about 2 GB of mesh
//! arrays, 40 times the densest sample hairstyle. It also keeps every index and count within
//! 32 bits. sampleStroke, sweepTuft and sweepHairstyle throw InvalidInput beyond it, before
//! the mesh is allocated.
constexpr std::size_t kMaxHairTriangles = 50'000'000;

//! How finely tufts are swept.
struct SweepOptions {
  int sides = 12;               //!< ring vertices (3..64)
  double maxAngleDegrees = 6.0; //!< largest turn of the tangent between two samples
  double radiusTolerance =
      0.02; //!< largest deviation of the radius from linear between samples, relative to D
  int minSamplesPerSegment = 4; //!< uniform start before adaptive refinement, per Bezier segment
  int maxDepth = 6; //!< refinements of one starting interval (2^maxDepth pieces at most)
  int threads = 0;  //!< worker threads for a hairstyle; 0 = all hardware threads
};

//! The fewest triangles the sweep can make of a tuft of `controlPoints` control points with
//! these options, from the counts alone: its n segments (P_0 included, paper section 3.1) start
//! with minSamplesPerSegment samples each, refinement and styles only add samples, and every
//! ring of `sides` vertices between the two apexes adds 2 sides triangles. It lets a count be
//! checked against kMaxHairTriangles before any tuft is generated or sampled
//! (docs/reliability.md, "Limits"). 0 for fewer than 2 control points (not a tuft).
std::uint64_t minimumTuftTriangles(std::size_t controlPoints, const SweepOptions& options);

//! Everything the sweep needs to know of one tuft, in world units.
struct TuftGeometry {
  std::int32_t id = 0;                         //!< written to the TuftId arrays
  std::vector<Vec3> controlPoints;             //!< S_1..S_n
  double maxDiameter = 1.0;                    //!< D (world units)
  double peak = 0.5;                           //!< p' in [0.01, 0.99]
  ProfileShape profile = ProfileShape::Smooth; //!< rise and fall of the diameter
  Color color;                                 //!< per-tuft colour
  std::vector<double> profileCurve;            //!< values of ProfileShape::Curve (profile.h)
  TuftStyle style;                             //!< cross-section, twist and curl (style.h)
};

//! One sample along a stroke.
struct StrokeSample {
  double t = 0;           //!< curve parameter
  double s = 0;           //!< arc-length fraction in [0, 1]
  Vec3 point{0.0};        //!< position
  Vec3 tangent{0.0};      //!< unit tangent
  double radius = 0;      //!< tube radius (diameter / 2)
  double radiusSlope = 0; //!< d(radius)/d(arc length)
};

//! An orthonormal frame along the curve: tangent, normal, binormal (right-handed).
struct Frame {
  Vec3 tangent{0, 0, 1};
  Vec3 normal{1, 0, 0};
  Vec3 binormal{0, 1, 0};
};

//! Adaptive samples of a stroke from t_begin (s = 0) to t_end (s = 1), with the radius of
//! the profile at each. The first and last samples have radius 0.
std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       double maxDiameter, double peak,
                                       const SweepOptions& options = {});

//! sampleStroke for any profile: ProfileShape::Curve reads `curve` (profile.h).
std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       const std::vector<double>& curve, double maxDiameter,
                                       double peak, const SweepOptions& options = {});

//! Rotation-minimising frames at the given points and unit tangents, by the double
//! reflection method; the first normal is `firstNormal` made perpendicular to the first
//! tangent (any perpendicular when it is parallel to it).
std::vector<Frame> rotationMinimizingFrames(const std::vector<Vec3>& points,
                                            const std::vector<Vec3>& tangents,
                                            const Vec3& firstNormal);

//! Appends the swept mesh of one tuft to `out`. `headCenter` is H (the root is buried
//! towards it, and the first frame's normal points away from it); `f` is the burying
//! distance. A tuft with a style (docs/styles.md) gets its cross-section, twist and curl; a
//! plain one (round, no twist, no curl) the paper's tube, exactly as before styles existed.
void sweepTuft(const TuftGeometry& tuft, const Vec3& headCenter, double f,
               const SweepOptions& options, HairMesh& out);

//! The curl amplitude, in units of D like Curl::amplitude, that sweeping `tuft` uses: the one
//! asked for, or less when that would fold the tube (docs/styles.md, "Too tight a curl"), so
//! that an editor can say so next to the value. 0 for a tuft without a curl. Throws like
//! sweepTuft for a tuft it cannot sweep.
double sweptCurlAmplitude(const TuftGeometry& tuft, const Vec3& headCenter, double f,
                          const SweepOptions& options = {});

//! Sweeps every tuft into one mesh, in order, in parallel (options.threads). `out` is
//! cleared first; its allocations are reused.
void sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                    const SweepOptions& options, HairMesh& out);

//! Convenience: sweepHairstyle into a new mesh.
HairMesh sweepHairstyle(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                        const SweepOptions& options = {});

} // namespace tuft
