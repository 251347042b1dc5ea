// The sweep of styled tufts: extra samples for twist and curl, the curled centre line, and
// rings of any cross-section (docs/styles.md).

#include "styled_sweep.h"

#include "tuft/curl.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tuft::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
//! The curl never moves the centre line further than this fraction of the stroke's own radius
//! of curvature towards its centre of curvature, so that the curled line cannot turn back.
constexpr double kCurvatureReach = 0.5;
//! The curled centre line may bend at most this much relative to the ring's reach between two
//! samples (1 folds the inside of the bend onto itself).
constexpr double kFoldLimit = 0.8;
//! Tries of the curl (longer ramps, then lower amplitudes) before the tuft is left uncurled.
constexpr int kMaxCurlAttempts = 16;

// Curvature vector dT/dl of the stroke at parameter t, from the Bezier segment's derivatives.
Vec3 curvatureAt(const Stroke& stroke, double t) {
  const std::size_t i = segmentAt(stroke, t);
  const std::array<Vec3, 4>& b = stroke.segments[i];
  const double span = stroke.knots[i + 1] - stroke.knots[i];
  const double u = std::clamp((t - stroke.knots[i]) / span, 0.0, 1.0);
  const Vec3 first = strokeDerivative(stroke, t);
  const Vec3 second =
      (6.0 * (1.0 - u) * (b[2] - 2.0 * b[1] + b[0]) + 6.0 * u * (b[3] - 2.0 * b[2] + b[1])) /
      (span * span);
  const double speed2 = glm::dot(first, first);
  if (!(speed2 > 0.0)) return Vec3(0.0);
  const Vec3 tangent = first / std::sqrt(speed2);
  return (second - glm::dot(second, tangent) * tangent) / speed2;
}

// A sample at arc fraction s (length = s L along the stroke).
StrokeSample sampleAt(const Stroke& stroke, const StyleInput& in, double s, double length) {
  StrokeSample sample;
  sample.t = parameterAtLength(stroke, s * length);
  sample.s = s;
  sample.point = strokePoint(stroke, sample.t);
  sample.tangent = strokeTangent(stroke, sample.t);
  sample.radius = 0.5 * profileDiameter(in.profile, in.curve, s, in.maxDiameter, in.peak);
  sample.radiusSlope =
      0.5 / length * profileSlope(in.profile, in.curve, s, in.maxDiameter, in.peak);
  return sample;
}

// Fraction u along the curled part for arc fraction s, clamped into [0, 1].
double curlFraction(double s, double curlFrom) {
  return std::clamp((s - curlFrom) / (1.0 - curlFrom), 0.0, 1.0);
}

// Whether the curled samples bend too tightly for the tube anywhere in the curled part: the
// turn of the tangent between two samples over their distance, times the larger ring's reach,
// above kFoldLimit, where the stroke itself (`base`) did not already bend that much.
bool folds(const std::vector<StrokeSample>& curled, const std::vector<StrokeSample>& base,
           std::size_t from, double reach) {
  const auto bendTimesReach = [&](const std::vector<StrokeSample>& v, std::size_t k) {
    const double turn = std::acos(std::clamp(glm::dot(v[k].tangent, v[k + 1].tangent), -1.0, 1.0));
    const double distance = glm::length(v[k + 1].point - v[k].point);
    const double r = reach * std::max(v[k].radius, v[k + 1].radius);
    return distance > 0.0 ? turn / distance * r : (turn > 0.0 ? 1e300 : 0.0);
  };
  for (std::size_t k = from; k + 1 < curled.size(); ++k) {
    const double bend = bendTimesReach(curled, k);
    if (bend > kFoldLimit && bend > 1.01 * bendTimesReach(base, k)) return true;
  }
  return false;
}

