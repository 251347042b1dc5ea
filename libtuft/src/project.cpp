#include "tuft/project.h"

#include "json_io.h"
#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <system_error>
#include <unordered_map>

namespace tuft {

namespace {

using json_io::Json;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// The rules. Every range below is the one the consumers of the value accept (sweep.cpp's
// option checks, the integer parameters of spec 1 and 2), so that a project that loads can
// always be swept.

struct IntRange {
  std::int64_t lo;
  std::int64_t hi;
};

constexpr IntRange kParameterRange{1, 100}; // d, p (spec 1), m_W, m_U, m_D (spec 2)
constexpr IntRange kIdRange{1, std::numeric_limits<std::int32_t>::max()};
constexpr IntRange kSeedRange{0, std::numeric_limits<std::uint32_t>::max()};
constexpr IntRange kIntRange{std::numeric_limits<int>::min(), std::numeric_limits<int>::max()};
constexpr IntRange kSidesRange{3, 64};
constexpr IntRange kMinSamplesRange{1, 64};
constexpr IntRange kMaxDepthRange{0, 12};
constexpr double kMaxAngleDegrees = 90.0;
constexpr double kMaxRadiusTolerance = 1.0;
// Coordinates are bounded so that differences and squared lengths of any two points stay far
// from overflow; 1e9 is a kilometre even in micrometres.
constexpr double kMaxCoordinate = 1e9;
constexpr const char* kMaxCoordinateText = "-1e9..1e9";
// The distance under which makeCurve and buriedRoot (stroke.cpp) call two points the same.
constexpr double kCoincidence = 1e-12;
// A project file of the largest allowed size (kMaxTufts tufts of many points) stays far below
// this; anything larger is not a project file.
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

constexpr const char* kFormatName = "tuft-project";
constexpr std::array<const char*, 6> kAxes{"+x", "-x", "+y", "-y", "+z", "-z"};

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string quoted(const std::string& text) {
  return json_io::describe(Json(text));
}

std::string outsideReason(const std::string& value, IntRange range) {
  return value + " is outside " + std::to_string(range.lo) + ".." + std::to_string(range.hi);
}

std::string versionReason(const std::string& value) {
  return "unknown format version " + value + " (this program reads " +
         std::to_string(kProjectFormatVersion) + ")";
}

using RangeReason = std::function<std::string(const std::string&, IntRange)>;

bool validUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    std::size_t length = 0;
    unsigned lowest = 0; // the smallest code point of that length: anything less is overlong
    unsigned code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2, lowest = 0x80, code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, lowest = 0x800, code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, lowest = 0x10000, code = c & 0x07;
    } else {
      return false;
    }
    if (i + length > n) return false;
    for (std::size_t k = 1; k < length; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    if (code < lowest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += length;
  }
  return true;
}

int axisIndex(const std::string& text) {
  for (std::size_t i = 0; i < kAxes.size(); ++i)
    if (text == kAxes[i]) return static_cast<int>(i);
  return -1;
}

std::string colorText(const Color& color) {
  static const char* const digits = "0123456789abcdef";
  std::string text = "#";
  for (const std::uint8_t channel : {color.r, color.g, color.b}) {
    text += digits[channel >> 4];
    text += digits[channel & 0xF];
  }
  return text;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<Color> parseColor(const std::string& text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  std::array<std::uint8_t, 3> channels{};
  for (std::size_t i = 0; i < 3; ++i) {
    const int high = hexDigit(text[1 + 2 * i]);
    const int low = hexDigit(text[2 + 2 * i]);
    if (high < 0 || low < 0) return std::nullopt;
    channels[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  return Color{channels[0], channels[1], channels[2]};
}

// ASCII only: <cctype> follows the C locale, which a GUI may set from the environment.
char asciiLower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}
bool asciiAlnum(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// Edit distance (case-insensitive), to suggest the key a typo meant.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = asciiLower(a[i - 1]) == asciiLower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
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

// The semantic rules, shared by parseProject (after each part has been read) and
// validateProject (on the structs), so that both report the same problem with the same words.
// Parts are checked in file order: version, name, head, settings, tufts, fills.
class Rules {
public:
  Rules(std::string source, std::string baseDir)
      : source_(std::move(source)), baseDir_(std::move(baseDir)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw InvalidInput(source_ + ": " + (path.empty() ? "top level" : path) + ": " + reason);
  }

  void integer(std::int64_t value, IntRange range, const std::string& path,
               const RangeReason& reason = outsideReason) const {
    if (value < range.lo || value > range.hi) fail(path, reason(std::to_string(value), range));
  }

  void finite(double value, const std::string& path) const {
    if (!std::isfinite(value)) fail(path, "expected a finite number");
  }

  void positive(double value, const std::string& path) const {
    finite(value, path);
    if (!(value > 0.0)) fail(path, json_io::formatNumber(value) + " is not greater than 0");
  }

  // (0, high]
  void positiveUpTo(double value, double high, const std::string& path) const {
    finite(value, path);
    if (!(value > 0.0 && value <= high))
      fail(path,
           json_io::formatNumber(value) + " is outside (0, " + json_io::formatNumber(high) + "]");
  }

  // [lo, hi], or [lo, hi) with openHigh; the range as the message shows it.
  void realRange(double value, double lo, double hi, const char* range, const std::string& path,
                 bool openHigh = false) const {
    finite(value, path);
    if (value < lo || value > hi || (openHigh && !(value < hi)))
      fail(path, json_io::formatNumber(value) + " is outside " + range);
  }

  void point(const Vec3& p, const std::string& path) const {
    for (int i = 0; i < 3; ++i) {
      const std::string where = element(path, static_cast<std::size_t>(i));
      finite(p[i], where);
      if (std::abs(p[i]) > kMaxCoordinate)
        fail(where, json_io::formatNumber(p[i]) + " is outside " + kMaxCoordinateText);
    }
  }

  void text(const std::string& value, const std::string& path) const {
    if (!validUtf8(value)) fail(path, "not valid UTF-8");
  }

  void version(int value) const {
    if (value != kProjectFormatVersion) fail("version", versionReason(std::to_string(value)));
  }

  void projectName(const std::string& name) const { text(name, "name"); }

  void head(const HeadReference& head) {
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

  void settings(const ProjectSettings& settings) const {
    positive(settings.f, "settings.f");
    positive(settings.diameterScale, "settings.diameterScale");
    if (settings.k) positive(*settings.k, "settings.k");
    const SweepOptions& sweep = settings.sweep;
    integer(sweep.sides, kSidesRange, "settings.sides");
    positiveUpTo(sweep.maxAngleDegrees, kMaxAngleDegrees, "settings.sampling.maxAngleDegrees");
    positiveUpTo(sweep.radiusTolerance, kMaxRadiusTolerance, "settings.sampling.radiusTolerance");
    integer(sweep.minSamplesPerSegment, kMinSamplesRange, "settings.sampling.minSamplesPerSegment");
    integer(sweep.maxDepth, kMaxDepthRange, "settings.sampling.maxDepth");
  }

  void tuftCount(std::size_t count) const {
    if (count > kMaxTufts)
      fail("tufts",
           std::to_string(count) + " tufts, at most " + std::to_string(kMaxTufts) + " are allowed");
  }

  void pointCount(std::size_t count, const std::string& path) const {
    if (count < 2) fail(path, "a tuft needs at least 2 control points");
    if (count > kMaxControlPoints)
      fail(path, std::to_string(count) + " control points, at most " +
                     std::to_string(kMaxControlPoints) + " are allowed");
  }

  void tuft(const Tuft& tuft, std::size_t index) {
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
      // P_0 is S_1 moved towards H (spec 1.1): there is no direction when S_1 is H.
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
  }

  // The profile curve (docs/styles.md): kept while another profile is chosen, so that an editor
  // can switch back, and checked whenever it is there.
  void profileCurve(const Tuft& tuft, const std::string& path) const {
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
  void style(const TuftStyle& style, const std::string& path) const {
    if (!crossSectionFromName(crossSectionName(style.shape)))
      fail(member(path, "shape"), "not a known cross-section shape");
    realRange(style.flatness, 0.0, 1.0, "0..1", member(path, "flatness"));
    realRange(style.twist, -kMaxTwistDegrees, kMaxTwistDegrees, "-3600..3600",
              member(path, "twist"));
    const std::string curl = member(path, "curl");
    if (!curlFromName(curlName(style.curl.kind)))
      fail(member(curl, "kind"), "not a known curl kind");
    realRange(style.curl.amplitude, 0.0, kMaxCurlAmplitude, "0..10", member(curl, "amplitude"));
    realRange(style.curl.turns, -kMaxCurlTurns, kMaxCurlTurns, "-20..20", member(curl, "turns"));
    realRange(style.curl.start, 0.0, 1.0, "[0, 1)", member(curl, "start"), true);
  }

  void fill(const Fill& fill, std::size_t index) {
    const std::string path = element("fills", index);
    identity(fill.id, index, "fills", fillIndex_, member(path, "id"));
    text(fill.name, member(path, "name"));
    tuftReference(fill.start, member(path, "start"));
    tuftReference(fill.end, member(path, "end"));
    integer(fill.mW, kParameterRange, member(path, "mW"));
    integer(fill.mU, kParameterRange, member(path, "mU"));
    integer(fill.mD, kParameterRange, member(path, "mD"));
  }

private:
  void identity(std::int32_t id, std::size_t index, const char* list,
                std::unordered_map<std::int32_t, std::size_t>& seen, const std::string& path) {
    integer(id, kIdRange, path);
    const auto [it, inserted] = seen.emplace(id, index);
    if (!inserted)
      fail(path,
           "duplicate id " + std::to_string(id) + " (also " + element(list, it->second) + ")");
  }

  void tuftReference(std::int32_t id, const std::string& path) const {
    integer(id, kIdRange, path);
    if (tuftIndex_.count(id) == 0) fail(path, "no tuft with id " + std::to_string(id));
  }

  void builtinName(const std::string& name) const {
    // Builtin names become file names under the data folder: keep them plain.
    for (const char c : name)
      if (!asciiAlnum(c) && c != '-' && c != '_')
        fail("head.builtin",
             quoted(name) + " is not a builtin head name (letters, digits, '-' and '_')");
  }

  void headPath(const std::string& text) const {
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

  void orientation(const std::string& up, const std::string& front) const {
    const int upAxis = axisIndex(up);
    if (upAxis < 0) fail("head.up", "expected one of +x, -x, +y, -y, +z, -z, got " + quoted(up));
    const int frontAxis = axisIndex(front);
    if (frontAxis < 0)
      fail("head.front", "expected one of +x, -x, +y, -y, +z, -z, got " + quoted(front));
    if (upAxis / 2 == frontAxis / 2)
      fail("head.front", quoted(front) + " is parallel to head.up " + quoted(up));
  }

  void transform(const std::array<double, 16>& m) const {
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

  std::string source_;
  std::string baseDir_;
  std::optional<Vec3> center_;
  std::unordered_map<std::int32_t, std::size_t> tuftIndex_;
  std::unordered_map<std::int32_t, std::size_t> fillIndex_;
};

// ---------------------------------------------------------------------------------------------
// JSON to structs: types and structure here, values through Rules.

class Reader {
public:
  explicit Reader(Rules& rules) : rules_(rules) {}

  Project project(const Json& root) {
    object(root, "");
    Project project;
    const Json* format = find(root, "format");
    if (!format) rules_.fail("format", "required key is missing (is this a tuft project?)");
    if (!format->is_string() || format->get_ref<const std::string&>() != kFormatName)
      rules_.fail("format", "expected " + quoted(kFormatName) + ", got " + describe(*format));
    const Json* version = find(root, "version");
    if (!version) rules_.fail("version", "required key is missing");
    project.version = static_cast<int>(
        integer(*version, "version", kIntRange,
                [](const std::string& value, IntRange) { return versionReason(value); }));
    rules_.version(project.version);
    keys(root, "", {"format", "version", "name", "head", "settings", "tufts", "fills"});

    if (const Json* name = find(root, "name")) project.name = string(*name, "name");
    rules_.projectName(project.name);
    if (const Json* head = find(root, "head")) project.head = readHead(*head);
    rules_.head(project.head);
    if (const Json* settings = find(root, "settings")) project.settings = readSettings(*settings);
    rules_.settings(project.settings);

    if (const Json* tufts = find(root, "tufts")) {
      array(*tufts, "tufts");
      rules_.tuftCount(tufts->size());
      project.tufts.reserve(tufts->size());
      for (std::size_t i = 0; i < tufts->size(); ++i) {
        project.tufts.push_back(readTuft((*tufts)[i], element("tufts", i)));
        rules_.tuft(project.tufts.back(), i);
      }
    }
    if (const Json* fills = find(root, "fills")) {
      array(*fills, "fills");
      project.fills.reserve(fills->size());
      for (std::size_t i = 0; i < fills->size(); ++i) {
        project.fills.push_back(readFill((*fills)[i], element("fills", i)));
        rules_.fill(project.fills.back(), i);
      }
    }
    return project;
  }

private:
  static std::string describe(const Json& value) { return json_io::describe(value); }

  static std::string describeSized(const Json& value) {
    if (value.is_array()) return "an array of length " + std::to_string(value.size());
    return describe(value);
  }

  static const Json* find(const Json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const Json& required(const Json& object, const std::string& path, const char* key) const {
    const Json* value = find(object, key);
    if (!value) rules_.fail(member(path, key), "required key is missing");
    return *value;
  }

  void object(const Json& value, const std::string& path) const {
    if (!value.is_object()) rules_.fail(path, "expected an object, got " + describe(value));
  }

  void array(const Json& value, const std::string& path) const {
    if (!value.is_array()) rules_.fail(path, "expected an array, got " + describe(value));
  }

  // Unknown keys are errors, not ignored: a misspelt optional key would otherwise silently
  // fall back to its default.
  void keys(const Json& object, const std::string& path,
            std::initializer_list<const char*> known) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string& key = it.key();
      if (std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
        continue;
      const char* closest = nullptr;
      std::size_t best = 3; // suggest only near misses
      for (const char* k : known) {
        const std::size_t distance = editDistance(key, k);
        if (distance < best) best = distance, closest = k;
      }
      std::string reason = "unknown key";
      if (closest) {
        reason += " (did you mean " + quoted(closest) + "?)";
      } else {
        reason += " (expected one of:";
        bool first = true;
        for (const char* k : known) reason += (first ? " " : ", ") + std::string(k), first = false;
        reason += ")";
      }
      // The key may be long or odd; the path shows it as written, cut to a readable length.
      rules_.fail(member(path, key.size() > 40 ? key.substr(0, 40) + "..." : key), reason);
    }
  }

  std::int64_t integer(const Json& value, const std::string& path, IntRange range,
                       const RangeReason& reason = outsideReason) const {
    const auto expected = [&] { rules_.fail(path, "expected an integer, got " + describe(value)); };
    if (value.is_number_unsigned()) {
      const std::uint64_t u = value.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(range.hi))
        rules_.fail(path, reason(std::to_string(u), range));
      return static_cast<std::int64_t>(u);
    }
    if (value.is_number_integer()) {
      const std::int64_t i = value.get<std::int64_t>();
      if (i < range.lo || i > range.hi) rules_.fail(path, reason(std::to_string(i), range));
      return i;
    }
    if (!value.is_number_float()) expected();
    // 50.0 is the integer 50: JSON does not tell integers from reals.
    const double d = value.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) expected();
    if (d < static_cast<double>(range.lo) || d > static_cast<double>(range.hi))
      rules_.fail(path, reason(json_io::formatNumber(d), range));
    return static_cast<std::int64_t>(d);
  }

  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) rules_.fail(path, "expected a finite number");
    const double d = value.get<double>();
    rules_.finite(d, path);
    return d;
  }

  Vec3 vec3(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3)
      rules_.fail(path, "expected [x, y, z], got " + describeSized(value));
    return Vec3(number(value[0], element(path, 0)), number(value[1], element(path, 1)),
                number(value[2], element(path, 2)));
  }

  std::string string(const Json& value, const std::string& path) const {
    if (!value.is_string()) rules_.fail(path, "expected a string, got " + describe(value));
    return value.get<std::string>();
  }

  bool boolean(const Json& value, const std::string& path) const {
    if (!value.is_boolean()) rules_.fail(path, "expected true or false, got " + describe(value));
    return value.get<bool>();
  }

  HeadReference readHead(const Json& value) const {
    const std::string path = "head";
    object(value, path);
    keys(value, path, {"builtin", "path", "up", "front", "transform", "center"});
    HeadReference head;
    const Json* builtin = find(value, "builtin");
    const Json* file = find(value, "path");
    if (builtin && file) rules_.fail(path, "give either builtin or path, not both");
    if (!builtin && !file) rules_.fail(path, "give either builtin or path");
    if (builtin) {
      head.builtin = string(*builtin, "head.builtin");
    } else {
      head.builtin.clear();
      head.path = string(*file, "head.path");
    }
    if (const Json* up = find(value, "up")) head.up = string(*up, "head.up");
    if (const Json* front = find(value, "front")) head.front = string(*front, "head.front");
    if (const Json* transform = find(value, "transform")) {
      if (!transform->is_array() || transform->size() != 16)
        rules_.fail("head.transform", "expected 16 numbers (a row-major 4x4 matrix), got " +
                                          describeSized(*transform));
      for (std::size_t i = 0; i < 16; ++i)
        head.transform[i] = number((*transform)[i], element("head.transform", i));
    }
    if (const Json* center = find(value, "center")) head.center = vec3(*center, "head.center");
    return head;
  }

  ProjectSettings readSettings(const Json& value) const {
    const std::string path = "settings";
    object(value, path);
    keys(value, path, {"f", "diameterScale", "k", "sides", "sampling"});
    ProjectSettings settings;
    if (const Json* f = find(value, "f")) settings.f = number(*f, "settings.f");
    if (const Json* scale = find(value, "diameterScale"))
      settings.diameterScale = number(*scale, "settings.diameterScale");
    if (const Json* k = find(value, "k")) settings.k = number(*k, "settings.k");
    if (const Json* sides = find(value, "sides"))
      settings.sweep.sides = static_cast<int>(integer(*sides, "settings.sides", kSidesRange));
    if (const Json* sampling = find(value, "sampling")) {
      const std::string at = "settings.sampling";
      object(*sampling, at);
      keys(*sampling, at,
           {"maxAngleDegrees", "radiusTolerance", "minSamplesPerSegment", "maxDepth"});
      SweepOptions& sweep = settings.sweep;
      if (const Json* angle = find(*sampling, "maxAngleDegrees"))
        sweep.maxAngleDegrees = number(*angle, member(at, "maxAngleDegrees"));
      if (const Json* tolerance = find(*sampling, "radiusTolerance"))
        sweep.radiusTolerance = number(*tolerance, member(at, "radiusTolerance"));
      if (const Json* samples = find(*sampling, "minSamplesPerSegment"))
        sweep.minSamplesPerSegment = static_cast<int>(
            integer(*samples, member(at, "minSamplesPerSegment"), kMinSamplesRange));
      if (const Json* depth = find(*sampling, "maxDepth"))
        sweep.maxDepth = static_cast<int>(integer(*depth, member(at, "maxDepth"), kMaxDepthRange));
    }
    return settings;
  }

  Tuft readTuft(const Json& value, const std::string& path) const {
    object(value, path);
    keys(value, path,
         {"id", "name", "points", "d", "p", "profile", "color", "fill", "profileCurve", "shape",
          "flatness", "twist", "curl"});
    Tuft tuft;
    tuft.id = static_cast<std::int32_t>(
        integer(required(value, path, "id"), member(path, "id"), kIdRange));
    if (const Json* name = find(value, "name")) tuft.name = string(*name, member(path, "name"));
    const std::string pointsPath = member(path, "points");
    const Json& points = required(value, path, "points");
    if (!points.is_array())
      rules_.fail(pointsPath, "expected an array of points, got " + describe(points));
    // The count first: a huge array is refused before its points are read.
    rules_.pointCount(points.size(), pointsPath);
    tuft.points.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      tuft.points.push_back(vec3(points[i], element(pointsPath, i)));
    if (const Json* d = find(value, "d"))
      tuft.d = static_cast<int>(integer(*d, member(path, "d"), kParameterRange));
    if (const Json* p = find(value, "p"))
      tuft.p = static_cast<int>(integer(*p, member(path, "p"), kParameterRange));
    if (const Json* profile = find(value, "profile")) {
      if (profile->is_string() && *profile == "smooth") {
        tuft.profile = ProfileShape::Smooth;
      } else if (profile->is_string() && *profile == "linear") {
        tuft.profile = ProfileShape::Linear;
      } else if (profile->is_string() && *profile == "curve") {
        tuft.profile = ProfileShape::Curve;
      } else {
        rules_.fail(member(path, "profile"),
                    "expected \"smooth\", \"linear\" or \"curve\", got " + describe(*profile));
      }
    }
    if (const Json* color = find(value, "color")) {
      const std::optional<Color> parsed =
          color->is_string() ? parseColor(color->get<std::string>()) : std::nullopt;
      if (!parsed)
        rules_.fail(member(path, "color"), "expected \"#rrggbb\", got " + describe(*color));
      tuft.color = *parsed;
    }
    if (const Json* fill = find(value, "fill"))
      tuft.fill = static_cast<std::int32_t>(integer(*fill, member(path, "fill"), kIdRange));
    readStyle(value, path, tuft);
    return tuft;
  }

  // The keys of docs/styles.md; each is optional and defaults to the paper's round tube.
  void readStyle(const Json& value, const std::string& path, Tuft& tuft) const {
    if (const Json* curve = find(value, "profileCurve")) {
      const std::string at = member(path, "profileCurve");
      array(*curve, at);
      if (curve->empty()) rules_.fail(at, "a profile curve needs at least 1 value");
      // The count first: a huge array is refused before its values are read.
      if (curve->size() > kMaxProfileCurveValues)
        rules_.fail(at, std::to_string(curve->size()) + " values, at most " +
                            std::to_string(kMaxProfileCurveValues) + " are allowed");
      for (std::size_t i = 0; i < curve->size(); ++i)
        tuft.profileCurve.push_back(number((*curve)[i], element(at, i)));
    }
    if (const Json* shape = find(value, "shape")) {
      const std::optional<CrossSectionShape> known =
          shape->is_string() ? crossSectionFromName(shape->get<std::string>()) : std::nullopt;
      if (!known)
        rules_.fail(member(path, "shape"), "expected \"round\", \"ellipse\", \"triangle\", "
                                           "\"diamond\" or \"crescent\", got " +
                                               describe(*shape));
      tuft.style.shape = *known;
    }
    if (const Json* flatness = find(value, "flatness"))
      tuft.style.flatness = number(*flatness, member(path, "flatness"));
    if (const Json* twist = find(value, "twist"))
      tuft.style.twist = number(*twist, member(path, "twist"));
    if (const Json* curl = find(value, "curl")) {
      const std::string at = member(path, "curl");
      object(*curl, at);
      keys(*curl, at, {"kind", "amplitude", "turns", "start"});
      const Json& kind = required(*curl, at, "kind");
      const std::optional<CurlKind> known =
          kind.is_string() ? curlFromName(kind.get<std::string>()) : std::nullopt;
      if (!known)
        rules_.fail(member(at, "kind"),
                    "expected \"none\", \"wave\" or \"spiral\", got " + describe(kind));
      tuft.style.curl.kind = *known;
      if (const Json* amplitude = find(*curl, "amplitude"))
        tuft.style.curl.amplitude = number(*amplitude, member(at, "amplitude"));
      if (const Json* turns = find(*curl, "turns"))
        tuft.style.curl.turns = number(*turns, member(at, "turns"));
      if (const Json* start = find(*curl, "start"))
        tuft.style.curl.start = number(*start, member(at, "start"));
    }
  }

  Fill readFill(const Json& value, const std::string& path) const {
    object(value, path);
    keys(value, path,
         {"id", "name", "start", "end", "mW", "mU", "mD", "random", "seed", "resample",
          "followScalp"});
    Fill fill;
    const auto id = [&](const char* key) {
      return static_cast<std::int32_t>(
          integer(required(value, path, key), member(path, key), kIdRange));
    };
    const auto density = [&](const char* key, int& out) {
      if (const Json* v = find(value, key))
        out = static_cast<int>(integer(*v, member(path, key), kParameterRange));
    };
    fill.id = id("id");
    if (const Json* name = find(value, "name")) fill.name = string(*name, member(path, "name"));
    fill.start = id("start");
    fill.end = id("end");
    density("mW", fill.mW);
    density("mU", fill.mU);
    density("mD", fill.mD);
    if (const Json* random = find(value, "random"))
      fill.random = boolean(*random, member(path, "random"));
    if (const Json* seed = find(value, "seed"))
      fill.seed = static_cast<std::uint32_t>(integer(*seed, member(path, "seed"), kSeedRange));
    if (const Json* resample = find(value, "resample"))
      fill.resample = boolean(*resample, member(path, "resample"));
    if (const Json* follow = find(value, "followScalp"))
      fill.followScalp = boolean(*follow, member(path, "followScalp"));
    return fill;
  }

  Rules& rules_;
};

// ---------------------------------------------------------------------------------------------
// Files.

std::string errorText(int error) {
  return std::generic_category().message(error);
}

// A temporary beside `path`: ".<name>.tmp-<pid>-<n>", unique per process and call, so that two
// saves of one project (two threads, two programs) never write the same temporary. Hidden,
// and named after its target like the exporters' temporaries, because a process killed
// between creating and renaming it cannot remove it: it must be recognisable for what it is
// and can never be mistaken for a project file (it does not end in .tuft.json).
std::string temporaryName(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++);
  return (target.parent_path() / name).string();
}

bool writeAll(int fd, const std::string& text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}

} // namespace

// ---------------------------------------------------------------------------------------------

bool HeadReference::operator==(const HeadReference& o) const {
  return builtin == o.builtin && path == o.path && up == o.up && front == o.front &&
         transform == o.transform && center == o.center;
}

bool ProjectSettings::operator==(const ProjectSettings& o) const {
  // Threads are a property of the machine, not of the hairstyle, and are not saved.
  return f == o.f && diameterScale == o.diameterScale && k == o.k && sweep.sides == o.sweep.sides &&
         sweep.maxAngleDegrees == o.sweep.maxAngleDegrees &&
         sweep.radiusTolerance == o.sweep.radiusTolerance &&
         sweep.minSamplesPerSegment == o.sweep.minSamplesPerSegment &&
         sweep.maxDepth == o.sweep.maxDepth;
}

bool Tuft::operator==(const Tuft& o) const {
  return id == o.id && name == o.name && points == o.points && d == o.d && p == o.p &&
         profile == o.profile && color == o.color && fill == o.fill &&
         profileCurve == o.profileCurve && style == o.style;
}

bool Fill::operator==(const Fill& o) const {
  return id == o.id && name == o.name && start == o.start && end == o.end && mW == o.mW &&
         mU == o.mU && mD == o.mD && random == o.random && seed == o.seed &&
         resample == o.resample && followScalp == o.followScalp;
}

bool Project::operator==(const Project& o) const {
  return version == o.version && name == o.name && head == o.head && settings == o.settings &&
         tufts == o.tufts && fills == o.fills;
}

const Tuft* Project::findTuft(std::int32_t id) const {
  for (const Tuft& tuft : tufts)
    if (tuft.id == id) return &tuft;
  return nullptr;
}

const Fill* Project::findFill(std::int32_t id) const {
  for (const Fill& fill : fills)
    if (fill.id == id) return &fill;
  return nullptr;
}

namespace {

// One past the largest id in use; when the largest is the largest int32, the smallest free
// positive id (there is one: a project has far fewer than 2^31 entries).
template <typename T> std::int32_t nextId(const std::vector<T>& items, const char* what) {
  std::int32_t largest = 0;
  for (const T& item : items) largest = std::max(largest, item.id);
  if (largest < std::numeric_limits<std::int32_t>::max()) return largest + 1;
  std::vector<std::int32_t> ids;
  ids.reserve(items.size());
  for (const T& item : items)
    if (item.id > 0) ids.push_back(item.id);
  std::sort(ids.begin(), ids.end());
  std::int32_t candidate = 1;
  for (const std::int32_t id : ids) {
    if (id > candidate) break;
    if (id == candidate) ++candidate;
  }
  if (candidate == std::numeric_limits<std::int32_t>::max() && !ids.empty() &&
      ids.back() == candidate)
    throw InvalidInput(std::string("no free ") + what + " id");
  return candidate;
}

} // namespace

std::int32_t Project::nextTuftId() const {
  return nextId(tufts, "tuft");
}
std::int32_t Project::nextFillId() const {
  return nextId(fills, "fill");
}

Project parseProject(const std::string& json, const std::string& source,
                     const std::string& baseDir) {
  const Json document = json_io::parseText(json, source);
  Rules rules(source, baseDir);
  return Reader(rules).project(document);
}

void validateProject(const Project& project, const std::string& source,
                     const std::string& baseDir) {
  Rules rules(source, baseDir);
  rules.version(project.version);
  rules.projectName(project.name);
  rules.head(project.head);
  rules.settings(project.settings);
  rules.tuftCount(project.tufts.size());
  for (std::size_t i = 0; i < project.tufts.size(); ++i) rules.tuft(project.tufts[i], i);
  for (std::size_t i = 0; i < project.fills.size(); ++i) rules.fill(project.fills[i], i);
}

namespace {

// Whether a style number differs from its default 0 (-0.0 too, so that it reads back bit for
// bit).
bool written(double value) {
  return value != 0.0 || std::signbit(value);
}

// The style keys (docs/styles.md), each only when it differs from its default: a file of
// round, straight tufts reads exactly as it did before styles existed.
void writeStyle(const Tuft& t, Json& tuft) {
  if (!t.profileCurve.empty()) tuft["profileCurve"] = t.profileCurve;
  const TuftStyle& style = t.style;
  if (style.shape != CrossSectionShape::Round) tuft["shape"] = crossSectionName(style.shape);
  if (written(style.flatness)) tuft["flatness"] = style.flatness;
  if (written(style.twist)) tuft["twist"] = style.twist;
  const Curl& c = style.curl;
  if (c.kind != CurlKind::None || written(c.amplitude) || written(c.turns) || written(c.start)) {
    Json curl = Json::object();
    curl["kind"] = curlName(c.kind);
    curl["amplitude"] = c.amplitude;
    curl["turns"] = c.turns;
    curl["start"] = c.start;
    tuft["curl"] = std::move(curl);
  }
}

} // namespace

std::string serializeProject(const Project& project) {
  Json root = Json::object();
  root["format"] = kFormatName;
  root["version"] = project.version;
  root["name"] = project.name;

  const HeadReference& h = project.head;
  Json head = Json::object();
  if (!h.builtin.empty() || h.path.empty()) head["builtin"] = h.builtin;
  if (!h.path.empty()) head["path"] = h.path;
  head["up"] = h.up;
  head["front"] = h.front;
  head["transform"] = h.transform;
  if (h.center) head["center"] = {h.center->x, h.center->y, h.center->z};
  root["head"] = std::move(head);

  const ProjectSettings& s = project.settings;
  Json settings = Json::object();
  settings["f"] = s.f;
  settings["diameterScale"] = s.diameterScale;
  if (s.k) settings["k"] = *s.k;
  settings["sides"] = s.sweep.sides;
  Json sampling = Json::object();
  sampling["maxAngleDegrees"] = s.sweep.maxAngleDegrees;
  sampling["radiusTolerance"] = s.sweep.radiusTolerance;
  sampling["minSamplesPerSegment"] = s.sweep.minSamplesPerSegment;
  sampling["maxDepth"] = s.sweep.maxDepth;
  settings["sampling"] = std::move(sampling);
  root["settings"] = std::move(settings);

  Json tufts = Json::array();
  for (const Tuft& t : project.tufts) {
    Json tuft = Json::object();
    tuft["id"] = t.id;
    tuft["name"] = t.name;
    Json points = Json::array();
    for (const Vec3& p : t.points) points.push_back({p.x, p.y, p.z});
    tuft["points"] = std::move(points);
    tuft["d"] = t.d;
    tuft["p"] = t.p;
    tuft["profile"] = t.profile == ProfileShape::Linear  ? "linear"
                      : t.profile == ProfileShape::Curve ? "curve"
                                                         : "smooth";
    tuft["color"] = colorText(t.color);
    if (t.fill) tuft["fill"] = *t.fill;
    writeStyle(t, tuft);
    tufts.push_back(std::move(tuft));
  }
  root["tufts"] = std::move(tufts);

  Json fills = Json::array();
  for (const Fill& f : project.fills) {
    Json fill = Json::object();
    fill["id"] = f.id;
    fill["name"] = f.name;
    fill["start"] = f.start;
    fill["end"] = f.end;
    fill["mW"] = f.mW;
    fill["mU"] = f.mU;
    fill["mD"] = f.mD;
    fill["random"] = f.random;
    fill["seed"] = f.seed;
    fill["resample"] = f.resample;
    if (f.followScalp) fill["followScalp"] = true;
    fills.push_back(std::move(fill));
  }
  root["fills"] = std::move(fills);
  return json_io::writeText(root);
}

Project loadProject(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) throw InvalidInput(path + ": no such file");
  if (error) throw InvalidInput(path + ": cannot read: " + error.message());
  if (fs::is_directory(status)) throw InvalidInput(path + ": is a directory");
  // A FIFO or a device would block or never end.
  if (!fs::is_regular_file(status)) throw InvalidInput(path + ": not a regular file");

  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InvalidInput(path + ": cannot read: " + errorText(errno));
  std::string text;
  struct stat info {};
  if (::fstat(fd, &info) == 0 && static_cast<std::uintmax_t>(info.st_size) > kMaxFileBytes) {
    ::close(fd);
    throw InvalidInput(path + ": larger than " + std::to_string(kMaxFileBytes >> 20) +
                       " MiB, too large for a project file");
  }
  text.reserve(static_cast<std::size_t>(std::max<off_t>(info.st_size, 0)));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      const int readError = errno;
      ::close(fd);
      throw InvalidInput(path + ": cannot read: " + errorText(readError));
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > kMaxFileBytes) {
      ::close(fd);
      throw InvalidInput(path + ": larger than " + std::to_string(kMaxFileBytes >> 20) +
                         " MiB, too large for a project file");
    }
  }
  ::close(fd);
  fs::path baseDir = fs::path(path).parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseProject(text, path, baseDir.string());
}

