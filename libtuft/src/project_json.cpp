#include "json_io.h"
#include "project_validation.h"
#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <optional>

// The project file's JSON (docs/project-format.md): types and structure are read here, every
// value is judged by the shared rules (project_validation.h) as soon as its part is read.

namespace tuft {

namespace {

using json_io::Json;
using namespace project_rules;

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

// ---------------------------------------------------------------------------------------------
// The shape of a project file (docs/project-format.md, "Keys"): the keys of each object, in the
// order of the tables (an unknown key is an error: Reader::keys), and what json_io::parseText
// builds of a file: nothing that the Reader below never reads (docs/reliability.md, "Limits").
// A new key is added here, once; the Reader then finds it.

class ProjectShape {
public:
  using Shape = json_io::Shape;
  using Kind = Shape::Kind;

  ProjectShape() {
    head = object({{"builtin", &scalar},
                   {"path", &scalar},
                   {"up", &scalar},
                   {"front", &scalar},
                   {"transform", &matrix},
                   {"center", &vec3}});
    sampling = object({{"maxAngleDegrees", &scalar},
                       {"radiusTolerance", &scalar},
                       {"minSamplesPerSegment", &scalar},
                       {"maxDepth", &scalar}});
    rig = object({{"joints", &scalar}, {"jointSpacing", &scalar}});
    spring = object({{"stiffness", &scalar},
                     {"gravityPower", &scalar},
                     {"gravityDir", &vec3},
                     {"dragForce", &scalar},
                     {"hitRadiusScale", &scalar}});
    settings = object({{"f", &scalar},
                       {"diameterScale", &scalar},
                       {"k", &scalar},
                       {"sides", &scalar},
                       {"sampling", &sampling},
                       {"rig", &rig},
                       {"spring", &spring}});
    curl =
        object({{"kind", &scalar}, {"amplitude", &scalar}, {"turns", &scalar}, {"start", &scalar}});
    tuft = object({{"id", &scalar},
                   {"name", &scalar},
                   {"points", &points},
                   {"d", &scalar},
                   {"p", &scalar},
                   {"profile", &scalar},
                   {"color", &scalar},
                   {"fill", &scalar},
                   {"profileCurve", &curve},
                   {"shape", &scalar},
                   {"flatness", &scalar},
                   {"twist", &scalar},
                   {"curl", &curl},
                   {"keepOutside", &scalar},
                   {"rig", &rig},
                   {"spring", &spring},
                   {"mirrorOf", &scalar}});
    fill = object({{"id", &scalar},
                   {"name", &scalar},
                   {"start", &scalar},
                   {"end", &scalar},
                   {"mW", &scalar},
                   {"mU", &scalar},
                   {"mD", &scalar},
                   {"random", &scalar},
                   {"seed", &scalar},
                   {"resample", &scalar},
                   {"followScalp", &scalar},
                   {"direction", &scalar},
                   {"keepOutside", &scalar},
                   {"rig", &rig},
                   {"spring", &spring}});
    reference = object({{"view", &scalar},
                        {"image", &scalar},
                        {"opacity", &scalar},
                        {"height", &scalar},
                        {"offset", &vec2}});
    group = object({{"id", &scalar},
                    {"name", &scalar},
                    {"tufts", &members},
                    {"hidden", &scalar},
                    {"locked", &scalar}});
    tufts.element = &tuft;
    fills.element = &fill;
    references.element = &reference;
    groups.element = &group;
    root = object({{"format", &scalar},
                   {"version", &scalar},
                   {"name", &scalar},
                   {"head", &head},
                   {"settings", &settings},
                   {"tufts", &tufts},
                   {"fills", &fills},
                   {"references", &references},
                   {"groups", &groups}});
  }
  ProjectShape(const ProjectShape&) = delete;
  ProjectShape& operator=(const ProjectShape&) = delete;

  Shape root;

private:
  static Shape object(std::vector<std::pair<std::string, const Shape*>> members) {
    Shape shape;
    shape.kind = Kind::Object;
    shape.members = std::move(members);
    return shape;
  }

  Shape scalar{Kind::Scalar};
  // Arrays keep as many elements as the Reader reads; a longer one is refused by its length
  // before any element is read.
  Shape vec3{Kind::Array, &scalar, 3};    // head.center, a point
  Shape matrix{Kind::Array, &scalar, 16}; // head.transform
  Shape curve{Kind::Array, &scalar, kMaxProfileCurveValues};
  Shape points{Kind::Array, &vec3, kMaxControlPoints};
  Shape head, sampling, rig, spring, settings, curl, tuft, fill;
  Shape tufts{Kind::Array, nullptr, kMaxTufts};
  Shape fills{Kind::Array, nullptr, kMaxFills};
  Shape vec2{Kind::Array, &scalar, 2}; // references[i].offset
  Shape reference;
  Shape references{Kind::Array, nullptr, 5};      // one per view (referenceViews)
  Shape members{Kind::Array, &scalar, kMaxTufts}; // groups[i].tufts
  Shape group;
  Shape groups{Kind::Array, nullptr, kMaxTufts};
};

const json_io::Shape& projectShape() {
  static const ProjectShape shape;
  return shape.root;
}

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
    keys(root, "", projectShape());

