#include "project_validation.h"

#include "json_io.h"
#include "tuft/error.h"
#include "tuft/keep_outside.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace tuft {

namespace project_rules {

namespace {

namespace fs = std::filesystem;

constexpr double kMaxAngleDegrees = 90.0;
constexpr double kMaxRadiusTolerance = 1.0;
// Coordinates are bounded so that differences and squared lengths of any two points stay far
// from overflow; 1e9 is a kilometre even in micrometres.
constexpr double kMaxCoordinate = 1e9;
constexpr const char* kMaxCoordinateText = "-1e9..1e9";
// The smallest f (settings.f): a few units in the last place of a coordinate of 1e9, so that P_0
// is never S_1 again.
constexpr double kMinBurying = 1e-6;
// The largest diameterScale: D = d diameterScale stays within 1e8.
constexpr double kMaxDiameterScale = 1e6;
// The distance under which makeCurve and buriedRoot (stroke.cpp) call two points the same.
constexpr double kCoincidence = 1e-12;
constexpr std::array<const char*, 6> kAxes{"+x", "-x", "+y", "-y", "+z", "-z"};
// The ranges of the rig and spring keys (rig_settings.h; VRMC_springBone's own for stiffness,
// gravityPower and dragForce, docs/rig.md).
constexpr double kMaxJointSpacing = 1e6;
constexpr double kMaxStiffness = 4.0;
constexpr double kMaxGravityPower = 2.0;
constexpr double kMaxHitRadiusScale = 4.0;
// gravityDir is a direction: unit within this, so that it is used as written, never rescaled.
constexpr double kUnitTolerance = 1e-6;

int axisIndex(const std::string& text) {
  for (std::size_t i = 0; i < kAxes.size(); ++i)
    if (text == kAxes[i]) return static_cast<int>(i);
  return -1;
}

// ASCII only: <cctype> follows the C locale, which a GUI may set from the environment.
bool asciiAlnum(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// Is `inner` (canonical) `outer` (canonical) or inside it?
bool isWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue; // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

} // namespace

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string quoted(const std::string& text) {
  return json_io::describe(json_io::Json(text));
}

std::string outsideReason(const std::string& value, IntRange range) {
  return value + " is outside " + std::to_string(range.lo) + ".." + std::to_string(range.hi);
}

std::string versionReason(const std::string& value) {
  return "unknown format version " + value + " (this program reads " +
         std::to_string(kProjectFormatVersion) + ")";
}

Rules::Rules(std::string source, std::string baseDir)
    : source_(std::move(source)), baseDir_(std::move(baseDir)) {}

void Rules::fail(const std::string& path, const std::string& reason) const {
  throw InvalidInput(source_ + ": " + (path.empty() ? "top level" : path) + ": " + reason);
}

void Rules::integer(std::int64_t value, IntRange range, const std::string& path,
                    const RangeReason& reason) const {
  if (value < range.lo || value > range.hi) fail(path, reason(std::to_string(value), range));
}

void Rules::finite(double value, const std::string& path) const {
  if (!std::isfinite(value)) fail(path, "expected a finite number");
}

void Rules::positive(double value, const std::string& path) const {
  finite(value, path);
  if (!(value > 0.0)) fail(path, json_io::formatNumber(value) + " is not greater than 0");
}

// (0, high]
void Rules::positiveUpTo(double value, double high, const std::string& path) const {
  finite(value, path);
  if (!(value > 0.0 && value <= high))
    fail(path,
         json_io::formatNumber(value) + " is outside (0, " + json_io::formatNumber(high) + "]");
}

// [lo, hi], or [lo, hi) with openHigh; the range as the message shows it.
void Rules::realRange(double value, double lo, double hi, const char* range,
                      const std::string& path, bool openHigh) const {
  finite(value, path);
  if (value < lo || value > hi || (openHigh && !(value < hi)))
    fail(path, json_io::formatNumber(value) + " is outside " + range);
}

void Rules::point(const Vec3& p, const std::string& path) const {
  for (int i = 0; i < 3; ++i) {
    const std::string where = element(path, static_cast<std::size_t>(i));
    finite(p[i], where);
    if (std::abs(p[i]) > kMaxCoordinate)
      fail(where, json_io::formatNumber(p[i]) + " is outside " + kMaxCoordinateText);
  }
}

void Rules::text(const std::string& value, const std::string& path) const {
  if (!json_io::validUtf8(value)) fail(path, "not valid UTF-8");
}

void Rules::version(int value) const {
  if (value != kProjectFormatVersion) fail("version", versionReason(std::to_string(value)));
}

void Rules::projectName(const std::string& name) const {
  text(name, "name");
}

void Rules::head(const HeadReference& head) {
  text(head.builtin, "head.builtin");
  text(head.path, "head.path");
  const bool hasBuiltin = !head.builtin.empty();
  const bool hasPath = !head.path.empty();
  if (hasBuiltin && hasPath) fail("head", "give either builtin or path, not both");
  if (!hasBuiltin && !hasPath) fail("head", "give either builtin or path");
  if (hasBuiltin) builtinName(head.builtin);
  if (hasPath) headPath(head.path);
  orientation(head.up, head.front);
  transform(head.transform);
  if (head.center) point(*head.center, "head.center");
  center_ = head.center;
}

void Rules::settings(const ProjectSettings& settings) const {
  // The ranges the sweep can do with coordinates up to 1e9: f moves P_0 at least a few units
  // in the last place of such a coordinate, and never beyond twice its range; D stays a
  // length of that range (and its mesh within float range, as every writer stores it).
  positive(settings.f, "settings.f");
  if (settings.f < kMinBurying || settings.f > kMaxCoordinate)
    fail("settings.f", json_io::formatNumber(settings.f) + " is outside 1e-6..1e9");
  positive(settings.diameterScale, "settings.diameterScale");
  positiveUpTo(settings.diameterScale, kMaxDiameterScale, "settings.diameterScale");
  if (settings.k) positive(*settings.k, "settings.k");
  const SweepOptions& sweep = settings.sweep;
  integer(sweep.sides, kSidesRange, "settings.sides");
  positiveUpTo(sweep.maxAngleDegrees, kMaxAngleDegrees, "settings.sampling.maxAngleDegrees");
  positiveUpTo(sweep.radiusTolerance, kMaxRadiusTolerance, "settings.sampling.radiusTolerance");
  integer(sweep.minSamplesPerSegment, kMinSamplesRange, "settings.sampling.minSamplesPerSegment");
  integer(sweep.maxDepth, kMaxDepthRange, "settings.sampling.maxDepth");
  if (settings.rig) rig(*settings.rig, "settings.rig");
  if (settings.spring) {
    const SpringSettings& all = *settings.spring;
    spring({all.stiffness, all.gravityPower, all.gravityDir, all.dragForce, all.hitRadiusScale},
           "settings.spring");
  }
}

void Rules::rig(const RigSettings& rig, const std::string& path) const {
  // Two ways of saying one thing (docs/project-format.md, "rig").
  if (rig.joints && rig.jointSpacing) fail(path, "give either joints or jointSpacing, not both");
  if (rig.joints) integer(*rig.joints, kRigJointsRange, member(path, "joints"));
  if (rig.jointSpacing)
    positiveUpTo(*rig.jointSpacing, kMaxJointSpacing, member(path, "jointSpacing"));
}

void Rules::spring(const SpringOverrides& spring, const std::string& path) const {
  if (spring.stiffness)
    realRange(*spring.stiffness, 0.0, kMaxStiffness, "0..4", member(path, "stiffness"));
  if (spring.gravityPower)
    realRange(*spring.gravityPower, 0.0, kMaxGravityPower, "0..2", member(path, "gravityPower"));
  if (spring.gravityDir) {
    const std::string where = member(path, "gravityDir");
    const Vec3& d = *spring.gravityDir;
    for (int i = 0; i < 3; ++i) finite(d[i], element(where, static_cast<std::size_t>(i)));
    const double length = glm::length(d);
    if (!(std::abs(length - 1.0) <= kUnitTolerance))
      fail(where, "must be a unit vector, its length is " + json_io::formatNumber(length));
  }
  if (spring.dragForce) realRange(*spring.dragForce, 0.0, 1.0, "0..1", member(path, "dragForce"));
  if (spring.hitRadiusScale)
    realRange(*spring.hitRadiusScale, 0.0, kMaxHitRadiusScale, "0..4",
              member(path, "hitRadiusScale"));
}

void Rules::tuftCount(std::size_t count) const {
  if (count > kMaxTufts)
    fail("tufts",
         std::to_string(count) + " tufts, at most " + std::to_string(kMaxTufts) + " are allowed");
}

void Rules::fillCount(std::size_t count) const {
  if (count > kMaxFills)
    fail("fills",
         std::to_string(count) + " fills, at most " + std::to_string(kMaxFills) + " are allowed");
}

void Rules::pointCount(std::size_t count, const std::string& path) const {
  if (count < 2) fail(path, "a tuft needs at least 2 control points");
  if (count > kMaxControlPoints)
    fail(path, std::to_string(count) + " control points, at most " +
                   std::to_string(kMaxControlPoints) + " are allowed");
}

void Rules::tuft(const Tuft& tuft, std::size_t index) {
  const std::string path = element("tufts", index);
  identity(tuft.id, index, "tufts", tuftIndex_, member(path, "id"));
  text(tuft.name, member(path, "name"));
  const std::string pointsPath = member(path, "points");
  pointCount(tuft.points.size(), pointsPath);
  for (std::size_t i = 0; i < tuft.points.size(); ++i) {
    const std::string where = element(pointsPath, i);
    point(tuft.points[i], where);
    // The same tolerance as the stroke: a point the curve would refuse is refused here.
    if (i > 0 && !(glm::length(tuft.points[i] - tuft.points[i - 1]) > kCoincidence))
      fail(where, "coincides with the previous point");
    // P_0 is S_1 moved towards H (paper section 3.1): there is no direction when S_1 is H.
    if (i == 0 && center_ && !(glm::length(tuft.points[0] - *center_) > kCoincidence))
      fail(where, "coincides with head.center");
  }
  integer(tuft.d, kParameterRange, member(path, "d"));
  integer(tuft.p, kParameterRange, member(path, "p"));
  if (tuft.profile != ProfileShape::Smooth && tuft.profile != ProfileShape::Linear &&
      tuft.profile != ProfileShape::Curve)
    fail(member(path, "profile"), "not a known profile shape");
  if (tuft.fill) integer(*tuft.fill, kIdRange, member(path, "fill"));
  profileCurve(tuft, path);
  style(tuft.style, path);
  if (tuft.keepOutside)
    realRange(*tuft.keepOutside, 0.0, kMaxOutsideMargin, "0..10", member(path, "keepOutside"));
  if (tuft.rig) rig(*tuft.rig, member(path, "rig"));
  if (tuft.spring) spring(*tuft.spring, member(path, "spring"));
  if (tuft.mirrorOf) integer(*tuft.mirrorOf, kIdRange, member(path, "mirrorOf"));
}

void Rules::twins(const std::vector<Tuft>& tufts) const {
  for (std::size_t i = 0; i < tufts.size(); ++i) {
    if (!tufts[i].mirrorOf) continue;
    const std::int32_t twin = *tufts[i].mirrorOf;
    const std::string where = member(element("tufts", i), "mirrorOf");
    if (twin == tufts[i].id) fail(where, "names the tuft itself (a twin is another tuft)");
    const auto it = tuftIndex_.find(twin);
    if (it == tuftIndex_.end()) fail(where, "no tuft with id " + std::to_string(twin));
    const Tuft& other = tufts[it->second];
    if (other.mirrorOf != tufts[i].id)
      fail(where, "tuft " + std::to_string(twin) + " (" + element("tufts", it->second) +
                      ") does not name tuft " + std::to_string(tufts[i].id) +
                      " back in its mirrorOf (twins name each other)");
  }
}

// The profile curve (docs/styles.md): kept while another profile is chosen, so that an editor
// can switch back, and checked whenever it is there.
void Rules::profileCurve(const Tuft& tuft, const std::string& path) const {
  const std::string where = member(path, "profileCurve");
  if (tuft.profileCurve.empty()) {
    if (tuft.profile == ProfileShape::Curve) fail(where, "required when profile is \"curve\"");
    return;
  }
  if (tuft.profileCurve.size() > kMaxProfileCurveValues)
    fail(where, std::to_string(tuft.profileCurve.size()) + " values, at most " +
                    std::to_string(kMaxProfileCurveValues) + " are allowed");
  for (std::size_t i = 0; i < tuft.profileCurve.size(); ++i) {
    const double v = tuft.profileCurve[i];
    finite(v, element(where, i));
    // 0 inside the tuft would cut it in two; the curve is relative to D, which is the widest.
    if (!(v > 0.0 && v <= 1.0))
      fail(element(where, i), json_io::formatNumber(v) + " is outside (0, 1]");
  }
}

// The ranges of tuft/style.h (checkStyle), with JSON paths.
void Rules::style(const TuftStyle& style, const std::string& path) const {
  if (!crossSectionFromName(crossSectionName(style.shape)))
    fail(member(path, "shape"), "not a known cross-section shape");
  realRange(style.flatness, 0.0, 1.0, "0..1", member(path, "flatness"));
  realRange(style.twist, -kMaxTwistDegrees, kMaxTwistDegrees, "-3600..3600", member(path, "twist"));
  const std::string curl = member(path, "curl");
  if (!curlFromName(curlName(style.curl.kind))) fail(member(curl, "kind"), "not a known curl kind");
  realRange(style.curl.amplitude, 0.0, kMaxCurlAmplitude, "0..10", member(curl, "amplitude"));
  realRange(style.curl.turns, -kMaxCurlTurns, kMaxCurlTurns, "-20..20", member(curl, "turns"));
  realRange(style.curl.start, 0.0, 1.0, "[0, 1)", member(curl, "start"), true);
}

void Rules::fill(const Fill& fill, std::size_t index) {
  const std::string path = element("fills", index);
  identity(fill.id, index, "fills", fillIndex_, member(path, "id"));
  text(fill.name, member(path, "name"));
  tuftReference(fill.start, member(path, "start"));
  tuftReference(fill.end, member(path, "end"));
  integer(fill.mW, kParameterRange, member(path, "mW"));
  integer(fill.mU, kParameterRange, member(path, "mU"));
  integer(fill.mD, kParameterRange, member(path, "mD"));
  if (fill.keepOutside)
    realRange(*fill.keepOutside, 0.0, kMaxOutsideMargin, "0..10", member(path, "keepOutside"));
  if (!fillDirectionFromName(fillDirectionName(fill.direction)))
    fail(member(path, "direction"), "not a known fill direction");
  if (fill.rig) rig(*fill.rig, member(path, "rig"));
  if (fill.spring) spring(*fill.spring, member(path, "spring"));
}

void Rules::groupCount(std::size_t count) const {
  if (count > kMaxTufts)
    fail("groups",
         std::to_string(count) + " groups, at most " + std::to_string(kMaxTufts) + " are allowed");
}

void Rules::groupSize(std::size_t count, const std::string& path) const {
  if (count > kMaxTufts)
    fail(path,
         std::to_string(count) + " tufts, at most " + std::to_string(kMaxTufts) + " are allowed");
}

void Rules::groups(const std::vector<TuftGroup>& groups) const {
  groupCount(groups.size());
  std::unordered_map<std::int32_t, std::size_t> ids;
  // Where each tuft is listed: the group's index and the member's.
  std::unordered_map<std::int32_t, std::pair<std::size_t, std::size_t>> listed;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const TuftGroup& group = groups[i];
    const std::string path = element("groups", i);
    const std::string idPath = member(path, "id");
    integer(group.id, kIdRange, idPath);
    const auto [same, fresh] = ids.emplace(group.id, i);
    if (!fresh)
      fail(idPath, "duplicate id " + std::to_string(group.id) + " (also " +
                       element("groups", same->second) + ")");
    text(group.name, member(path, "name"));
    const std::string at = member(path, "tufts");
    groupSize(group.tufts.size(), at);
    for (std::size_t j = 0; j < group.tufts.size(); ++j) {
      const std::int32_t id = group.tufts[j];
      const std::string where = element(at, j);
      tuftReference(id, where);
      const auto [it, first] = listed.emplace(id, std::make_pair(i, j));
      if (first) continue;
      const auto [otherGroup, otherIndex] = it->second;
      const std::string other = element(member(element("groups", otherGroup), "tufts"), otherIndex);
      if (otherGroup == i)
        fail(where, "tuft " + std::to_string(id) + " is listed twice in group " +
                        std::to_string(group.id) + " (also " + other + ")");
      fail(where, "tuft " + std::to_string(id) + " is in group " + std::to_string(group.id) +
                      " and in group " + std::to_string(groups[otherGroup].id) + " (" + other +
                      "); a tuft is in one group at most");
    }
  }
}

void Rules::identity(std::int32_t id, std::size_t index, const char* list,
                     std::unordered_map<std::int32_t, std::size_t>& seen, const std::string& path) {
  integer(id, kIdRange, path);
  const auto [it, inserted] = seen.emplace(id, index);
  if (!inserted)
    fail(path, "duplicate id " + std::to_string(id) + " (also " + element(list, it->second) + ")");
}

void Rules::tuftReference(std::int32_t id, const std::string& path) const {
  integer(id, kIdRange, path);
  if (tuftIndex_.count(id) == 0) fail(path, "no tuft with id " + std::to_string(id));
}

void Rules::builtinName(const std::string& name) const {
  // Builtin names become file names under the data folder: keep them plain.
  for (const char c : name)
    if (!asciiAlnum(c) && c != '-' && c != '_')
      fail("head.builtin",
           quoted(name) + " is not a builtin head name (letters, digits, '-' and '_')");
}

void Rules::headPath(const std::string& text) const {
  const std::string where = "head.path";
  const std::string shown = "'" + text + "'";
  if (text.find('\0') != std::string::npos) fail(where, "contains a NUL character");
  const fs::path path(text);
  // A project folder must stay movable: the head goes with it, so it must be inside it.
  if (path.is_absolute() || text.front() == '/')
    fail(where, shown + " is absolute (give it relative to the project folder)");
  for (const fs::path& part : path)
    if (part == "..") fail(where, shown + " leaves the project folder ('..' is not allowed)");
  if (baseDir_.empty()) return;

  const fs::path full = fs::path(baseDir_) / path;
  std::error_code error;
  const fs::file_status status = fs::status(full, error);
  if (status.type() == fs::file_type::not_found) fail(where, "no such file " + shown);
  if (error) fail(where, "cannot check " + shown + ": " + error.message());
  // Lexically inside, but a symbolic link may still lead out of the folder.
  const fs::path resolved = fs::canonical(full, error);
  const fs::path base = error ? fs::path() : fs::canonical(baseDir_, error);
  if (error) fail(where, "cannot check " + shown + ": " + error.message());
  if (!isWithin(resolved, base)) fail(where, shown + " points outside the project folder");
  if (fs::is_directory(status)) fail(where, shown + " is a directory");
}

void Rules::orientation(const std::string& up, const std::string& front) const {
  const int upAxis = axisIndex(up);
  if (upAxis < 0) fail("head.up", "expected one of +x, -x, +y, -y, +z, -z, got " + quoted(up));
  const int frontAxis = axisIndex(front);
  if (frontAxis < 0)
    fail("head.front", "expected one of +x, -x, +y, -y, +z, -z, got " + quoted(front));
  if (upAxis / 2 == frontAxis / 2)
    fail("head.front", quoted(front) + " is parallel to head.up " + quoted(up));
}

void Rules::transform(const std::array<double, 16>& m) const {
  for (std::size_t i = 0; i < m.size(); ++i) finite(m[i], element("head.transform", i));
  if (m[12] != 0.0 || m[13] != 0.0 || m[14] != 0.0 || m[15] != 1.0)
    fail("head.transform", "the last row must be 0, 0, 0, 1 (an affine transform)");
  // Row-major: the linear part is m[0..2], m[4..6], m[8..10].
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  double scale = 0.0;
  for (const int i : {0, 1, 2, 4, 5, 6, 8, 9, 10}) scale = std::max(scale, std::abs(m[i]));
  // Relative to the matrix's size, so that a uniformly small or large scale is still fine.
  if (!(std::abs(det) > 1e-12 * scale * scale * scale))
    fail("head.transform", "the linear part is singular (it flattens the head)");
}

} // namespace project_rules

void validateProject(const Project& project, const std::string& source,
                     const std::string& baseDir) {
  project_rules::Rules rules(source, baseDir);
  rules.version(project.version);
  rules.projectName(project.name);
  rules.head(project.head);
  rules.settings(project.settings);
  rules.tuftCount(project.tufts.size());
  for (std::size_t i = 0; i < project.tufts.size(); ++i) rules.tuft(project.tufts[i], i);
  rules.twins(project.tufts);
  rules.fillCount(project.fills.size());
  for (std::size_t i = 0; i < project.fills.size(); ++i) rules.fill(project.fills[i], i);
  rules.references(project.references);
  rules.groups(project.groups);
}

} // namespace tuft
