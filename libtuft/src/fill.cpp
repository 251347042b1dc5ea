//! \file fill.cpp
//! The tuft generator (paper section 4; docs/generator.md): the equations declared in
//! tuft/fill.h, and generateFill, which runs the paper's sections in order: around the head
//! (4.1, fill_around.cpp), towards the crown and the neck (4.2, fill_crown_neck.cpp), random
//! placement (4.3, fill_random.cpp). The equation numbers are the paper's.

#include "tuft/fill.h"

#include "fill_internal.h"
#include "tuft/error.h"
#include "tuft/sweep.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
//! Relative guard of eq. 3's floor: a product such as 0.29 * 100 comes out as
//! 28.999999999999996, and a count must not drop by one because of the last bit.
constexpr double kCountGuard = 1e-9;

std::string tuftLabel(const char* role, const Tuft& t) {
  return std::string(role) + " (tuft " + std::to_string(t.id) + ")";
}

void checkDensity(const char* field, int value) {
  if (value < 1 || value > 100)
    throw InvalidInput(std::string("density ") + field + " = " + std::to_string(value) +
                       " is outside 1..100");
}

void checkTuft(const char* role, const Tuft& t, const Vec3& h) {
  if (t.points.size() < 2)
    throw InvalidInput(tuftLabel(role, t) + " has " + std::to_string(t.points.size()) +
                       " control point" + (t.points.size() == 1 ? "" : "s") +
                       "; a tuft needs at least 2");
  if (t.d < 1 || t.d > 100)
    throw InvalidInput(tuftLabel(role, t) + ": d = " + std::to_string(t.d) + " is outside 1..100");
  if (t.p < 1 || t.p > 100)
    throw InvalidInput(tuftLabel(role, t) + ": p = " + std::to_string(t.p) + " is outside 1..100");
  if (!(glm::length(t.points.front() - h) > 0.0))
    throw InvalidInput(tuftLabel(role, t) + " has its root at H, so it has no direction");
}

enum class Kind : std::uint8_t { Around, Crown, Neck };

//! Where one generated tuft goes, decided before any geometry is built (so that the count
//! can be checked against the limit first).
struct Placement {
  Kind kind = Kind::Around;
  std::uint32_t parent = 0; //!< W: l - 1; U, D: index into the parents (o - 1)
  std::uint32_t step = 0;   //!< U, D: y
  double dTheta = 0;        //!< azimuth jitter (4.3)
  double dPhi = 0;          //!< elevation jitter (4.3)
};

//! Every generated tuft's place, from angles alone, before any geometry is built (so that the
//! count is checked against the limit first): W_1..W_N at the lattice of 4.1, then for each
//! parent M_o its crown column and its neck column (4.2). With fill.random each gets its
//! jitter (4.3), two draws per tuft in this order, dropped tufts included, and is dropped
//! unless keepJittered. kept[] counts the kept ones of each kind.
std::vector<Placement> placeTufts(const Fill& fill, const detail::AroundFill& around,
                                  const std::vector<detail::Parent>& parents, double deltaU,
                                  double deltaD, std::size_t kept[3]) {
  std::vector<Placement> placements;
  detail::Jitter jitter(fill.seed);
  const auto place = [&](Kind kind, std::uint32_t parent, std::uint32_t step, double theta,
                         double phi) {
    Placement pl;
    pl.kind = kind;
    pl.parent = parent;
    pl.step = step;
    if (fill.random) {
      pl.dTheta = jitter.next();
      pl.dPhi = jitter.next();
      if (!detail::keepJittered(theta, phi, pl.dTheta, pl.dPhi)) return;
    }
    ++kept[static_cast<int>(kind)];
    placements.push_back(pl);
  };
  std::size_t upper = around.count;
  for (const detail::Parent& m : parents) {
    upper += std::size_t(std::max(0.0, std::ceil((kHalfPi - m.phi) / deltaU))) + 1;
    upper += std::size_t(std::max(0.0, std::ceil((m.phi + kHalfPi) / deltaD))) + 1;
  }
  placements.reserve(upper);
  for (std::size_t l = 1; l <= around.count; ++l)
    place(Kind::Around, std::uint32_t(l - 1), 0, around.theta[l - 1], around.phi[l - 1]);
  for (std::size_t o = 0; o < parents.size(); ++o) {
    const detail::Parent& m = parents[o];
    for (std::uint32_t y = 1; detail::crownStepExists(m.phi, y, deltaU); ++y)
      place(Kind::Crown, std::uint32_t(o), y, m.theta, m.phi + y * deltaU);
    for (std::uint32_t y = 1; detail::neckStepExists(m.theta, m.phi, y, deltaD); ++y)
      place(Kind::Neck, std::uint32_t(o), y, m.theta, m.phi - y * deltaD);
  }
  return placements;
}

