//! \file fill_span.cpp
//! What a fill will cover before it is made (tuft/fill_span.h; docs/generator.md,
//! "Direction"): the arc of its span, its roots, and how the span meets the face side of
//! eq. 8.

#include "tuft/fill_span.h"

#include "fill_internal.h"
#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// Eq. 8's face side: -5/6 pi < theta < -1/6 pi.
constexpr double kFaceFrom = -5.0 / 6.0 * kPi;
constexpr double kFaceTo = -kPi / 6.0;

} // namespace

FaceCrossing spanFaceCrossing(double thetaA, double phiA, const FillSpan& span, bool sameTuft) {
  FaceCrossing face;
  if (span.alpha == 0.0) return face; // the same azimuth: the span does not go round at all
  // The span's azimuths, unwrapped: [lo, hi]; the face side repeats every 2 pi.
  const double a0 = thetaA, a1 = thetaA + span.alpha;
  const double lo = std::min(a0, a1), hi = std::max(a0, a1);
  // The span's own ends exactly (a ratio of 1 - 1 ulp must not put an end at phi = 0 below it).
  const auto phiAt = [&](double theta) {
    if (theta == a0) return phiA;
    if (theta == a1) return phiA + span.beta;
    return phiA + (theta - a0) / span.alpha * span.beta;
  };
  const long first = static_cast<long>(std::floor((lo - kFaceTo) / kTwoPi));
  const long last = static_cast<long>(std::ceil((hi - kFaceFrom) / kTwoPi));
  for (long k = first; k <= last; ++k) {
    const double from = kFaceFrom + kTwoPi * double(k), to = kFaceTo + kTwoPi * double(k);
    const double u = std::max(lo, from), v = std::min(hi, to);
    if (!(u < v)) continue; // the open sector and the span do not overlap
    // phi is linear in theta: on the open interval (u, v) it reaches phi <= 0 exactly when
    // an end is below 0, or both ends are at most 0.
    const double pu = phiAt(u), pv = phiAt(v);
    if (std::min(pu, pv) < 0.0 || std::max(pu, pv) <= 0.0) face.belowHairline = true;
    if (!sameTuft && lo <= from && to <= hi) face.acrossFace = true;
  }
  return face;
}

std::string describeFaceCrossing(const FaceCrossing& face) {
  if (face.belowHairline)
    return "the span runs over the face (azimuth -150 to -30 degrees at or below the height of "
           "H, where eq. 8 grows no hair): tufts would grow on the face";
  if (face.acrossFace)
    return "the span runs across the face side of the head (azimuth -150 to -30 degrees, eq. 8) "
           "from one side to the other: tufts would cover the forehead";
  return "";
}

FillSpanPreview previewFillSpan(const Fill& fill, const Tuft& start, const Tuft& end,
                                const HeadSurface& head, const ProjectSettings& settings,
                                std::size_t arcPoints) {
  FillSpanPreview preview;
  try {
    const FillResult made = generateFill(fill, start, end, head, settings);
    preview.span = made.span;
    preview.roots.reserve(made.around.size() + made.crown.size() + made.neck.size());
    for (const std::vector<Tuft>* kind : {&made.around, &made.crown, &made.neck})
      for (const Tuft& t : *kind) preview.roots.push_back(t.points.front());
  } catch (const InvalidInput& e) {
    preview.refused = e.what();
  }
  const bool sameTuft = fill.start == fill.end;
  if (start.points.empty() || end.points.empty()) return preview;
  const Vec3 h = head.center();
  const Vec3 a = start.points.front() - h, b = (sameTuft ? start : end).points.front() - h;
  if (!(glm::length(a) > 0.0) || !(glm::length(b) > 0.0)) return preview;
  if (!preview.refused.empty()) // the span alone, as generateFill would have measured it
    preview.span = fillSpan(a, b, sameTuft, std::clamp(fill.mW, 1, 100), settings.effectiveK(),
                            fill.direction);
  const double thetaA = azimuth(a), phiA = elevation(a);
  preview.face = spanFaceCrossing(thetaA, phiA, preview.span, sameTuft);
  const double radiusA = glm::length(a), radiusB = glm::length(b);
  const std::size_t count = std::max<std::size_t>(arcPoints, 2);
  preview.arc.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double t = double(i) / double(count - 1);
    const Vec3 dir =
        detail::direction(thetaA + t * preview.span.alpha, phiA + t * preview.span.beta);
    const auto hit = head.scalpPoint(dir);
    preview.arc.push_back(hit ? hit->point : h + (radiusA + (radiusB - radiusA) * t) * dir);
  }
  return preview;
}

} // namespace tuft
