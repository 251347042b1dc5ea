// Tuft and fill attributes between Python values, the project file's JSON and the core's
// structs (attributes.h). Names and value types follow docs/project-format.md and
// docs/styles.md.

#include "attributes.h"

#include "tuft/cross_section.h"
#include "tuft/curl.h"
#include "tuft/edits.h"

#include <nanobind/ndarray.h>

#include <climits>
#include <cstdio>
#include <limits>

namespace tuft::python {

namespace {

const std::vector<Attribute> kTuft{
    {"name", "name", "Free text."},
    {"points", "points", "Control points S_1..S_n, float64 array of shape (n, 3), n >= 2."},
    {"d", "d", "Maximum diameter, 1..100 (the world diameter is d times diameter_scale)."},
    {"p", "p", "Position of the maximum diameter along the tuft, 1..100."},
    {"profile", "profile", "Rise and fall of the diameter: \"smooth\", \"linear\" or \"curve\"."},
    {"color", "color", "Colour, \"#rrggbb\"."},
    {"profile_curve", "profileCurve",
     "Values of the \"curve\" profile (1..16 values in (0, 1]; docs/styles.md)."},
    {"shape", "shape",
     "Cross-section: \"round\", \"ellipse\", \"triangle\", \"diamond\" or \"crescent\"."},
    {"flatness", "flatness", "Squash of the cross-section along the normal, 0..1."},
    {"twist", "twist", "Turn of the cross-section from root to tip, degrees."},
    {"curl", "curl",
     "Curl of the centre line: {\"kind\": \"none\"|\"wave\"|\"spiral\", \"amplitude\", "
     "\"turns\", \"start\"} (docs/styles.md)."},
};

const std::vector<Attribute> kFill{
    {"name", "name", "Free text."},
    {"start", "start", "Id of the tuft T_A the fill starts at."},
    {"end", "end", "Id of the tuft T_B (the start's id: once around the head)."},
    {"m_w", "mW", "m_W, density around the head, 1..100 (paper section 4.1)."},
    {"m_u", "mU", "m_U, density towards the crown, 1..100 (section 4.2)."},
    {"m_d", "mD", "m_D, density towards the neck, 1..100 (section 4.2)."},
    {"random", "random", "Random jitter of the roots (section 4.3)."},
    {"seed", "seed", "Seed of the jitter, 0..4294967295."},
    {"resample", "resample", "Resample T_A and T_B to one point count when they differ."},
    {"follow_scalp", "followScalp",
     "Crown and neck tufts keep each point's height above the scalp."},
};

const Attribute& find(const std::vector<Attribute>& list, const std::string& python,
                      const char* what) {
  for (const Attribute& a : list)
    if (python == a.python) return a;
  throw nb::attribute_error((std::string(what) + " has no attribute '" + python + "'").c_str());
}

bool isKey(const Attribute& a, const char* file) {
  return std::string(a.file) == file;
}

// Integers as the file reader takes them: JSON integers (a float, even 50.0, is not one).
bool integerIn(const Json& v, std::int64_t lo, std::int64_t hi, std::int64_t& out) {
  if (v.is_number_unsigned()) {
    if (v.get<std::uint64_t>() > std::uint64_t(hi)) return false;
    out = static_cast<std::int64_t>(v.get<std::uint64_t>());
    return true;
  }
  if (!v.is_number_integer()) return false;
  out = v.get<std::int64_t>();
  return out >= lo && out <= hi;
}

// An int attribute: any int32 is taken (validateProject says when it is out of its range),
// anything else goes to the file reader.
bool intValue(const Json& v, int& out) {
  std::int64_t value = 0;
  if (!integerIn(v, INT_MIN, INT_MAX, value)) return false;
  out = static_cast<int>(value);
  return true;
}

bool numberValue(const Json& v, double& out) {
  if (!v.is_number()) return false;
  out = v.get<double>();
  return true;
}

std::string colorText(const Color& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

bool parseColor(const std::string& text, Color& out) {
  if (text.size() != 7 || text[0] != '#') return false;
  unsigned channel[3];
  for (int i = 0; i < 3; ++i) {
    unsigned value = 0;
    for (int k = 0; k < 2; ++k) {
      const char c = text[std::size_t(1 + 2 * i + k)];
      const int digit = c >= '0' && c <= '9'   ? c - '0'
                        : c >= 'a' && c <= 'f' ? c - 'a' + 10
                        : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                               : -1;
      if (digit < 0) return false;
      value = value * 16 + unsigned(digit);
    }
    channel[i] = value;
  }
  out = Color{std::uint8_t(channel[0]), std::uint8_t(channel[1]), std::uint8_t(channel[2])};
  return true;
}

nb::object pointsArray(const std::vector<Vec3>& points) {
  auto* data = new double[points.size() * 3];
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) data[3 * i + std::size_t(k)] = points[i][k];
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, double>(data, {points.size(), 3}, owner));
}

} // namespace

const std::vector<Attribute>& tuftAttributes() {
  return kTuft;
}
const std::vector<Attribute>& fillAttributes() {
  return kFill;
}
const Attribute& tuftAttribute(const std::string& python) {
  return find(kTuft, python, "Tuft");
}
const Attribute& fillAttribute(const std::string& python) {
  return find(kFill, python, "Fill");
}

