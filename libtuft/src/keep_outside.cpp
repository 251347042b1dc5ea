//! \file keep_outside.cpp
//! Keeping a stroke outside the head (tuft/keep_outside.h, docs/method.md).

#include "tuft/keep_outside.h"

#include "tuft/error.h"
#include "tuft/parallel.h"
#include "tuft/stroke.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace tuft {

namespace {

// The shortest chord keepOutside makes between two points (world units).
constexpr double kLeastChord = 1e-6;

bool finite(const Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// A unit vector along `v`, or none when `v` has no direction (zero, or not finite).
std::optional<Vec3> direction(const Vec3& v) {
  const double length = glm::length(v);
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  const Vec3 unit = v / length;
  return finite(unit) ? std::optional<Vec3>(unit) : std::nullopt;
}

// `p` moved out along the head's normal until it lies `need` outside the head (a few steps,
// since on a curved or folded surface one step along the normal may fall short). Where the
// surface gives no direction (a pseudo-normal that cancels on a fold, a point on the surface
// itself), the way out is away from H; where even that has none, `p` stays where it is: the
// result is always finite.
Vec3 pushOut(const HeadSurface& head, Vec3 p, double need) {
  for (int step = 0; step < 4; ++step) {
    const NearestSurfacePoint nearest = head.nearest(p);
    if (nearest.signedDistance >= need) return p;
    // Off the surface, the direction from the nearest point is the distance field's own
    // gradient; on it, the pseudo-normal says which way is out.
    std::optional<Vec3> out;
    if (finite(nearest.normal) && glm::length(nearest.normal) > 0.5) out = nearest.normal;
    const Vec3 d = p - nearest.point;
    const double length = glm::length(d);
    if (length > 1e-9 * (1.0 + need) && std::isfinite(length))
      out = (nearest.signedDistance < 0 ? -1.0 : 1.0) * d / length;
    if (!out) out = direction(nearest.point - head.center());
    if (!out) return p;
    const Vec3 moved = nearest.point + need * *out;
    if (!finite(moved)) return p;
    p = moved;
  }
  return p;
}

// The margin in force at arc length `a` from S_1 of a stroke whose part after the root is
// `length` long: a smoothstep from 0 at the root to the margin at rampLength, plus the
// spiral's reach once the curl has started, grown in as smoothly as the curl's own envelope
// (a quarter turn, curl.h) or over twice the reach, whichever is longer. It depends on the
// curve alone, not on where its points are, so that keeping a stroke outside twice changes
// nothing the second time.
double clearanceAt(double a, double length, const KeepOutsideOptions& options) {
  const auto smoothstep = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  const double ramp = options.rampMargins * options.margin;
  const double margin = (ramp > 0 ? smoothstep(a / ramp) : 1.0) * options.margin;
  double curl = 0;
  if (options.curlReach > 0 && length > 0) {
    const double start = options.curlStart * length;
    const double quarterTurn = (length - start) / (4.0 * std::max(options.curlTurns, 0.25));
    curl = options.curlReach *
           smoothstep((a - start) / std::max(quarterTurn, 2.0 * options.curlReach));
  }
  return margin + curl;
}

} // namespace

std::vector<Vec3> keepOutside(const std::vector<Vec3>& points, const HeadSurface& head, double f,
                              const KeepOutsideOptions& options) {
  if (!(options.margin >= 0 && options.margin <= kMaxOutsideMargin))
    throw InvalidInput("keep outside: margin " + std::to_string(options.margin) +
                       " is outside 0..10");
  if (points.size() < 2) throw InvalidInput("keep outside: a stroke needs at least 2 points");
  const Vec3& center = head.center();
  // A deficit of less than a quarter of the margin is left alone: the curve between two
  // points the margin out sags towards a convex scalp, and chasing that would only add points.
  // Added points go out by an eighth more, so that the curve through them does not sag back.
  const double tolerance = std::max(0.25 * options.margin, 1e-4);
  const std::size_t most = std::min(kMaxControlPoints, points.size() + options.maxAddedPoints);

  // The control points after the root, pushed out where they are too close (arc lengths of
  // the control polygon stand for the curve's here).
  std::vector<Vec3> result = {points.front()};
  result.reserve(points.size());
  double polygon = 0;
  for (std::size_t i = 1; i < points.size(); ++i) polygon += glm::length(points[i] - points[i - 1]);
  double along = 0;
  bool previousMoved = false;
  for (std::size_t i = 1; i < points.size(); ++i) {
    along += glm::length(points[i] - points[i - 1]);
    const double need = clearanceAt(along, polygon, options);
    Vec3 p = points[i];
    bool moved = false;
    if (head.nearest(p).signedDistance < need - tolerance) {
      p = pushOut(head, p, need);
      moved = true;
    }
    // Two points pushed out to (nearly) the same place, below a fold or on one normal line,
    // would leave a chord of no length, which no curve goes through: they are one point of
    // the stroke then. (Points as drawn that coincide are left for makeStroke to refuse.)
    if ((moved || previousMoved) && !(glm::length(p - result.back()) > kLeastChord)) {
      if (result.size() >= 2) continue;
      p = points[i]; // the root and this point are all there is: it stays as drawn
      moved = false;
    }
    result.push_back(p);
    previousMoved = moved;
  }

  // The curve between them: where it dips below the margin, a point at its deepest sample.
  // A spiral's reach is not met that way: points added for it would bend the stroke, and a
  // bent stroke takes a smaller curl (the fold limit of docs/styles.md). Where the curve
  // clears the margin but not the margin and the reach, the two control points around the
  // dip are lifted further out along the normal instead, which moves the stroke away from
  // the head without bending it.
  KeepOutsideOptions alongTheCurve = options;
  alongTheCurve.curlReach = 0;
  const int samples = std::max(options.samplesPerSegment, 2);
  struct Dip {
    std::size_t segment = 0;
    double deficit = 0;
    Vec3 point{0.0};
    double need = 0;
  };
  // The deepest dip of each segment of the curve through `result` below the clearance of
  // `clearance`, deeper than the tolerance.
  const auto findDips = [&](const KeepOutsideOptions& clearance) {
    const Stroke stroke = makeStroke(result, center, f);
    // Arc lengths from S_1 by the samples' chords: segment k of the stroke runs from
    // P_k to P_{k+1}, P_0 the buried root, so the part after the root is segments 1.. .
    std::vector<Dip> dips;
    std::vector<Vec3> curve;
    std::vector<std::size_t> segmentOf;
    for (std::size_t k = 1; k < stroke.segments.size(); ++k) {
      const double t0 = stroke.knots[k], t1 = stroke.knots[k + 1];
      for (int j = 1; j < samples; ++j) {
        curve.push_back(strokePoint(stroke, t0 + (t1 - t0) * j / samples));
        segmentOf.push_back(k);
      }
      curve.push_back(stroke.points[k + 1]);
      segmentOf.push_back(k);
    }
    double length = 0;
    std::vector<double> arc(curve.size());
    Vec3 previous = stroke.points[1];
    for (std::size_t i = 0; i < curve.size(); ++i) {
      length += glm::length(curve[i] - previous);
      arc[i] = length;
      previous = curve[i];
    }
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const double need = clearanceAt(arc[i], length, clearance);
      const double deficit = need - head.nearest(curve[i]).signedDistance;
      if (!(deficit > tolerance)) continue;
      const std::size_t k = segmentOf[i];
      if (dips.empty() || dips.back().segment != k)
        dips.push_back({k, deficit, curve[i], need});
      else if (deficit > dips.back().deficit)
        dips.back() = {k, deficit, curve[i], need};
    }
    return dips;
  };
  for (int pass = 0; pass < options.passes; ++pass) {
    const std::vector<Dip> dips = findDips(alongTheCurve);
    if (dips.empty()) break;
    // Inserted from the last segment back, so that the earlier indices stay valid. Segment k
    // ends at stroke point k + 1, which is result[k].
    bool added = false;
    for (auto dip = dips.rbegin(); dip != dips.rend(); ++dip) {
      if (result.size() >= most) break;
      const Vec3 point = pushOut(head, dip->point, dip->need + 0.5 * tolerance);
      const std::size_t at = dip->segment; // between result[at - 1] and result[at]
      if (!(glm::length(point - result[at - 1]) > kLeastChord) ||
          !(glm::length(point - result[at]) > kLeastChord))
        continue;
      result.insert(result.begin() + static_cast<std::ptrdiff_t>(at), point);
      added = true;
    }
    if (!added) break;
  }
  if (options.curlReach > 0) {
    for (int pass = 0; pass < 2 * options.passes; ++pass) {
      const std::vector<Dip> dips = findDips(options);
      if (dips.empty()) break;
      // How far each control point goes out: the deepest dip of the segments on either side
      // of it (the root S_1 stays).
      std::vector<double> lift(result.size(), 0.0);
      for (const Dip& dip : dips) {
        const std::size_t at = dip.segment; // between result[at - 1] and result[at]
        if (at >= 2) lift[at - 1] = std::max(lift[at - 1], dip.deficit);
        lift[at] = std::max(lift[at], dip.deficit);
      }
      bool lifted = false;
      for (std::size_t i = 1; i < result.size(); ++i) {
        if (!(lift[i] > 0)) continue;
        const double now = head.nearest(result[i]).signedDistance;
        const Vec3 p = pushOut(head, result[i], now + lift[i] + 0.5 * tolerance);
        if (!(glm::length(p - result[i - 1]) > kLeastChord)) continue;
        lifted = lifted || p != result[i];
        result[i] = p;
      }
      if (!lifted) break;
    }
  }
  return result;
}

