//! \file fill.cpp
//! The tuft generator (paper section 4, spec 2). The decisions taken where the paper is
//! silent are explained in docs/generator.md; the equation numbers are the paper's.

#include "tuft/fill.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace tuft {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
//! Largest root jitter of 4.3, in azimuth and in elevation.
constexpr double kJitter = kPi / 20.0;
//! A crown root this close to the pole (radians) counts as crossing it: exactly at the pole
//! its meridian plane is undefined, and whether y delta_U lands on pi/2 or one ulp below it
//! (from phi = 0 with delta_U = pi/20, say) must not decide whether a tuft is made.
constexpr double kPoleMargin = 1e-9;
//! Relative guard of eq. 3's floor: a product such as 0.29 * 100 comes out as
//! 28.999999999999996, and a count must not drop by one because of the last bit.
constexpr double kCountGuard = 1e-9;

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

//! Uniform jitter in [-pi/20, pi/20] from std::mt19937. The mapping from the 32-bit output to
//! the interval is written out because std::uniform_real_distribution is not specified
//! exactly by the standard: the same seed must give the same hair with every library.
class Jitter {
public:
  explicit Jitter(std::uint32_t seed) : engine_(seed) {}
  double next() {
    const double u = (static_cast<double>(engine_()) + 0.5) * (1.0 / 4294967296.0); // (0, 1)
    return (2.0 * u - 1.0) * kJitter;
  }

private:
  std::mt19937 engine_;
};