// Moves the samples after curlFrom onto the curled centre line. The amplitude starts at what
// safeCurlAmplitude allows for the curl's own shape and the ramp at curlRamp; then, while the
// curled line still bends too tightly somewhere (the stroke's own bending adds to the curl's),
// the ramp is lengthened up to the whole curl and then the amplitude lowered.
void applyCurl(const Stroke& stroke, const StyleInput& in, double length, double curlFrom,
               std::vector<StrokeSample>& samples, std::size_t root, StyledPlan& plan,
               std::vector<double>& stretch) {
  const Curl& c = in.style.curl;
  const std::size_t n = samples.size();
  std::vector<Vec3> points(n - root), tangents(n - root);
  for (std::size_t k = root; k < n; ++k) {
    points[k - root] = samples[k].point;
    tangents[k - root] = samples[k].tangent;
  }
  const std::vector<Frame> frames = rotationMinimizingFrames(points, tangents, in.away);
  // How far the surface reaches from the centre line in the curled part, and how much the
  // stroke itself bends there: both limit the amplitude.
  double widest = 0.0, bend = 0.0;
  std::size_t first = n;
  std::vector<Vec3> curvature(n - root, Vec3(0.0));
  for (std::size_t k = root; k < n; ++k) {
    if (!(samples[k].s > curlFrom)) continue;
    first = std::min(first, k);
    widest = std::max(widest, samples[k].radius);
    curvature[k - root] = curvatureAt(stroke, samples[k].t);
    bend = std::max(bend, glm::length(curvature[k - root]));
  }
  if (first == n) return;
  const double curledLength = length * (1.0 - curlFrom);
  const double reach = widest * plan.ring.reach;
  double amplitude = safeCurlAmplitude(c, c.amplitude * in.maxDiameter, curledLength, reach);
  if (bend > 0.0) amplitude = std::min(amplitude, kCurvatureReach / bend);
  double ramp = curlRamp(c, amplitude, curledLength, reach);

  const std::vector<StrokeSample> base = samples;
  std::vector<double> baseStretch = stretch;
  for (int attempt = 0;; ++attempt) {
    for (std::size_t k = first; k < n; ++k) {
      StrokeSample& sample = samples[k];
      const double u = curlFraction(base[k].s, curlFrom);
      const Frame& f = frames[k - root];
      const Vec2 offset = curlOffset(c, u, amplitude, ramp);
      const Vec2 rate = curlOffsetDerivative(c, u, amplitude, ramp) / curledLength; // per length
      // d/dl (P + x N + y B) with the rotation-minimising frame's N' = -(k.N) T, B' = -(k.B) T.
      const Vec3& kappa = curvature[k - root];
      const Vec3 velocity = f.tangent * (1.0 - offset.x * glm::dot(kappa, f.normal) -
                                         offset.y * glm::dot(kappa, f.binormal)) +
                            rate.x * f.normal + rate.y * f.binormal;
      sample.point = base[k].point + offset.x * f.normal + offset.y * f.binormal;
      stretch[k] = glm::length(velocity);
      sample.tangent = velocity / stretch[k];
      sample.radiusSlope = base[k].radiusSlope / stretch[k]; // per unit length of the curled line
    }
    if (!folds(samples, base, first - 1, plan.ring.reach)) break;
    if (attempt >= kMaxCurlAttempts) { // give up curling rather than fold the tuft
      samples = base;
      stretch = baseStretch;
      amplitude = 0.0;
      break;
    }
    // A longer ramp first; then a wide spiral becomes a narrow one; then lower.
    const double narrow = narrowCurlLimit(c, curledLength, reach);
    if (ramp < 1.0)
      ramp = std::min(1.0, 2.0 * ramp);
    else if (amplitude > narrow)
      amplitude = narrow;
    else
      amplitude *= 0.7;
  }
  plan.curlAmplitude = amplitude;
  plan.curlRamp = ramp;
}

} // namespace