bool applyTuft(Tuft& t, const Attribute& a, const Json& v) {
  if (isKey(a, "name")) {
    if (!v.is_string()) return false;
    t.name = v.get<std::string>();
    return true;
  }
  if (isKey(a, "points")) {
    if (!v.is_array()) return false;
    std::vector<Vec3> points;
    for (const Json& p : v) {
      if (!p.is_array() || p.size() != 3) return false;
      Vec3 point;
      for (int k = 0; k < 3; ++k)
        if (!numberValue(p[std::size_t(k)], point[k])) return false;
      points.push_back(point);
    }
    // Fewer than 2 points or too many: the reader's count message.
    if (points.size() < 2 || points.size() > kMaxControlPoints) return false;
    t.points = std::move(points);
    return true;
  }
  if (isKey(a, "d")) return intValue(v, t.d);
  if (isKey(a, "p")) return intValue(v, t.p);
  if (isKey(a, "profile")) {
    if (!v.is_string()) return false;
    const std::string name = v.get<std::string>();
    const ProfileShape shape = name == "smooth"   ? ProfileShape::Smooth
                               : name == "linear" ? ProfileShape::Linear
                                                  : ProfileShape::Curve;
    if (shape == ProfileShape::Curve && name != "curve") return false;
    // The editors' switch (edits.h): a first curve starts as the profile the tuft had.
    setProfileShape(t, shape);
    return true;
  }
  if (isKey(a, "color")) return v.is_string() && parseColor(v.get<std::string>(), t.color);
  if (isKey(a, "profileCurve")) {
    if (!v.is_array() || v.empty() || v.size() > kMaxProfileCurveValues) return false;
    std::vector<double> values;
    for (const Json& x : v) {
      double value = 0;
      if (!numberValue(x, value)) return false;
      values.push_back(value);
    }
    t.profileCurve = std::move(values);
    return true;
  }
  if (isKey(a, "shape")) {
    if (!v.is_string()) return false;
    const auto shape = crossSectionFromName(v.get<std::string>());
    if (!shape) return false;
    t.style.shape = *shape;
    return true;
  }
  if (isKey(a, "flatness")) return numberValue(v, t.style.flatness);
  if (isKey(a, "twist")) return numberValue(v, t.style.twist);
  if (isKey(a, "curl")) {
    if (!v.is_object() || !v.contains("kind") || !v["kind"].is_string()) return false;
    Curl curl;
    const auto kind = curlFromName(v["kind"].get<std::string>());
    if (!kind) return false;
    curl.kind = *kind;
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string& key = it.key();
      double* field = key == "amplitude" ? &curl.amplitude
                      : key == "turns"   ? &curl.turns
                      : key == "start"   ? &curl.start
                                         : nullptr;
      if (key == "kind") continue;
      if (!field || !numberValue(it.value(), *field)) return false;
    }
    t.style.curl = curl;
    return true;
  }
  return false;
}

bool applyFill(Fill& f, const Attribute& a, const Json& v) {
  std::int64_t value = 0;
  if (isKey(a, "name")) {
    if (!v.is_string()) return false;
    f.name = v.get<std::string>();
    return true;
  }
  if (isKey(a, "start") || isKey(a, "end")) {
    if (!integerIn(v, INT_MIN, INT_MAX, value)) return false;
    (isKey(a, "start") ? f.start : f.end) = static_cast<std::int32_t>(value);
    return true;
  }
  if (isKey(a, "mW")) return intValue(v, f.mW);
  if (isKey(a, "mU")) return intValue(v, f.mU);
  if (isKey(a, "mD")) return intValue(v, f.mD);
  if (isKey(a, "seed")) {
    if (!integerIn(v, 0, std::numeric_limits<std::uint32_t>::max(), value)) return false;
    f.seed = static_cast<std::uint32_t>(value);
    return true;
  }
  bool* flag = isKey(a, "random")        ? &f.random
               : isKey(a, "resample")    ? &f.resample
               : isKey(a, "followScalp") ? &f.followScalp
                                         : nullptr;
  if (!flag || !v.is_boolean()) return false;
  *flag = v.get<bool>();
  return true;
}

nb::object tuftValue(const Tuft& t, const Attribute& a) {
  if (isKey(a, "name")) return nb::str(t.name.c_str());
  if (isKey(a, "points")) return pointsArray(t.points);
  if (isKey(a, "d")) return nb::int_(t.d);
  if (isKey(a, "p")) return nb::int_(t.p);
  if (isKey(a, "profile"))
    return nb::str(t.profile == ProfileShape::Linear  ? "linear"
                   : t.profile == ProfileShape::Curve ? "curve"
                                                      : "smooth");
  if (isKey(a, "color")) return nb::str(colorText(t.color).c_str());
  if (isKey(a, "profileCurve")) {
    nb::list values;
    for (double x : t.profileCurve) values.append(nb::float_(x));
    return values;
  }
  if (isKey(a, "shape")) return nb::str(crossSectionName(t.style.shape));
  if (isKey(a, "flatness")) return nb::float_(t.style.flatness);
  if (isKey(a, "twist")) return nb::float_(t.style.twist);
  nb::dict curl;
  curl["kind"] = nb::str(curlName(t.style.curl.kind));
  curl["amplitude"] = nb::float_(t.style.curl.amplitude);
  curl["turns"] = nb::float_(t.style.curl.turns);
  curl["start"] = nb::float_(t.style.curl.start);
  return curl;
}

nb::object fillValue(const Fill& f, const Attribute& a) {
  if (isKey(a, "name")) return nb::str(f.name.c_str());
  if (isKey(a, "start")) return nb::int_(f.start);
  if (isKey(a, "end")) return nb::int_(f.end);
  if (isKey(a, "mW")) return nb::int_(f.mW);
  if (isKey(a, "mU")) return nb::int_(f.mU);
  if (isKey(a, "mD")) return nb::int_(f.mD);
  if (isKey(a, "seed")) return nb::int_(f.seed);
  if (isKey(a, "random")) return nb::bool_(f.random);
  if (isKey(a, "resample")) return nb::bool_(f.resample);
  return nb::bool_(f.followScalp);
}

} // namespace tuft::python
