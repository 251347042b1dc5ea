#include "tuft/vtk/budget.h"

#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace tuft::vtk {

namespace {

constexpr int kMinSides = 3; // the sweep's limits (SweepOptions::sides)
constexpr int kMaxSides = 64;
constexpr int kMaxSamplesPerSegment = 64;
// The adaptive candidates: angle tolerances from kFinestAngle to kCoarsestAngle degrees,
// geometrically spaced (about 22% apart), the radius tolerance scaled with the angle.
constexpr double kFinestAngle = 1.0;
constexpr double kCoarsestAngle = 90.0;
constexpr int kAngleSteps = 24;
constexpr int kUniformCandidates = 8; // uniform sampling, 1..8 samples per segment
constexpr int kBisections = 12;       // refinement of the chosen angle between two grid steps

// Rings are counted by the sweep itself, with the fewest sides (rings do not depend on the
// sides, and three make the sweep cheapest): a tuft's style may add samples of its own
// (docs/styles.md), which the sampling alone would not show. The mesh's allocations are
// reused from one candidate to the next.
class RingCounter {
public:
  RingCounter(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f)
      : tufts_(tufts), headCenter_(headCenter), f_(f) {}

  // Settings beyond the sweep's triangle limit count as more rings than any budget allows,
  // so that the search passes over them instead of failing.
  std::size_t rings(const SweepOptions& options) {
    try {
      return triangles(options, kCountingSides) / (2 * std::size_t(kCountingSides));
    } catch (const LimitExceeded&) {
      return std::numeric_limits<std::size_t>::max() / (2 * std::size_t(kMaxSides));
    }
  }

  // The triangles of the real sweep with `sides`.
  std::size_t triangles(const SweepOptions& options, int sides) {
    SweepOptions o = options;
    o.sides = sides;
    sweepHairstyle(tufts_, headCenter_, f_, o, mesh_);
    return mesh_.triangleCount();
  }

  std::size_t tuftCount() const { return tufts_.size(); }

private:
  static constexpr int kCountingSides = 3;
  const std::vector<TuftGeometry>& tufts_;
  Vec3 headCenter_;
  double f_;
  HairMesh mesh_;
};
std::size_t ringsOf(RingCounter& counter, const SweepOptions& options) {
  return counter.rings(options);
}

// Adaptive sampling with the angle tolerance `angle` and the radius tolerance scaled by the
// same factor from the base options, so that one number moves both refinement criteria.
SweepOptions adaptiveSampling(const SweepOptions& base, int minSamples, double angle) {
  SweepOptions o = base;
  o.minSamplesPerSegment = minSamples;
  o.maxAngleDegrees = std::min(angle, 90.0);
  o.radiusTolerance = std::clamp(base.radiusTolerance * angle / base.maxAngleDegrees, 1e-6, 1.0);
  // A project that samples uniformly (maxDepth 0) still gets refinement to choose from.
  if (o.maxDepth == 0) o.maxDepth = SweepOptions{}.maxDepth;
  return o;
}

struct Candidate {
  SweepOptions sampling;
  std::size_t rings = 0;
  bool adaptive = false;
  int family = 0; // minSamplesPerSegment of an adaptive candidate
  double angle = 0;
};

std::vector<Candidate> samplingCandidates(RingCounter& counter, const SweepOptions& base,
                                          std::optional<int> samplesPerSegment) {
  std::vector<Candidate> out;
  if (samplesPerSegment) {
    Candidate c;
    c.sampling = uniformSampling(base, *samplesPerSegment);
    c.rings = ringsOf(counter, c.sampling);
    out.push_back(c);
    return out;
  }
  // Adaptive candidates first: at equal counts they place the rings where the tuft bends
  // or swells, so they win ties against uniform sampling.
  for (int family : {1, 2, 4}) {
    for (int i = 0; i < kAngleSteps; ++i) {
      const double angle =
          kFinestAngle * std::pow(kCoarsestAngle / kFinestAngle, double(i) / (kAngleSteps - 1));
      Candidate c;
      c.sampling = adaptiveSampling(base, family, angle);
      c.rings = ringsOf(counter, c.sampling);
      c.adaptive = true;
      c.family = family;
      c.angle = angle;
      out.push_back(c);
    }
  }
  // Between one uniform sample per segment and the coarsest adaptive candidate: at the
  // largest angle, looser radius tolerances and fewer refinements.
  for (int depth : {1, 2, 3, 0}) {
    for (double tolerance : {0.25, 0.35, 0.5, 0.7, 1.0}) {
      Candidate c;
      c.sampling = adaptiveSampling(base, 1, kCoarsestAngle);
      c.sampling.radiusTolerance = tolerance;
      if (depth > 0) c.sampling.maxDepth = std::min(depth, c.sampling.maxDepth);
      c.rings = ringsOf(counter, c.sampling);
      out.push_back(c);
    }
  }
  for (int k = 1; k <= kUniformCandidates; ++k) {
    Candidate c;
    c.sampling = uniformSampling(base, k);
    c.rings = ringsOf(counter, c.sampling);
    out.push_back(c);
  }
  return out;
}

std::size_t trianglesOf(int sides, std::size_t rings) {
  return 2 * static_cast<std::size_t>(sides) * rings;
}

// The candidate with the most triangles within `limit` for `sides`; nullptr when none fits.
const Candidate* bestFor(const std::vector<Candidate>& candidates, int sides, std::size_t limit) {
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    const std::size_t t = trianglesOf(sides, c.rings);
    if (t <= limit && (!best || t > trianglesOf(sides, best->rings))) best = &c;
  }
  return best;
}