void saveProject(const Project& project, const std::string& path) {
  if (path.empty()) throw IoError("cannot save a project to an empty path");
  // Never write a file that would not load again.
  validateProject(project, path);
  const std::string text = serializeProject(project);

  // Saving through a symbolic link replaces the file it points to, not the link.
  std::string target = path;
  std::error_code error;
  if (fs::is_symlink(fs::symlink_status(path, error))) {
    const fs::path resolved = fs::canonical(path, error);
    if (!error) target = resolved.string();
  }

  const auto failure = [&](int code, const std::string& temporary) {
    if (!temporary.empty()) ::unlink(temporary.c_str());
    throw IoError(path + ": cannot save: " + errorText(code));
  };

  // O_EXCL: never write through an existing file or link of the temporary's name.
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temporary = temporaryName(target);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) failure(errno, "");
  }
  if (fd < 0) failure(EEXIST, "");

  // Keep the permissions of the file being replaced (the temporary has the umask's).
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0 && S_ISREG(old.st_mode))
    (void)::fchmod(fd, old.st_mode & 07777);

  // fsync before rename: after a crash the name points to either the old or the new
  // complete file, never to a file whose data did not reach the disk.
  if (!writeAll(fd, text) || ::fsync(fd) != 0) {
    const int code = errno;
    ::close(fd);
    failure(code, temporary);
  }
  if (::close(fd) != 0) failure(errno, temporary);
  if (::rename(temporary.c_str(), target.c_str()) != 0) failure(errno, temporary);

  // Make the rename itself durable; failing here loses nothing that was asked for.
  fs::path folder = fs::path(target).parent_path();
  if (folder.empty()) folder = ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

TuftGeometry tuftGeometry(const Tuft& tuft, const ProjectSettings& settings) {
  TuftGeometry geometry;
  geometry.id = tuft.id;
  geometry.controlPoints = tuft.points;
  geometry.maxDiameter = tuft.d * settings.diameterScale; // D = d * diameterScale (spec 1)
  geometry.peak = peakFraction(tuft.p);                   // p' (spec 1.2)
  geometry.profile = tuft.profile;
  geometry.color = tuft.color;
  geometry.profileCurve = tuft.profileCurve;
  geometry.style = tuft.style;
  return geometry;
}

} // namespace tuft