void styleSamples(const Stroke& stroke, const StyleInput& in, const SweepOptions& options,
                  std::vector<StrokeSample>& samples, std::size_t& root, StyledPlan& plan) {
  plan = StyledPlan{};
  const TuftStyle& style = in.style;
  if (style.plain()) return;
  plan.active = true;
  const double length = strokeLength(stroke);
  const double rootFraction = samples[root].s;
  const Curl& curl = style.curl;
  const bool curled = curl.active();
  const double curlFrom = rootFraction + curl.start * (1.0 - rootFraction);
  plan.ring = crossSectionRing(style.shape, style.flatness, options.sides);

  // 1. More samples where the cross-section turns or the curl's phase advances fast: the
  // angle per step is at most maxAngleDegrees (or the whole turn over kMaxStyleSamples).
  const auto turnAt = [&](double s) { return twistAngle(style, s, rootFraction); };
  const double curlTurn = curled ? 2.0 * kPi * std::abs(curl.turns) : 0.0;
  const double totalTurn = std::abs(twistAngle(style, 1.0, rootFraction)) + 2.0 * curlTurn;
  const double step =
      std::max(options.maxAngleDegrees * kPi / 180.0, totalTurn / double(kMaxStyleSamples));
  std::vector<StrokeSample> refined;
  refined.reserve(samples.size() + std::size_t(totalTurn / step) + 2);
  std::size_t newRoot = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k == root) newRoot = refined.size();
    refined.push_back(samples[k]);
    if (k + 1 == samples.size()) break;
    const double s0 = samples[k].s, s1 = samples[k + 1].s;
    const double twistStep = std::abs(turnAt(s1) - turnAt(s0));
    // The phase advances with the envelope, at most twice its mean rate (a ramp over the
    // whole curl).
    const double curlStep =
        curled ? 2.0 * curlTurn * (curlFraction(s1, curlFrom) - curlFraction(s0, curlFrom)) : 0.0;
    const auto pieces = std::size_t(std::ceil(std::max(twistStep, curlStep) / step - 1e-9));
    for (std::size_t i = 1; i < pieces; ++i)
      refined.push_back(sampleAt(stroke, in, s0 + (s1 - s0) * double(i) / double(pieces), length));
  }
  samples.swap(refined);
  root = newRoot;

  const std::size_t n = samples.size();
  std::vector<double> stretch(n, 1.0);

  // 2. The curl, in the rotation-minimising frame of the stroke from the root on.
  if (curled) applyCurl(stroke, in, length, curlFrom, samples, root, plan, stretch);

  // 3. The twist at every sample, and its rate along the swept line.
  plan.twist.resize(n);
  plan.twistRate.resize(n);
  const double rate = style.twist * (kPi / 180.0) / std::max(1e-300, (1.0 - rootFraction) * length);
  for (std::size_t k = 0; k < n; ++k) {
    plan.twist[k] = twistAngle(style, samples[k].s, rootFraction);
    plan.twistRate[k] = samples[k].s > rootFraction ? rate / stretch[k] : 0.0;
  }
}

void writeStyledRing(const StyledPlan& plan, std::size_t k, const StrokeSample& sample,
                     const Frame& frame, glm::vec3* positions, glm::vec3* normals) {
  const double c = std::cos(plan.twist[k]), s = std::sin(plan.twist[k]);
  // The frame turned by the twist about the tangent (from N towards B).
  const Vec3 n = c * frame.normal + s * frame.binormal;
  const Vec3 b = -s * frame.normal + c * frame.binormal;
  const double r = sample.radius, slope = sample.radiusSlope, turn = plan.twistRate[k];
  const std::size_t m = plan.ring.points.size();
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 p = plan.ring.points[j], q = plan.ring.normals[j];
    positions[j] = glm::vec3(sample.point + r * (p.x * n + p.y * b));
    // The surface P + r R(twist) p has d/dl = T + r' R p + r twist' R J p (J: a quarter turn),
    // so the normal R q is tilted by -(r' p.q + r twist' (J p).q) T to be perpendicular to it.
    const double tilt = slope * glm::dot(p, q) + r * turn * (p.x * q.y - p.y * q.x);
    normals[j] = glm::vec3(glm::normalize(q.x * n + q.y * b - tilt * frame.tangent));
  }
}

} // namespace tuft::detail