// Between the chosen adaptive angle (which fits) and the next finer grid angle of its family
// (which does not), the finest angle that still fits: the grid steps are about 22% apart,
// bisection closes the gap.
Candidate refineAngle(RingCounter& counter, const SweepOptions& base,
                      const std::vector<Candidate>& candidates, const Candidate& chosen, int sides,
                      std::size_t limit) {
  if (!chosen.adaptive) return chosen;
  double finer = 0;
  for (const Candidate& c : candidates) {
    if (c.adaptive && c.family == chosen.family && c.angle < chosen.angle &&
        trianglesOf(sides, c.rings) > limit)
      finer = std::max(finer, c.angle);
  }
  if (finer == 0) return chosen;
  Candidate best = chosen;
  double lo = chosen.angle, hi = finer; // lo fits, hi does not
  for (int i = 0; i < kBisections; ++i) {
    const double mid = std::sqrt(lo * hi);
    Candidate c = chosen;
    c.sampling = adaptiveSampling(base, chosen.family, mid);
    c.rings = ringsOf(counter, c.sampling);
    c.angle = mid;
    if (trianglesOf(sides, c.rings) <= limit) {
      lo = mid;
      if (c.rings > best.rings) best = c;
    } else {
      hi = mid;
    }
  }
  return best;
}

std::string number(double value, int precision) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

BudgetChoice makeChoice(const SweepOptions& base, const Candidate& c, int sides) {
  BudgetChoice choice;
  choice.sweep = c.sampling;
  choice.sweep.sides = sides;
  choice.sweep.threads = base.threads;
  choice.rings = c.rings;
  choice.triangles = trianglesOf(sides, c.rings);
  return choice;
}

} // namespace

SweepOptions uniformSampling(const SweepOptions& base, int samplesPerSegment) {
  if (samplesPerSegment < 1 || samplesPerSegment > kMaxSamplesPerSegment) {
    throw InvalidInput("samples per segment " + std::to_string(samplesPerSegment) +
                       " is outside 1.." + std::to_string(kMaxSamplesPerSegment));
  }
  SweepOptions o = base;
  o.minSamplesPerSegment = samplesPerSegment;
  o.maxDepth = 0;
  return o;
}

std::size_t countRings(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter, double f,
                       const SweepOptions& options) {
  RingCounter counter(tufts, headCenter, f);
  return counter.rings(options);
}