KeepOutsideOptions keepOutsideOptions(const Tuft& tuft, const ProjectSettings& settings) {
  KeepOutsideOptions options;
  options.margin = tuft.keepOutside.value_or(0.0);
  // A spiral winds the centre line round the stroke, towards the head too; a wave swings it
  // across the scalp (curl.h), along the head rather than into it.
  if (tuft.style.curl.active() && tuft.style.curl.kind == CurlKind::Spiral) {
    options.curlReach = tuft.style.curl.amplitude * tuft.d * settings.diameterScale;
    options.curlStart = tuft.style.curl.start;
    options.curlTurns = std::abs(tuft.style.curl.turns);
  }
  return options;
}

void keepTuftsOutside(std::vector<Tuft>& tufts, std::size_t first, const HeadSurface& head,
                      const ProjectSettings& settings) {
  // Only the tufts that ask for it: a hairstyle without the option starts no thread.
  std::vector<std::size_t> kept;
  for (std::size_t i = first; i < tufts.size(); ++i)
    if (tufts[i].keepOutside) kept.push_back(i);
  if (kept.empty()) return;
  parallelFor(kept.size(), 0, [&](std::size_t i) {
    Tuft& tuft = tufts[kept[i]];
    tuft.points = keepOutside(tuft.points, head, settings.f, keepOutsideOptions(tuft, settings));
  });
}

} // namespace tuft
