// The adaptive samples of a stroke (paper 3.1 and 3.2; docs/architecture.md, "The sweep",
// step 2): each Bezier segment starts with uniform pieces, and a piece is halved where the
// tangent turns too much or the diameter profile leaves its linear interpolation. This is the
// sampler's hot loop, compiled at -O3 (libtuft/CMakeLists.txt).

#include "bezier.h"
#include "sweep_internal.h"
#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <string>

namespace tuft {

namespace detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A sample while the sampler runs: s is the arc length from the start (not yet a fraction),
// and the profile diameter at s is remembered once computed (negative: not yet).
struct Node {
  double t = 0, s = 0, diameter = -1;
  Vec3 point{0.0}, tangent{0.0};
};

// Bisects the starting intervals of one stroke where the tangent turns too much or the
// diameter leaves its linear interpolation. Every interval lies inside one Bezier segment,
// so points, tangents and arc lengths are evaluated on that segment directly, with the
// formulas of strokePoint, strokeTangent and strokeLength (the same values to rounding: the
// local parameter comes from a reciprocal here); and the arc length of every piece is
// integrated once (a piece's end is known from its parent's split).
class Sampler {
public:
  Sampler(const Stroke& stroke, ProfileShape profile, const std::vector<double>& curve,
          double maxDiameter, double peak, double length, const SweepOptions& options,
          std::vector<StrokeSample>& out)
      : stroke_(stroke), profile_(profile), curve_(curve), maxDiameter_(maxDiameter), peak_(peak),
        perLength_(1.0 / length), cosMaxAngle_(std::cos(options.maxAngleDegrees * kPi / 180.0)),
        diameterTolerance_(options.radiusTolerance * maxDiameter), maxDepth_(options.maxDepth),
        maxSamples_(kMaxHairTriangles / (2 * static_cast<std::size_t>(options.sides)) + 2),
        out_(out) {}

  void run(int minSamplesPerSegment) {
    push(knotNode(stroke_.parameterBegin()));
    for (std::size_t i = 0; i < stroke_.segments.size(); ++i) {
      segment_ = &stroke_.segments[i];
      squaredSpeed_ = detail::squaredSpeed(*segment_);
      t0_ = stroke_.knots[i];
      t1_ = stroke_.knots[i + 1];
      span_ = t1_ - t0_;
      perSpan_ = 1.0 / span_;
      for (int k = 1; k <= minSamplesPerSegment; ++k) {
        const double t = k == minSamplesPerSegment ? t1_ : t0_ + span_ * k / minSamplesPerSegment;
        // Interior starting samples lie inside the segment; the one on the knot is evaluated
        // the way strokeTangent does there (on the next segment).
        Node a = last_; // push() moves last_ on while a is in use
        Node b = k == minSamplesPerSegment ? knotNode(t) : node(t);
        refine(a, b, 0);
      }
    }
  }

private:
  // Products with reciprocals: these sit on the chain of dependent steps the sampler is.
  double u(double t) const { return (t - t0_) * perSpan_; }

  // Arc length between ta <= tb of the current segment (strokeLength's value, to rounding).
  double length(double ta, double tb) const {
    return detail::segmentLength(squaredSpeed_, u(ta), u(tb));
  }

  Node segmentNode(double t) const {
    Node n;
    n.t = t;
    const double local = u(t);
    n.point = detail::bezierPoint(*segment_, local);
    n.tangent = glm::normalize(detail::bezierDerivative(*segment_, local)); // span_ > 0
    return n;
  }

  // A sample inside the current segment, or on its end knot.
  Node node(double t) const { return t < t1_ ? segmentNode(t) : knotNode(t); }

  Node knotNode(double t) const {
    Node n;
    n.t = t;
    n.point = strokePoint(stroke_, t);
    n.tangent = strokeTangent(stroke_, t);
    return n;
  }

  // The profile at arc fraction x; the curve's branch is the only addition to the paper's.
  double diameterAt(double x) const {
    return profile_ == ProfileShape::Curve ? curveDiameter(curve_, x, maxDiameter_)
                                           : profileDiameter(profile_, x, maxDiameter_, peak_);
  }

  double diameter(Node& n) const {
    if (n.diameter < 0.0) n.diameter = diameterAt(n.s * perLength_);
    return n.diameter;
  }