BudgetChoice fitTriangleBudget(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter,
                               double f, const SweepOptions& base, const TriangleBudget& budget) {
  if (budget.sides && (*budget.sides < kMinSides || *budget.sides > kMaxSides)) {
    throw InvalidInput("sides " + std::to_string(*budget.sides) + " is outside 3..64");
  }
  RingCounter counter(tufts, headCenter, f);
  // No budget chooses more than a sweep may make (kMaxHairTriangles): above it, the search
  // chose settings that the sweep then refused, blaming the project's settings.
  const std::size_t limit = std::min<std::size_t>(budget.maxTriangles, kMaxHairTriangles);

  if (limit == 0) { // no budget: the user's overrides on the project's options
    Candidate c;
    c.sampling = budget.samplesPerSegment ? uniformSampling(base, *budget.samplesPerSegment) : base;
    c.rings = ringsOf(counter, c.sampling);
    return makeChoice(base, c, budget.sides.value_or(base.sides));
  }

  const std::vector<Candidate> candidates =
      samplingCandidates(counter, base, budget.samplesPerSegment);
  std::size_t fewestRings = std::numeric_limits<std::size_t>::max();
  for (const Candidate& c : candidates) fewestRings = std::min(fewestRings, c.rings);
  const int fewestSides = budget.sides.value_or(kMinSides);
  if (trianglesOf(fewestSides, fewestRings) > limit) {
    throw InvalidInput("a budget of " + std::to_string(limit) + " triangles is below the " +
                       std::to_string(trianglesOf(fewestSides, fewestRings)) +
                       " triangles of the coarsest sweep of this hairstyle (" +
                       std::to_string(tufts.size()) + " tufts, " + std::to_string(fewestSides) +
                       " sides, " +
                       (budget.samplesPerSegment && *budget.samplesPerSegment > 1
                            ? std::to_string(*budget.samplesPerSegment) + " samples"
                            : std::string("1 sample")) +
                       " per segment)");
  }

  // Each number of sides with the sampling that fills the budget best.
  struct Option {
    int sides;
    const Candidate* sampling;
    std::size_t triangles;
  };
  std::vector<Option> options;
  const int minSides = budget.sides.value_or(kMinSides);
  const int maxSides = budget.sides.value_or(kMaxSides);
  for (int sides = minSides; sides <= maxSides; ++sides) {
    if (const Candidate* c = bestFor(candidates, sides, limit))
      options.push_back({sides, c, trianglesOf(sides, c->rings)});
  }
  std::size_t most = 0;
  for (const Option& o : options) most = std::max(most, o.triangles);

  // The sides that keep the project's proportions: both sides and rings scaled by the same
  // factor, so triangles scale by its square.
  const std::size_t baseTriangles = trianglesOf(base.sides, ringsOf(counter, base));
  const double preferredSides = baseTriangles > 0
                                    ? base.sides * std::sqrt(double(limit) / double(baseTriangles))
                                    : double(base.sides);
  auto closeness = [&](int sides) { return std::abs(std::log(sides / preferredSides)); };
  const Option* chosen = nullptr;
  // Fixed samples fix the rings: then the most sides that fit are the best use of N.
  const std::vector<double> shares = budget.samplesPerSegment && !budget.sides
                                         ? std::vector<double>{0.0}
                                         : std::vector<double>{0.9, 0.75, 0.0};
  for (const double share : shares) {
    for (const Option& o : options) {
      const bool enough = share > 0 ? o.triangles >= share * double(limit) : o.triangles == most;
      if (!enough) continue;
      if (!chosen || closeness(o.sides) < closeness(chosen->sides) ||
          (closeness(o.sides) == closeness(chosen->sides) && o.triangles > chosen->triangles))
        chosen = &o;
    }
    if (chosen) break;
  }
  const Candidate refined =
      refineAngle(counter, base, candidates, *chosen->sampling, chosen->sides, limit);
  // The sweep with the chosen sides has the last word: should a style ever make the rings
  // depend on the sides, fewer sides are taken until the budget holds.
  BudgetChoice choice = makeChoice(base, refined, chosen->sides);
  for (;;) {
    choice.triangles = counter.triangles(choice.sweep, choice.sweep.sides);
    choice.rings = choice.triangles / (2 * std::size_t(choice.sweep.sides));
    if (choice.triangles <= limit) return choice;
    if (choice.sweep.sides == minSides) break;
    --choice.sweep.sides;
  }
  throw InvalidInput(
      "a budget of " + std::to_string(limit) + " triangles cannot be met: the sweep with " +
      std::to_string(choice.sweep.sides) + " sides makes " + std::to_string(choice.triangles));
}

std::string describeSweep(const SweepOptions& o) {
  std::string text = std::to_string(o.sides) + " sides, ";
  const std::string samples = std::to_string(o.minSamplesPerSegment) +
                              (o.minSamplesPerSegment == 1 ? " sample" : " samples") +
                              " per segment";
  if (o.maxDepth == 0) return text + "uniform sampling (" + samples + ", no refinement)";
  return text + "adaptive sampling (max angle " + number(o.maxAngleDegrees, 3) +
         " degrees, radius tolerance " + number(o.radiusTolerance, 3) + ", " + samples +
         ", up to " + std::to_string(o.maxDepth) + " refinements)";
}

} // namespace tuft::vtk