//! The profile curve of a generated tuft at eq. 4 weight w: interpolated when T_A and T_B both
//! have one of the same length and T_A's profile is the curve, else T_A's own (generated tufts
//! take T_A's profile shape).
std::vector<double> profileCurveAt(const Tuft& start, const Tuft& end, double w) {
  std::vector<double> curve = start.profileCurve;
  if (start.profile != ProfileShape::Curve || end.profile != ProfileShape::Curve ||
      end.profileCurve.size() != curve.size())
    return curve;
  for (std::size_t i = 0; i < curve.size(); ++i) curve[i] += (end.profileCurve[i] - curve[i]) * w;
  return curve;
}

std::string generatedName(const std::string& prefix, char kind, std::uint32_t a, std::uint32_t b,
                          bool twoNumbers) {
  char buffer[32];
  const int n = twoNumbers ? std::snprintf(buffer, sizeof buffer, " %c%u.%u", kind, a, b)
                           : std::snprintf(buffer, sizeof buffer, " %c%u", kind, a);
  std::string name;
  name.reserve(prefix.size() + static_cast<std::size_t>(n));
  name.append(prefix).append(buffer, static_cast<std::size_t>(n));
  return name;
}

} // namespace

namespace detail {

//! An angle wrapped into (-pi, pi].
double wrapAngle(double a) {
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

//! The unit vector with azimuth theta and elevation phi.
Vec3 direction(double theta, double phi) {
  const double c = std::cos(phi);
  return {c * std::cos(theta), c * std::sin(theta), std::sin(phi)};
}

} // namespace detail

double azimuth(const Vec3& v) {
  const double a = std::atan2(v.y, v.x);
  return a <= -kPi ? kPi : a; // atan2(-0.0, -1) is -pi; the range is (-pi, pi]
}

double elevation(const Vec3& v) {
  const double r = glm::length(v);
  if (!(r > 0.0)) return 0.0;
  return std::asin(std::clamp(v.z / r, -1.0, 1.0));
}

FillSpan fillSpan(const Vec3& rootA, const Vec3& rootB, bool sameTuft, int mW, double k,
                  FillDirection direction) {
  FillSpan span;
  if (sameTuft) {
    // Once around: the shorter way is either, and stays the paper's.
    span.alpha = direction == FillDirection::Clockwise ? -kTwoPi : kTwoPi;
    span.beta = 0.0;
    span.gamma = kTwoPi;
  } else {
    double alpha = azimuth(rootB) - azimuth(rootA); // counter-clockwise seen from +Z
    if (alpha < 0.0) alpha += kTwoPi;
    // The other way round is alpha - 2 pi; the same azimuth (alpha = 0) stays 0 both ways.
    const bool clockwise = alpha > 0.0 && (direction == FillDirection::Clockwise ||
                                           (direction == FillDirection::Shorter && alpha > kPi));
    const double turn = clockwise ? kTwoPi - alpha : alpha; // the azimuth travelled, >= 0
    span.alpha = clockwise ? -turn : alpha;
    span.beta = elevation(rootB) - elevation(rootA);
    const double g = std::acos(std::clamp(std::cos(span.beta) * std::cos(turn), -1.0, 1.0));
    span.gamma = turn <= kPi ? g : kTwoPi - g; // eq. 2
  }
  span.e = 0.5 * (glm::length(rootA) + glm::length(rootB)) * span.gamma; // eq. 1
  const double x = mW / 100.0 * k * span.e;                              // eq. 3
  const double guarded = std::floor(x + kCountGuard * std::max(1.0, x));
  if (!(guarded < double(std::numeric_limits<int>::max())))
    span.count = std::numeric_limits<int>::max(); // far beyond any limit; reported as such
  else
    span.count = std::max(0, static_cast<int>(guarded));
  return span;
}

std::vector<double> rootFractions(const std::vector<double>& diameters) {
  if (diameters.size() < 2)
    throw InvalidInput("rootFractions: needs d_A and d_B, got " + std::to_string(diameters.size()) +
                       " diameters");
  const std::size_t n = diameters.size() - 2;
  std::vector<double> t(n);
  // g_c = (d_(c-1) + d_c) / 2 for c = 1..N+1; t_l = sum_(c<=l) g_c / sum_(c<=N+1) g_c.
  double total = 0.0;
  for (std::size_t c = 1; c < diameters.size(); ++c)
    total += 0.5 * (diameters[c - 1] + diameters[c]);
  double sum = 0.0;
  for (std::size_t l = 1; l <= n; ++l) {
    sum += 0.5 * (diameters[l - 1] + diameters[l]);
    t[l - 1] = total > 0.0 ? sum / total : double(l) / double(n + 1);
  }
  return t;
}

double elevationStep(int density) {
  return kHalfPi - 9.0 / 20.0 * kPi * (density / 100.0); // eq. 7
}

bool hairGrows(double theta, double phi) {
  theta = detail::wrapAngle(theta);
  if (theta > -5.0 / 6.0 * kPi && theta < -kPi / 6.0) return phi > 0.0; // eq. 8: the face
  return phi > -kPi / 3.0;                                              // eq. 8: the nape
}

std::vector<Vec3> resampleByArcLength(const std::vector<Vec3>& points, std::size_t count) {
  if (points.size() < 2 || count < 2)
    throw InvalidInput("resampling needs at least 2 points into at least 2, got " +
                       std::to_string(points.size()) + " into " + std::to_string(count));
  std::vector<double> cumulative(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    cumulative[i] = cumulative[i - 1] + glm::length(points[i] - points[i - 1]);
  const double total = cumulative.back();
  if (!(total > 0.0)) throw InvalidInput("resampling: the polygon has no length");
  std::vector<Vec3> out(count);
  out.front() = points.front();
  out.back() = points.back();
  std::size_t segment = 1;
  for (std::size_t j = 1; j + 1 < count; ++j) {
    const double target = total * double(j) / double(count - 1);
    while (segment + 1 < points.size() && cumulative[segment] < target) ++segment;
    const double span = cumulative[segment] - cumulative[segment - 1];
    const double u = span > 0.0 ? (target - cumulative[segment - 1]) / span : 0.0;
    out[j] = points[segment - 1] + (points[segment] - points[segment - 1]) * u;
  }
  return out;
}

FillResult generateFill(const Fill& fill, const Tuft& start, const Tuft& end,
                        const HeadSurface& head, const ProjectSettings& settings) {
  checkDensity("mW", fill.mW);
  checkDensity("mU", fill.mU);
  checkDensity("mD", fill.mD);
  const Vec3 h = head.center();
  checkTuft("T_A", start, h);
  checkTuft("T_B", end, h);
  const bool sameTuft = fill.start == fill.end;
  if (!sameTuft && start.points.size() != end.points.size() && !fill.resample)
    throw InvalidInput("T_A (tuft " + std::to_string(start.id) + ") has " +
                       std::to_string(start.points.size()) + " control points, T_B (tuft " +
                       std::to_string(end.id) + ") has " + std::to_string(end.points.size()) +
                       "; give them the same number or set resample");
  const double k = settings.effectiveK();
  if (!(k > 0.0) || !std::isfinite(k))
    throw InvalidInput("k = " + std::to_string(k) + " must be positive and finite");

  // A_1..A_n and B_1..B_n relative to H, brought to one count when asked to.
  std::vector<Vec3> a = start.points, b = sameTuft ? start.points : end.points;
  if (a.size() != b.size()) {
    const std::size_t n = std::max(a.size(), b.size());
    a = resampleByArcLength(a, n);
    b = resampleByArcLength(b, n);
  }
  for (Vec3& v : a) v -= h;
  for (Vec3& v : b) v -= h;
  const std::size_t n = a.size();

  // 4.1: eq. 1-3, checked against the limit before anything else is made, then eq. 4-6.
  FillResult result;
  result.span = fillSpan(a[0], b[0], sameTuft, fill.mW, k, fill.direction);
  const std::size_t count = static_cast<std::size_t>(result.span.count);
  if (count > kMaxTuftsPerFill)
    throw InvalidInput("the fill would make " + std::to_string(count) +
                       " tufts around the head alone, more than the limit of " +
                       std::to_string(kMaxTuftsPerFill) + " per fill; lower mW");
  // The triangles of the tufts around the head alone (the crown and the neck below), before
  // 4.1 builds their strokes (N n control points).
  const std::uint64_t tuftTriangles = minimumTuftTriangles(n, settings.sweep);
  if (tuftTriangles * count > kMaxHairTriangles)
    throw LimitExceeded("the fill would make " + std::to_string(count) + " tufts of " +
                        std::to_string(n) + " control points around the head alone, at least " +
                        std::to_string(tuftTriangles * count) +
                        " triangles (settings.sides, settings.sampling), at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed; lower mW");
  const detail::AroundFill around = detail::planAround(a, b, start, end, result.span, head);

  // 4.2: the parents; the steps of eq. 7. Then every placement (4.1, 4.2, with the jitter of
  // 4.3) before any geometry, so that the limit is checked before the work is done.
  const std::vector<detail::Parent> parents =
      detail::crownNeckParents(start, end, sameTuft, around, head, fill.followScalp);
  const double deltaU = elevationStep(fill.mU), deltaD = elevationStep(fill.mD);
  std::size_t kept[3] = {0, 0, 0};
  const std::vector<Placement> placements = placeTufts(fill, around, parents, deltaU, deltaD, kept);
  const std::size_t total = kept[0] + kept[1] + kept[2];
  if (total > kMaxTuftsPerFill)
    throw InvalidInput("the fill would make " + std::to_string(total) + " tufts (" +
                       std::to_string(kept[0]) + " around, " + std::to_string(kept[1]) +
                       " towards the crown, " + std::to_string(kept[2]) +
                       " towards the neck), more than the limit of " +
                       std::to_string(kMaxTuftsPerFill) + " per fill; lower mW, mU or mD");
  // And the triangles they make at the least, from the counts alone (minimumTuftTriangles):
  // a fill of long tufts within the count could still ask for far more than a sweep may
  // make, and for gigabytes of strokes before the sweep counted them (docs/reliability.md).
  const std::uint64_t fewest = tuftTriangles * total;
  if (fewest > kMaxHairTriangles)
    throw LimitExceeded("the fill would make " + std::to_string(total) + " tufts of " +
                        std::to_string(n) + " control points, at least " + std::to_string(fewest) +
                        " triangles (settings.sides, settings.sampling), at most " +
                        std::to_string(kMaxHairTriangles) + " are allowed; lower mW, mU or mD");

  // The geometry.
  result.around.reserve(kept[0]);
  result.crown.reserve(kept[1]);
  result.neck.reserve(kept[2]);
  const std::string prefix = "fill " + std::to_string(fill.id);
  for (const Placement& pl : placements) {
    Tuft tuft;
    tuft.profile = start.profile;
    tuft.fill = fill.id;
    // Around: the interpolated style; crown and neck: the parent's (4.2 "the same values").
    const detail::Parent& source = parents[pl.kind == Kind::Around ? pl.parent + 1 : pl.parent];
    tuft.style = source.style;
    if (!start.profileCurve.empty()) tuft.profileCurve = profileCurveAt(start, end, source.weight);
    tuft.d = source.d;
    tuft.p = source.p;
    tuft.color = source.color;
    if (pl.kind == Kind::Around) {
      // W_l (4.1): the lattice's stroke, or one built at the jittered root (4.3).
      const std::size_t l = pl.parent + 1;
      tuft.name = generatedName(prefix, 'W', std::uint32_t(l), 0, false);
      if (fill.random) {
        tuft.points.resize(n);
        detail::aroundStroke(around, head, l, around.theta[l - 1] + pl.dTheta,
                             around.phi[l - 1] + pl.dPhi, tuft.points.data());
      } else {
        tuft.points.assign(source.points, source.points + n);
      }
      result.around.push_back(std::move(tuft));
      continue;
    }
    // U_(o,y) and D_(o,y) (4.2), turned further by the jitter (4.3).
    const bool crown = pl.kind == Kind::Crown;
    tuft.name = generatedName(prefix, crown ? 'U' : 'D', pl.parent + 1, pl.step, true);
    const double turn = (crown ? 1.0 : -1.0) * pl.step * (crown ? deltaU : deltaD) + pl.dPhi;
    detail::crownNeckStroke(source, head, turn, pl.dTheta, fill.followScalp, tuft.points);
    (crown ? result.crown : result.neck).push_back(std::move(tuft));
  }
  return result;
}

} // namespace tuft