    if (const Json* name = find(root, "name")) project.name = string(*name, "name");
    rules_.projectName(project.name);
    if (const Json* head = find(root, "head")) project.head = readHead(*head);
    rules_.head(project.head);
    if (const Json* settings = find(root, "settings")) project.settings = readSettings(*settings);
    rules_.settings(project.settings);

    if (const Json* tufts = find(root, "tufts")) {
      array(*tufts, "tufts");
      rules_.tuftCount(json_io::elementCount(*tufts));
      project.tufts.reserve(tufts->size());
      for (std::size_t i = 0; i < tufts->size(); ++i) {
        project.tufts.push_back(readTuft((*tufts)[i], element("tufts", i)));
        rules_.tuft(project.tufts.back(), i);
      }
      rules_.twins(project.tufts);
    }
    if (const Json* fills = find(root, "fills")) {
      array(*fills, "fills");
      rules_.fillCount(json_io::elementCount(*fills));
      project.fills.reserve(fills->size());
      for (std::size_t i = 0; i < fills->size(); ++i) {
        project.fills.push_back(readFill((*fills)[i], element("fills", i)));
        rules_.fill(project.fills.back(), i);
      }
    }
    if (const Json* references = find(root, "references")) {
      array(*references, "references");
      for (std::size_t i = 0; i < references->size(); ++i)
        project.references.push_back(readReference((*references)[i], element("references", i)));
      rules_.references(project.references);
    }
    if (const Json* groups = find(root, "groups")) {
      array(*groups, "groups");
      rules_.groupCount(json_io::elementCount(*groups));
      project.groups.reserve(groups->size());
      for (std::size_t i = 0; i < groups->size(); ++i)
        project.groups.push_back(readGroup((*groups)[i], element("groups", i)));
      rules_.groups(project.groups);
    }
    return project;
  }

private:
  static std::string describe(const Json& value) { return json_io::describe(value); }

