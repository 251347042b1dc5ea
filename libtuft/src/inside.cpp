//! \file inside.cpp
//! The part of a swept hairstyle that lies inside the head (tuft/inside.h).

#include "tuft/inside.h"

#include "tuft/error.h"
#include "tuft/parallel.h"
#include "tuft/stroke.h"

#include <algorithm>

#include <string>

namespace tuft {

std::vector<double> rootArcFractions(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter,
                                     double f) {
  std::vector<double> fractions;
  fractions.reserve(tufts.size());
  for (const TuftGeometry& tuft : tufts) {
    const Stroke stroke = makeStroke(tuft.controlPoints, headCenter, f);
    // Segment 0 runs from P_0 to S_1.
    fractions.push_back(strokeLength(stroke, stroke.knots[0], stroke.knots[1]) /
                        strokeLength(stroke));
  }
  return fractions;
}

InsideReport measureInside(const HairMesh& hair, const HeadSurface& head,
                           const InsideOptions& options) {
  if (!(options.rootFraction >= 0 && options.rootFraction <= 1))
    throw InvalidInput("inside measure: root fraction " + std::to_string(options.rootFraction) +
                       " is outside [0, 1]");
  if (!options.tuftRootFractions.empty() && options.tuftRootFractions.size() != hair.tufts.size())
    throw InvalidInput("inside measure: " + std::to_string(options.tuftRootFractions.size()) +
                       " root fractions for " + std::to_string(hair.tufts.size()) + " tufts");
  InsideReport report;
  report.vertices = hair.vertexCount();
  std::vector<TuftInside> perTuft(hair.tufts.size());
  // Tufts cost about the same per vertex and write their own entries: one item each.
  parallelChunks(
      hair.tufts.size(), options.threads,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const TuftRange& range = hair.tufts[k];
          TuftInside& result = perTuft[k];
          result.tuftId = range.tuftId;
          const double root = options.tuftRootFractions.empty()
                                  ? options.rootFraction
                                  : std::max(options.rootFraction, options.tuftRootFractions[k]);
          for (std::uint32_t v = range.firstVertex; v < range.firstVertex + range.vertexCount;
               ++v) {
            if (hair.arcFraction[v] < root) continue;
            const double depth = -head.nearest(Vec3(hair.positions[v])).signedDistance;
            const double beyond = depth - double(hair.radius[v]);
            if (!(beyond > 0)) continue;
            ++result.inside;
            if (beyond > result.worstDepth) {
              result.worstDepth = beyond;
              result.worstArcFraction = hair.arcFraction[v];
            }
          }
        }
      },
      4);
  for (const TuftInside& t : perTuft) {
    if (t.inside == 0) continue;
    report.inside += t.inside;
    if (t.worstDepth > report.worstDepth) report.worstDepth = t.worstDepth;
    report.tufts.push_back(t);
  }
  return report;
}

std::vector<StrokeEntry> strokeEntries(const std::vector<Vec3>& points, const HeadSurface& head,
                                       double f, double tolerance, int samplesPerSegment) {
  const Stroke stroke = makeStroke(points, head.center(), f);
  const int samples = std::max(samplesPerSegment, 1);
  std::vector<StrokeEntry> entries;
  // Segment k of the stroke runs from P_k to P_{k+1}, P_0 the buried root: the pieces between
  // the user's points are segments 1.., and segment k joins points[k - 1] and points[k].
  for (std::size_t k = 1; k < stroke.segments.size(); ++k) {
    double deepest = 0;
    for (int j = 1; j <= samples; ++j) {
      const double t = stroke.knots[k] + (stroke.knots[k + 1] - stroke.knots[k]) * j / samples;
      deepest = std::max(deepest, -head.nearest(strokePoint(stroke, t)).signedDistance);
    }
    if (deepest > tolerance) entries.push_back({k - 1, deepest});
  }
  return entries;
}

} // namespace tuft