//! Rodrigues' rotation by `angle` about the unit `axis`, as columns.
struct Rotation {
  Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  Vec3 operator*(const Vec3& v) const { return x * v.x + y * v.y + z * v.z; }
};

Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double c, double s) {
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

//! The rotation that first turns by `elevationTurn` about the horizontal axis through H
//! perpendicular to the meridian plane of azimuth `theta` (raising a root in that plane for
//! positive angles), then by `azimuthTurn` about Z.
Rotation meridianRotation(double theta, double elevationTurn, double azimuthTurn) {
  // axis = u x Z with u the root's horizontal direction: a positive turn raises the root.
  const Vec3 axis(std::sin(theta), -std::cos(theta), 0.0);
  const double c = std::cos(elevationTurn), s = std::sin(elevationTurn);
  const double cz = std::cos(azimuthTurn), sz = std::sin(azimuthTurn);
  const auto turnZ = [&](const Vec3& v) {
    return Vec3(cz * v.x - sz * v.y, sz * v.x + cz * v.y, v.z);
  };
  Rotation r;
  r.x = turnZ(rotateAbout(Vec3(1, 0, 0), axis, c, s));
  r.y = turnZ(rotateAbout(Vec3(0, 1, 0), axis, c, s));
  r.z = turnZ(rotateAbout(Vec3(0, 0, 1), axis, c, s));
  return r;
}

int roundParameter(double value) {
  return static_cast<int>(std::clamp<long>(std::lround(value), 1, 100));
}

std::uint8_t lerpChannel(std::uint8_t a, std::uint8_t b, double t) {
  const long v = std::lround(a + (double(b) - double(a)) * t);
  return static_cast<std::uint8_t>(std::clamp<long>(v, 0, 255));
}

Color lerpColor(const Color& a, const Color& b, double t) {
  Color c;
  c.r = lerpChannel(a.r, b.r, t);
  c.g = lerpChannel(a.g, b.g, t);
  c.b = lerpChannel(a.b, b.b, t);
  return c;
}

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

//! One segment A_(i-1)A_i / B_(i-1)B_i of eq. 6, prepared for interpolation by t_l and l/(N+1).
struct SegmentBlend {
  double azimuth = 0;        //!< local azimuth of A's segment (relative to A's root azimuth)
  double azimuthDelta = 0;   //!< B's local azimuth minus A's, wrapped into (-pi, pi]
  double elevation = 0;      //!< elevation of A's segment
  double elevationDelta = 0; //!< B's minus A's
  double length = 0;         //!< |A_(i-1)A_i|
  double lengthDelta = 0;    //!< |B_(i-1)B_i| - |A_(i-1)A_i|
};

//! A tuft that crown and neck tufts are rotated from (M_o of 4.2).
struct Parent {
  const Vec3* points = nullptr; //!< world positions
  std::size_t count = 0;        //!< number of points
  double theta = 0;             //!< root azimuth from H
  double phi = 0;               //!< root elevation from H
  int d = 50, p = 50;           //!< parameters the children keep
  Color color;                  //!< colour the children keep
  TuftStyle style;              //!< style the children keep (docs/styles.md)
  double weight = 0;            //!< its eq. 4 weight: 0 for T_A, l/(N+1) for W_l, 1 for T_B
  std::vector<double> heights;  //!< followScalp: each point's height above the scalp along
                                //!< its ray from H (NaN where the ray misses the head)
};

// Moves the points of `moved` along its own control polygon so that their arc lengths are
// those of the matching points of `shape`'s polygon (extending the last segment when `moved`
// is the shorter): a stroke that followed the scalp keeps the length of the tuft it came from.
void keepPolygonLength(const Vec3* shape, std::vector<Vec3>& moved) {
  const std::size_t n = moved.size();
  if (n < 2) return;
  std::vector<double> target(n, 0.0), along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    target[i] = target[i - 1] + glm::length(shape[i] - shape[i - 1]);
    along[i] = along[i - 1] + glm::length(moved[i] - moved[i - 1]);
  }
  const std::vector<Vec3> polygon = moved;
  std::size_t k = 0; // segment [k, k + 1] of `polygon`
  for (std::size_t i = 1; i < n; ++i) {
    while (k + 2 < n && along[k + 1] < target[i]) ++k;
    const double span = along[k + 1] - along[k];
    if (!(span > 0.0)) continue;
    const double t = (target[i] - along[k]) / span; // > 1 past the end: extended
    moved[i] = polygon[k] + (polygon[k + 1] - polygon[k]) * t;
  }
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

//! Whether a jittered root is kept: its elevation must stay off the poles (no tuft crosses
//! the crown), and a root whose place without jitter grows hair (eq. 8) must still grow it.
bool keepJittered(double theta, double phi, double dTheta, double dPhi) {
  const double phiJ = phi + dPhi;
  if (!(phiJ > -kHalfPi + kPoleMargin && phiJ < kHalfPi - kPoleMargin)) return false;
  return !hairGrows(theta, phi) || hairGrows(theta + dTheta, phiJ);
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

double azimuth(const Vec3& v) {
  const double a = std::atan2(v.y, v.x);
  return a <= -kPi ? kPi : a; // atan2(-0.0, -1) is -pi; the range is (-pi, pi]
}

double elevation(const Vec3& v) {
  const double r = glm::length(v);
  if (!(r > 0.0)) return 0.0;
  return std::asin(std::clamp(v.z / r, -1.0, 1.0));
}

FillSpan fillSpan(const Vec3& rootA, const Vec3& rootB, bool sameTuft, int mW, double k) {
  FillSpan span;
  if (sameTuft) {
    span.alpha = kTwoPi;
    span.beta = 0.0;
    span.gamma = kTwoPi;
  } else {
    double alpha = azimuth(rootB) - azimuth(rootA); // counter-clockwise seen from +Z
    if (alpha < 0.0) alpha += kTwoPi;
    span.alpha = alpha;
    span.beta = elevation(rootB) - elevation(rootA);
    const double g = std::acos(std::clamp(std::cos(span.beta) * std::cos(alpha), -1.0, 1.0));
    span.gamma = alpha <= kPi ? g : kTwoPi - g; // eq. 2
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
  theta = wrapAngle(theta);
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

  FillResult result;
  result.span = fillSpan(a[0], b[0], sameTuft, fill.mW, k);
  const FillSpan& span = result.span;
  const std::size_t count = static_cast<std::size_t>(span.count);
  if (count > kMaxTuftsPerFill)
    throw InvalidInput("the fill would make " + std::to_string(count) +
                       " tufts around the head alone, more than the limit of " +
                       std::to_string(kMaxTuftsPerFill) + " per fill; lower mW");

  // Eq. 4 with real values; the rounded integers only go into the generated tufts.
  const double steps = double(count + 1);
  std::vector<double> diameters(count + 2);
  diameters.front() = start.d;
  diameters.back() = end.d;
  for (std::size_t l = 1; l <= count; ++l)
    diameters[l] = start.d + (end.d - start.d) * (double(l) / steps);
  const std::vector<double> t = rootFractions(diameters);

  const double thetaA = azimuth(a[0]), phiA = elevation(a[0]);
  const double thetaB = azimuth(b[0]);
  const double radiusA = glm::length(a[0]), radiusB = glm::length(b[0]);

  // Eq. 6 and the "in the same way" decision: each segment's direction relative to its own
  // root's azimuth, so that a tuft's shape turns with its root around the head.
  std::vector<SegmentBlend> blend(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 sa = a[i] - a[i - 1], sb = b[i] - b[i - 1];
    SegmentBlend& s = blend[i - 1];
    s.azimuth = wrapAngle(azimuth(sa) - thetaA);
    s.azimuthDelta = wrapAngle(wrapAngle(azimuth(sb) - thetaB) - s.azimuth);
    s.elevation = elevation(sa);
    s.elevationDelta = elevation(sb) - s.elevation;
    s.length = glm::length(sa);
    s.lengthDelta = glm::length(sb) - s.length;
  }

  // Builds W_l at root direction (theta, phi) into out[0..n).
  const auto buildAround = [&](std::size_t l, double theta, double phi, Vec3* out) {
    const double s = double(l) / steps;
    const Vec3 dir = direction(theta, phi);
    out[0] = h + (radiusA + (radiusB - radiusA) * s) * dir;
    if (const auto hit = head.scalpPoint(dir)) out[0] = hit->point; // else keep the interpolated
    for (std::size_t i = 1; i < n; ++i) {
      const SegmentBlend& g = blend[i - 1];
      const double tl = t[l - 1];
      const Vec3 seg =
          direction(theta + g.azimuth + tl * g.azimuthDelta, g.elevation + tl * g.elevationDelta);
      out[i] = out[i - 1] + (g.length + g.lengthDelta * s) * seg; // eq. 6
    }
  };

  // The lattice: W_1..W_N without jitter (eq. 5), the parents of 4.2 whether or not the
  // generated W tufts are jittered, so that every tuft is within pi/20 of its place.
  std::vector<double> latticeTheta(count), latticePhi(count);
  std::vector<Vec3> lattice(count * n);
  for (std::size_t l = 1; l <= count; ++l) {
    latticeTheta[l - 1] = thetaA + t[l - 1] * span.alpha; // eq. 5
    latticePhi[l - 1] = phiA + t[l - 1] * span.beta;
    buildAround(l, latticeTheta[l - 1], latticePhi[l - 1], &lattice[(l - 1) * n]);
  }
  std::vector<int> latticeD(count), latticeP(count);
  for (std::size_t l = 1; l <= count; ++l) {
    latticeD[l - 1] = roundParameter(diameters[l]);
    latticeP[l - 1] = roundParameter(start.p + (end.p - start.p) * (double(l) / steps)); // eq. 4
  }

  // Parents M = {T_A, W_1..W_N, T_B}; crown and neck tufts copy T_A's and T_B's own strokes.
  std::vector<Parent> parents;
  parents.reserve(count + 2);
  const auto userParent = [&](const Tuft& tuft) {
    Parent m;
    m.points = tuft.points.data();
    m.count = tuft.points.size();
    m.theta = azimuth(tuft.points.front() - h);
    m.phi = elevation(tuft.points.front() - h);
    m.d = tuft.d;
    m.p = tuft.p;
    m.color = tuft.color;
    m.style = tuft.style;
    m.weight = &tuft == &start ? 0.0 : 1.0;
    return m;
  };
  parents.push_back(userParent(start));
  for (std::size_t l = 1; l <= count; ++l) {
    Parent m;
    m.points = &lattice[(l - 1) * n];
    m.count = n;
    m.theta = latticeTheta[l - 1];
    m.phi = latticePhi[l - 1];
    m.d = latticeD[l - 1];
    m.p = latticeP[l - 1];
    m.color = lerpColor(start.color, end.color, t[l - 1]);
    m.weight = double(l) / steps;
    m.style = interpolateStyle(start.style, end.style, m.weight); // eq. 4 for styles
    parents.push_back(m);
  }
  if (!sameTuft) parents.push_back(userParent(end));
  if (fill.followScalp) {
    for (Parent& m : parents) {
      m.heights.resize(m.count);
      for (std::size_t i = 0; i < m.count; ++i) {
        const Vec3 from = m.points[i] - h;
        const auto scalp = head.scalpPoint(from);
        m.heights[i] = scalp ? glm::length(from) - glm::length(scalp->point - h)
                             : std::numeric_limits<double>::quiet_NaN();
      }
    }
  }

  // Every placement (and its jitter draws, two per tuft in this order: W, then U and D per
  // parent) before any geometry, so that the limit is checked before the work is done.
  const double deltaU = elevationStep(fill.mU), deltaD = elevationStep(fill.mD);
  std::vector<Placement> placements;
  Jitter jitter(fill.seed);
  std::size_t kept[3] = {0, 0, 0};
  const auto place = [&](Kind kind, std::uint32_t parent, std::uint32_t step, double theta,
                         double phi) {
    Placement pl;
    pl.kind = kind;
    pl.parent = parent;
    pl.step = step;
    if (fill.random) {
      pl.dTheta = jitter.next();
      pl.dPhi = jitter.next();
      if (!keepJittered(theta, phi, pl.dTheta, pl.dPhi)) return;
    }
    ++kept[static_cast<int>(kind)];
    placements.push_back(pl);
  };
  std::size_t upper = count;
  for (const Parent& m : parents) {
    upper += std::size_t(std::max(0.0, std::ceil((kHalfPi - m.phi) / deltaU))) + 1;
    upper += std::size_t(std::max(0.0, std::ceil((m.phi + kHalfPi) / deltaD))) + 1;
  }
  placements.reserve(upper);
  for (std::size_t l = 1; l <= count; ++l)
    place(Kind::Around, std::uint32_t(l - 1), 0, latticeTheta[l - 1], latticePhi[l - 1]);
  for (std::size_t o = 0; o < parents.size(); ++o) {
    const Parent& m = parents[o];
    // Crown: while the root stays below the crown (pi/2), no tuft crosses it.
    for (std::uint32_t y = 1; m.phi + y * deltaU < kHalfPi - kPoleMargin; ++y)
      place(Kind::Crown, std::uint32_t(o), y, m.theta, m.phi + y * deltaU);
    // Neck: while hair grows there (eq. 8); the first step outside ends the column.
    for (std::uint32_t y = 1;
         m.phi - y * deltaD > -kHalfPi && hairGrows(m.theta, m.phi - y * deltaD); ++y)
      place(Kind::Neck, std::uint32_t(o), y, m.theta, m.phi - y * deltaD);
  }
  const std::size_t total = kept[0] + kept[1] + kept[2];
  if (total > kMaxTuftsPerFill)
    throw InvalidInput("the fill would make " + std::to_string(total) + " tufts (" +
                       std::to_string(kept[0]) + " around, " + std::to_string(kept[1]) +
                       " towards the crown, " + std::to_string(kept[2]) +
                       " towards the neck), more than the limit of " +
                       std::to_string(kMaxTuftsPerFill) + " per fill; lower mW, mU or mD");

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
    const Parent& source = parents[pl.kind == Kind::Around ? pl.parent + 1 : pl.parent];
    tuft.style = source.style;
    if (!start.profileCurve.empty()) tuft.profileCurve = profileCurveAt(start, end, source.weight);
    if (pl.kind == Kind::Around) {
      const std::size_t l = pl.parent + 1;
      const Parent& m = parents[l];
      tuft.name = generatedName(prefix, 'W', std::uint32_t(l), 0, false);
      tuft.d = m.d;
      tuft.p = m.p;
      tuft.color = m.color;
      if (fill.random) {
        tuft.points.resize(n);
        buildAround(l, m.theta + pl.dTheta, m.phi + pl.dPhi, tuft.points.data());
      } else {
        tuft.points.assign(m.points, m.points + n);
      }
      result.around.push_back(std::move(tuft));
      continue;
    }
    const Parent& m = parents[pl.parent];
    const bool crown = pl.kind == Kind::Crown;
    tuft.name = generatedName(prefix, crown ? 'U' : 'D', pl.parent + 1, pl.step, true);
    tuft.d = m.d;
    tuft.p = m.p;
    tuft.color = m.color;
    // A rigid rotation about the horizontal axis through H (4.2), then the jitter (4.3),
    // then the root snapped onto the scalp with the stroke translated along.
    const double turn = (crown ? 1.0 : -1.0) * pl.step * (crown ? deltaU : deltaD) + pl.dPhi;
    const Rotation r = meridianRotation(m.theta, turn, pl.dTheta);
    tuft.points.resize(m.count);
    for (std::size_t i = 0; i < m.count; ++i) tuft.points[i] = r * (m.points[i] - h);
    Vec3 shift = h;
    if (const auto hit = head.scalpPoint(tuft.points[0])) shift = hit->point - tuft.points[0];
    if (fill.followScalp) {
      // Each point keeps the parent point's height above the scalp, measured along the rays
      // from H: on a head that is not round (a nape narrower than the back of the head) the
      // rigid rotation would carry the stroke into it. A point whose ray misses the head on
      // either side stays where the rigid rotation put it.
      for (std::size_t i = 0; i < m.count; ++i) {
        const auto after = head.scalpPoint(tuft.points[i]);
        if (after && !std::isnan(m.heights[i]))
          tuft.points[i] = after->point + glm::normalize(tuft.points[i]) * m.heights[i];
        else
          tuft.points[i] += shift;
      }
      keepPolygonLength(m.points, tuft.points);
      // Spacing the points out again can leave one of them just under a curved scalp: it goes
      // back to its height above it.
      for (std::size_t i = 1; i < m.count; ++i) {
        const Vec3 to = tuft.points[i] - h;
        const auto under = head.scalpPoint(to);
        if (under && !std::isnan(m.heights[i]) && glm::length(to) < glm::length(under->point - h))
          tuft.points[i] = under->point + glm::normalize(to) * std::max(m.heights[i], 0.0);
      }
    } else {
      for (Vec3& v : tuft.points) v += shift;
    }
    (crown ? result.crown : result.neck).push_back(std::move(tuft));
  }
  return result;
}

} // namespace tuft