  void push(const Node& n) {
    // The sampling settings allow up to 2^12 pieces per starting interval: bounded here so
    // that the samples, and the mesh made of them, stay within kMaxHairTriangles.
    if (out_.size() >= maxSamples_)
      throw LimitExceeded("the sampling settings (settings.sides, settings.sampling) would make "
                          "more than " +
                          std::to_string(kMaxHairTriangles) + " triangles, at most " +
                          std::to_string(kMaxHairTriangles) + " are allowed");
    last_ = n;
    StrokeSample sample;
    sample.t = n.t;
    sample.s = n.s;
    sample.point = n.point;
    sample.tangent = n.tangent;
    out_.push_back(sample);
  }

  // Depth-first bisection of [a, b]; appends the samples after a, up to and including b.
  // A starting sample b (depth 0) gets its arc length here, as the lengths of the two halves
  // (which a split needs anyway); below, its parent's split set it.
  void refine(Node& a, Node b, int depth) {
    const double mid = 0.5 * (a.t + b.t);
    double toMid = -1.0, fromMid = -1.0; // the lengths of the two halves, once known
    if (depth == 0) {
      toMid = length(a.t, mid);
      fromMid = length(mid, b.t);
      b.s = a.s + (toMid + fromMid);
      b.diameter = -1.0;
    }
    if (depth < maxDepth_) {
      const bool bends = glm::dot(a.tangent, b.tangent) < cosMaxAngle_;
      if (toMid < 0.0) toMid = length(a.t, mid);
      double midDiameter = -1.0;
      bool widthChanges = false;
      if (!bends) {
        midDiameter = diameterAt((a.s + toMid) * perLength_);
        widthChanges =
            std::abs(midDiameter - 0.5 * (diameter(a) + diameter(b))) > diameterTolerance_;
      }
      if (bends || widthChanges) {
        Node m = node(mid);
        m.s = a.s + toMid;
        m.diameter = midDiameter;
        refine(a, m, depth + 1);
        b.s = m.s + (fromMid < 0.0 ? length(mid, b.t) : fromMid);
        b.diameter = -1.0;
        refine(m, b, depth + 1);
        return;
      }
    }
    push(b);
  }

  const Stroke& stroke_;
  ProfileShape profile_;
  const std::vector<double>& curve_;
  double maxDiameter_, peak_, perLength_, cosMaxAngle_, diameterTolerance_;
  int maxDepth_;
  std::size_t maxSamples_;
  std::vector<StrokeSample>& out_;
  const std::array<Vec3, 4>* segment_ = nullptr;
  std::array<double, 5> squaredSpeed_{};
  double t0_ = 0, t1_ = 0, span_ = 1, perSpan_ = 1;
  Node last_;
};

} // namespace

void sampleInto(const Stroke& stroke, ProfileShape profile, const std::vector<double>& curve,
                double maxDiameter, double peak, const SweepOptions& options,
                std::vector<StrokeSample>& out) {
  const double length = strokeLength(stroke);
  if (!(length > 0.0) || !std::isfinite(length)) throw InvalidInput("the stroke has no length");
  out.clear();
  out.reserve(stroke.segments.size() * options.minSamplesPerSegment * 4 + 2);
  Sampler(stroke, profile, curve, maxDiameter, peak, length, options, out)
      .run(options.minSamplesPerSegment);
  // Arc length fractions from the accumulated lengths (exactly 0 and 1 at the ends), then the
  // profile at each.
  const double total = out.back().s;
  const double slopeScale = 0.5 / total; // d(radius)/dl = (dD/ds) / 2 / L
  const double perTotal = 1.0 / total;
  for (StrokeSample& sample : out) {
    sample.s = sample.s * perTotal;
    const ProfileValue value = profileValue(profile, curve, sample.s, maxDiameter, peak);
    sample.radius = 0.5 * value.diameter;
    sample.radiusSlope = slopeScale * value.slope;
  }
  out.front().s = 0.0;
  out.back().s = 1.0;
  out.front().radius = out.back().radius = 0.0;
}

} // namespace detail

std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       double maxDiameter, double peak,
                                       const SweepOptions& options) {
  detail::checkSweepOptions(options);
  std::vector<StrokeSample> out;
  detail::sampleInto(stroke, profile, {}, maxDiameter, peak, options, out);
  return out;
}

std::vector<StrokeSample> sampleStroke(const Stroke& stroke, ProfileShape profile,
                                       const std::vector<double>& curve, double maxDiameter,
                                       double peak, const SweepOptions& options) {
  detail::checkSweepOptions(options);
  std::vector<StrokeSample> out;
  detail::sampleInto(stroke, profile, curve, maxDiameter, peak, options, out);
  return out;
}

} // namespace tuft