  static std::string describeSized(const Json& value) {
    if (value.is_array())
      return "an array of length " + std::to_string(json_io::elementCount(value));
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
  // The keys an object knows are those of its json_io::Shape (ProjectShape, above).
  void keys(const Json& object, const std::string& path, const json_io::Shape& shape) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string& key = it.key();
      if (shape.member(key)) continue;
      const char* closest = nullptr;
      std::size_t best = 3; // suggest only near misses
      for (const auto& member : shape.members) {
        const std::size_t distance = editDistance(key, member.first);
        if (distance < best) best = distance, closest = member.first.c_str();
      }
      std::string reason = "unknown key";
      if (closest) {
        reason += " (did you mean " + quoted(closest) + "?)";
      } else {
        reason += " (expected one of:";
        bool first = true;
        for (const auto& member : shape.members)
          reason += (first ? " " : ", ") + member.first, first = false;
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

  // A reference image (references.h): its values here, their rules in references.cpp.
  ReferenceImage readReference(const Json& value, const std::string& path) const {
    object(value, path);
    keys(value, path, *projectShape().member("references")->element);
    ReferenceImage reference;
    reference.view = string(required(value, path, "view"), member(path, "view"));
    reference.image = string(required(value, path, "image"), member(path, "image"));
    if (const Json* opacity = find(value, "opacity"))
      reference.opacity = number(*opacity, member(path, "opacity"));
    if (const Json* height = find(value, "height"))
      reference.height = number(*height, member(path, "height"));
    if (const Json* offset = find(value, "offset")) {
      const std::string at = member(path, "offset");
      if (!offset->is_array() || offset->size() != 2)
        rules_.fail(at, "expected [right, up], got " + describeSized(*offset));
      reference.offset = {number((*offset)[0], element(at, 0)),
                          number((*offset)[1], element(at, 1))};
    }
    return reference;
  }

  // A group of tufts (groups.h): its values here, its rules in Rules::groups.
  TuftGroup readGroup(const Json& value, const std::string& path) const {
    object(value, path);
    keys(value, path, *projectShape().member("groups")->element);
    TuftGroup group;
    group.id = static_cast<std::int32_t>(
        integer(required(value, path, "id"), member(path, "id"), kIdRange));
    if (const Json* name = find(value, "name")) group.name = string(*name, member(path, "name"));
    const std::string at = member(path, "tufts");
    const Json& tufts = required(value, path, "tufts");
    array(tufts, at);
    // The count first: a huge array is refused before its ids are read.
    rules_.groupSize(json_io::elementCount(tufts), at);
    group.tufts.reserve(tufts.size());
    for (std::size_t i = 0; i < tufts.size(); ++i)
      group.tufts.push_back(static_cast<std::int32_t>(integer(tufts[i], element(at, i), kIdRange)));
    if (const Json* hidden = find(value, "hidden"))
      group.hidden = boolean(*hidden, member(path, "hidden"));
    if (const Json* locked = find(value, "locked"))
      group.locked = boolean(*locked, member(path, "locked"));
    return group;
  }

  HeadReference readHead(const Json& value) const {
    const std::string path = "head";
    object(value, path);
    keys(value, path, *projectShape().member("head"));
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
    keys(value, path, *projectShape().member("settings"));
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
      keys(*sampling, at, *projectShape().member("settings")->member("sampling"));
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
    const json_io::Shape& shape = *projectShape().member("settings");
    if (const Json* rig = find(value, "rig"))
      settings.rig = readRig(*rig, "settings.rig", *shape.member("rig"));
    if (const Json* spring = find(value, "spring")) {
      // The hairstyle's spring has every value: the ones not given are the defaults.
      const SpringOverrides given = readSpring(*spring, "settings.spring", *shape.member("spring"));
      SpringSettings& all = settings.spring.emplace();
      if (given.stiffness) all.stiffness = *given.stiffness;
      if (given.gravityPower) all.gravityPower = *given.gravityPower;
      if (given.gravityDir) all.gravityDir = *given.gravityDir;
      if (given.dragForce) all.dragForce = *given.dragForce;
      if (given.hitRadiusScale) all.hitRadiusScale = *given.hitRadiusScale;
    }
    return settings;
  }

  // The rig and spring keys (docs/project-format.md, "rig and spring"), the same object in
  // settings, a tuft and a fill.
  RigSettings readRig(const Json& value, const std::string& path,
                      const json_io::Shape& shape) const {
    object(value, path);
    keys(value, path, shape);
    const Json* joints = find(value, "joints");
    const Json* spacing = find(value, "jointSpacing");
    if (joints && spacing) rules_.fail(path, "give either joints or jointSpacing, not both");
    RigSettings rig;
    if (joints)
      rig.joints = static_cast<int>(integer(*joints, member(path, "joints"), kRigJointsRange));
    if (spacing) rig.jointSpacing = number(*spacing, member(path, "jointSpacing"));
    return rig;
  }

  SpringOverrides readSpring(const Json& value, const std::string& path,
                             const json_io::Shape& shape) const {
    object(value, path);
    keys(value, path, shape);
    SpringOverrides spring;
    const auto real = [&](const char* key, std::optional<double>& out) {
      if (const Json* v = find(value, key)) out = number(*v, member(path, key));
    };
    real("stiffness", spring.stiffness);
    real("gravityPower", spring.gravityPower);
    if (const Json* dir = find(value, "gravityDir"))
      spring.gravityDir = vec3(*dir, member(path, "gravityDir"));
    real("dragForce", spring.dragForce);
    real("hitRadiusScale", spring.hitRadiusScale);
    return spring;
  }

  Tuft readTuft(const Json& value, const std::string& path) const {
    object(value, path);
    keys(value, path, *projectShape().member("tufts")->element); // ProjectShape::tuft
    Tuft tuft;
    tuft.id = static_cast<std::int32_t>(
        integer(required(value, path, "id"), member(path, "id"), kIdRange));
    if (const Json* name = find(value, "name")) tuft.name = string(*name, member(path, "name"));
    const std::string pointsPath = member(path, "points");
    const Json& points = required(value, path, "points");
    if (!points.is_array())
      rules_.fail(pointsPath, "expected an array of points, got " + describe(points));
    // The count first: a huge array is refused before its points are read.
    rules_.pointCount(json_io::elementCount(points), pointsPath);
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
    if (const Json* margin = find(value, "keepOutside"))
      tuft.keepOutside = number(*margin, member(path, "keepOutside"));
    const json_io::Shape& shape = *projectShape().member("tufts")->element;
    if (const Json* rig = find(value, "rig"))
      tuft.rig = readRig(*rig, member(path, "rig"), *shape.member("rig"));
    if (const Json* spring = find(value, "spring"))
      tuft.spring = readSpring(*spring, member(path, "spring"), *shape.member("spring"));
    if (const Json* twin = find(value, "mirrorOf"))
      tuft.mirrorOf = static_cast<std::int32_t>(integer(*twin, member(path, "mirrorOf"), kIdRange));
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
        rules_.fail(at, std::to_string(json_io::elementCount(*curve)) + " values, at most " +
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
      keys(*curl, at, *projectShape().member("tufts")->element->member("curl"));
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
    keys(value, path, *projectShape().member("fills")->element); // ProjectShape::fill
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
    if (const Json* direction = find(value, "direction")) {
      const std::optional<FillDirection> known =
          direction->is_string() ? fillDirectionFromName(direction->get<std::string>())
                                 : std::nullopt;
      if (!known)
        rules_.fail(member(path, "direction"),
                    "expected \"counterclockwise\", \"clockwise\" or \"shorter\", got " +
                        describe(*direction));
      fill.direction = *known;
    }
    if (const Json* margin = find(value, "keepOutside"))
      fill.keepOutside = number(*margin, member(path, "keepOutside"));
    const json_io::Shape& shape = *projectShape().member("fills")->element;
    if (const Json* rig = find(value, "rig"))
      fill.rig = readRig(*rig, member(path, "rig"), *shape.member("rig"));
    if (const Json* spring = find(value, "spring"))
      fill.spring = readSpring(*spring, member(path, "spring"), *shape.member("spring"));
    return fill;
  }

  Rules& rules_;
};

} // namespace

Project parseProject(const std::string& json, const std::string& source,
                     const std::string& baseDir) {
  const Json document = json_io::parseText(json, source, &projectShape());
  Rules rules(source, baseDir);
  return Reader(rules).project(document);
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

// A "rig" object: the keys that are set ({} for one that sets neither, which still turns the
// rig on in settings).
Json rigJson(const RigSettings& rig) {
  Json out = Json::object();
  if (rig.joints) out["joints"] = *rig.joints;
  if (rig.jointSpacing) out["jointSpacing"] = *rig.jointSpacing;
  return out;
}

// A "spring" object of a tuft or a fill: the keys that are set.
Json springJson(const SpringOverrides& spring) {
  Json out = Json::object();
  if (spring.stiffness) out["stiffness"] = *spring.stiffness;
  if (spring.gravityPower) out["gravityPower"] = *spring.gravityPower;
  if (const auto& d = spring.gravityDir) out["gravityDir"] = {d->x, d->y, d->z};
  if (spring.dragForce) out["dragForce"] = *spring.dragForce;
  if (spring.hitRadiusScale) out["hitRadiusScale"] = *spring.hitRadiusScale;
  return out;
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
  if (s.rig) settings["rig"] = rigJson(*s.rig);
  if (const auto& spring = s.spring) // every value, as for the other settings
    settings["spring"] = springJson({spring->stiffness, spring->gravityPower, spring->gravityDir,
                                     spring->dragForce, spring->hitRadiusScale});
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
    if (t.keepOutside) tuft["keepOutside"] = *t.keepOutside;
    if (t.rig) tuft["rig"] = rigJson(*t.rig);
    if (t.spring) tuft["spring"] = springJson(*t.spring);
    if (t.mirrorOf) tuft["mirrorOf"] = *t.mirrorOf;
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
    if (f.direction != FillDirection::CounterClockwise)
      fill["direction"] = fillDirectionName(f.direction);
    if (f.keepOutside) fill["keepOutside"] = *f.keepOutside;
    if (f.rig) fill["rig"] = rigJson(*f.rig);
    if (f.spring) fill["spring"] = springJson(*f.spring);
    fills.push_back(std::move(fill));
  }
  root["fills"] = std::move(fills);
  if (!project.references.empty()) { // absent: the files of before, byte for byte
    Json references = Json::array();
    for (const ReferenceImage& r : project.references) {
      Json reference = Json::object();
      reference["view"] = r.view;
      reference["image"] = r.image;
      reference["opacity"] = r.opacity;
      if (r.height) reference["height"] = *r.height;
      if (r.offset != std::array<double, 2>{0, 0}) reference["offset"] = r.offset;
      references.push_back(std::move(reference));
    }
    root["references"] = std::move(references);
  }
  if (!project.groups.empty()) { // absent: the files of before, byte for byte
    Json groups = Json::array();
    for (const TuftGroup& g : project.groups) {
      Json group = Json::object();
      group["id"] = g.id;
      group["name"] = g.name;
      group["tufts"] = g.tufts;
      if (g.hidden) group["hidden"] = true;
      if (g.locked) group["locked"] = true;
      groups.push_back(std::move(group));
    }
    root["groups"] = std::move(groups);
  }
  return json_io::writeText(root);
}

} // namespace tuft
