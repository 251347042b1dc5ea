#pragma once
// Internal to libtuft: what the sweep does for a tuft whose style is not the plain round,
// straight tube (docs/styles.md). The sweep samples the stroke as always, hands the samples
// here (sweep.cpp), and writes the rings of a styled tuft with writeStyledRing
// (sweep_tube.cpp); a plain tuft never comes here, so its mesh stays exactly what it was.

#include "tuft/cross_section.h"
#include "tuft/profile.h"
#include "tuft/stroke.h"
#include "tuft/style.h"
#include "tuft/sweep.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace tuft::detail {

// The style of one tuft and what its samples need of the profile.
struct StyleInput {
  const TuftStyle& style;
  ProfileShape profile;
  const std::vector<double>& curve; // profile curve values (ProfileShape::Curve)
  double maxDiameter;               // D
  double peak;                      // p'
  Vec3 away;                        // S_1 - H: the first frame's normal
};

// What a styled tuft's rings need beyond the samples.
struct StyledPlan {
  bool active = false;           // false: the plain path (round, no twist, no curl)
  CrossSectionRing ring;         // the unit cross-section
  std::vector<double> twist;     // turn of the cross-section at each sample (radians)
  std::vector<double> twistRate; // its derivative along the swept centre line, per unit length
  double curlAmplitude = 0;      // the amplitude used (world units), after the limits
  double curlRamp = 0;           // the envelope's ramp used (curlRamp, or longer)
};

// Prepares a styled tuft: adds samples where the twist or the curl's phase would turn by
// more than options.maxAngleDegrees between two of them (at most kMaxStyleSamples in all),
// moves the samples of the curled part onto the curled centre line (in the rotation-minimising
// frame of the stroke, started at the root with the normal `away`) with its tangents and the
// radius slope per unit of its length, and fills `plan`. `root` is the index of the sample on
// S_1, kept up to date. Nothing is done for a plain style (plan.active stays false).
void styleSamples(const Stroke& stroke, const StyleInput& input, const SweepOptions& options,
                  std::vector<StrokeSample>& samples, std::size_t& root, StyledPlan& plan);

// Most samples a style may add to one tuft (a full twist of 3600 degrees at the default 6
// degrees per step needs 600).
constexpr std::size_t kMaxStyleSamples = 8192;

// Writes ring k of a styled tuft: positions sample.point + r (x' N + y' B) for the ring's
// points (x, y) turned by the twist, and the unit outward normals of the swept surface, tilted
// against the tangent by the radius slope and by the twist rate.
void writeStyledRing(const StyledPlan& plan, std::size_t k, const StrokeSample& sample,
                     const Frame& frame, glm::vec3* positions, glm::vec3* normals);

} // namespace tuft::detail
