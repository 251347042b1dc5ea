#include "tuft/presets.h"

#include "bounded_file.h"
#include "json_io.h"
#include "project_validation.h"
#include "tuft/atomic_file.h"
#include "tuft/edits.h"
#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

// Presets (tuft/presets.h, docs/presets.md): a preset file is the tufts and
// fills of a project file under a format of its own; its tufts and fills are read by the
// project reader itself (parseProject), so that they follow the same rules with the same
// messages.

namespace tuft {

namespace {

using json_io::Json;
using project_rules::element;
using project_rules::member;
using project_rules::quoted;

constexpr double kPi = 3.14159265358979323846;

// Lengths of a tuft or fill other than its points, in world units: times `factor`.
void scaleLengths(std::optional<double>& keepOutside, std::optional<RigSettings>& rig,
                  double factor) {
  if (keepOutside) *keepOutside *= factor;
  if (rig && rig->jointSpacing) *rig->jointSpacing *= factor;
}

// The preset as a project with its tufts and fills (and nothing else), for the project's rules
// and writer.
Project asProject(const Preset& preset) {
  Project project;
  project.name = preset.name;
  project.tufts = preset.tufts;
  project.fills = preset.fills;
  return project;
}

// The top-level keys of a preset file, in the order they are written.
const std::vector<const char*>& presetKeys() {
  static const std::vector<const char*> keys = {"format", "version", "name", "tufts", "fills"};
  return keys;
}

const json_io::Shape& presetShape() {
  static const json_io::Shape shape = [] {
    static json_io::Shape scalar;
    scalar.kind = json_io::Shape::Kind::Scalar;
    static const json_io::Shape any; // Kind::Any: the project reader reads tufts and fills
    json_io::Shape root;
    root.kind = json_io::Shape::Kind::Object;
    for (const char* key : presetKeys())
      root.members.emplace_back(
          key, std::string(key) == "tufts" || std::string(key) == "fills" ? &any : &scalar);
    return root;
  }();
  return shape;
}

} // namespace

bool Preset::operator==(const Preset& o) const {
  return version == o.version && name == o.name && tufts == o.tufts && fills == o.fills;
}

double presetHeadScale(const HeadSurface& head) {
  std::vector<Vec3> directions = {Vec3(0, 0, 1)};
  for (const double elevation : {45.0, 0.0}) {
    const double e = elevation * kPi / 180.0;
    for (int i = 0; i < 8; ++i) {
      const double a = i * 45.0 * kPi / 180.0;
      directions.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    }
  }
  double sum = 0;
  int count = 0;
  for (const Vec3& direction : directions) {
    if (const std::optional<SurfaceHit> hit = head.scalpPoint(direction)) {
      sum += hit->distance;
      ++count;
    }
  }
  if (count == 0 || !(sum > 0))
    throw InvalidInput(head.mesh().name +
                       ": no scalp point around H to measure the head's size by");
  return sum / count;
}

Preset makePreset(const Project& project, const std::vector<std::int32_t>& tuftIds,
                  const HeadSurface& head, const std::string& name) {
  std::set<std::int32_t> chosen;
  for (const std::int32_t id : tuftIds) {
    const Tuft* tuft = project.findTuft(id);
    if (!tuft)
      throw InvalidInput("tuft " + std::to_string(id) + " is not a user tuft of the project");
    chosen.insert(id);
  }
  if (chosen.empty()) throw InvalidInput("a preset needs at least one tuft");
  const Vec3 center = head.center();
  const double scale = presetHeadScale(head);
  Preset preset;
  preset.name = name;
  for (const Tuft& source : project.tufts) {
    if (!chosen.count(source.id)) continue;
    Tuft tuft = source;
    for (Vec3& p : tuft.points) p = (p - center) / scale;
    scaleLengths(tuft.keepOutside, tuft.rig, 1.0 / scale);
    tuft.fill.reset();
    // A mirror twin link (tuft/symmetry.h) goes with the preset only when both twins do.
    if (tuft.mirrorOf && !chosen.count(*tuft.mirrorOf)) tuft.mirrorOf.reset();
    preset.tufts.push_back(std::move(tuft));
  }
  for (const Fill& source : project.fills) {
    if (!chosen.count(source.start) || !chosen.count(source.end)) continue;
    Fill fill = source;
    scaleLengths(fill.keepOutside, fill.rig, 1.0 / scale);
    preset.fills.push_back(std::move(fill));
  }
  return preset;
}

Preset presetFromProject(const Project& project, const HeadSurface& head) {
  std::vector<std::int32_t> ids;
  for (const Tuft& tuft : project.tufts) ids.push_back(tuft.id);
  return makePreset(project, ids, head, project.name);
}

PresetInsertion insertPreset(const Project& project, const Preset& preset,
                             const HeadSurface& head) {
  const std::int64_t largest = std::numeric_limits<std::int32_t>::max();
  const std::int32_t firstTuft = project.nextTuftId();
  const std::int32_t firstFill = project.nextFillId();
  if (firstTuft - 1 + static_cast<std::int64_t>(preset.tufts.size()) > largest)
    throw InvalidInput("the preset's " + std::to_string(preset.tufts.size()) +
                       " tufts would need ids past " + std::to_string(largest));
  if (firstFill - 1 + static_cast<std::int64_t>(preset.fills.size()) > largest)
    throw InvalidInput("the preset's " + std::to_string(preset.fills.size()) +
                       " fills would need ids past " + std::to_string(largest));
  const Vec3 center = head.center();
  const double scale = presetHeadScale(head);
  PresetInsertion result{project, {}, {}};
  std::map<std::int32_t, std::int32_t> newIds;
  std::int32_t next = firstTuft;
  for (const Tuft& source : preset.tufts) {
    Tuft tuft = source;
    tuft.id = next++;
    newIds[source.id] = tuft.id;
    for (Vec3& p : tuft.points) p = center + scale * p;
    scaleLengths(tuft.keepOutside, tuft.rig, scale);
    tuft.fill.reset();
    snapRootToScalp(tuft, head);
    result.tufts.push_back(tuft.id);
    result.project.tufts.push_back(std::move(tuft));
  }
  // Mirror twins stay twins under their new ids; a link to a tuft the preset lacks is dropped.
  for (std::size_t i = project.tufts.size(); i < result.project.tufts.size(); ++i) {
    std::optional<std::int32_t>& twin = result.project.tufts[i].mirrorOf;
    if (!twin) continue;
    const auto found = newIds.find(*twin);
    if (found == newIds.end())
      twin.reset();
    else
      twin = found->second;
  }
  next = firstFill;
  for (const Fill& source : preset.fills) {
    Fill fill = source;
    fill.id = next++;
    for (const auto& [key, id] : {std::pair<const char*, std::int32_t*>{"start", &fill.start},
                                  std::pair<const char*, std::int32_t*>{"end", &fill.end}}) {
      const auto found = newIds.find(*id);
      if (found == newIds.end())
        throw InvalidInput("fill " + std::to_string(source.id) + ": " + key + " tuft " +
                           std::to_string(*id) + " is not in the preset");
      *id = found->second;
    }
    scaleLengths(fill.keepOutside, fill.rig, scale);
    result.fills.push_back(fill.id);
    result.project.fills.push_back(std::move(fill));
  }
  return result;
}

Preset parsePreset(const std::string& json, const std::string& source) {
  const Json root = json_io::parseText(json, source, &presetShape());
  const project_rules::Rules rules(source, "");
  if (!root.is_object()) rules.fail("", "expected an object, got " + json_io::describe(root));
  const auto find = [&](const char* key) -> const Json* {
    const auto it = root.find(key);
    return it == root.end() ? nullptr : &*it;
  };
  const Json* format = find("format");
  if (!format) rules.fail("format", "required key is missing (is this a tuft preset?)");
  if (!format->is_string() || format->get_ref<const std::string&>() != kPresetFormatName) {
    std::string reason =
        "expected " + quoted(kPresetFormatName) + ", got " + json_io::describe(*format);
    if (format->is_string() && format->get_ref<const std::string&>() == project_rules::kFormatName)
      reason += " (a project file: open it, or insert it with Insert Sample)";
    rules.fail("format", reason);
  }
  const Json* version = find("version");
  if (!version) rules.fail("version", "required key is missing");
  if (!version->is_number() || version->get<double>() != kPresetFormatVersion)
    rules.fail("version", "unknown preset format version " + json_io::describe(*version) +
                              " (this program reads " + std::to_string(kPresetFormatVersion) + ")");
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string& key = it.key();
    if (presetShape().member(key)) continue;
    std::string reason = "unknown key (expected one of:";
    for (const char* known : presetKeys())
      reason += std::string(known == presetKeys()[0] ? " " : ", ") + known;
    rules.fail(key.size() > 40 ? key.substr(0, 40) + "..." : key, reason + ")");
  }
  Preset preset;
  if (const Json* name = find("name")) {
    if (!name->is_string())
      rules.fail("name", "expected a string, got " + json_io::describe(*name));
    preset.name = name->get<std::string>();
    rules.text(preset.name, "name");
  }
  const Json* tufts = find("tufts");
  if (!tufts) rules.fail("tufts", "required key is missing");
  if (tufts->is_array() && tufts->empty()) rules.fail("tufts", "a preset needs at least one tuft");
  if (tufts->is_array())
    for (std::size_t i = 0; i < tufts->size(); ++i) {
      const Json& tuft = (*tufts)[i];
      if (tuft.is_object() && tuft.contains("fill"))
        rules.fail(member(element("tufts", i), "fill"),
                   "not allowed in a preset (its tufts are user tufts, none is baked)");
    }
  // The tufts and fills as a project of their own: the project reader's rules and messages,
  // whose paths ("tufts[2].points[0]") are those of the preset file.
  Json project = Json::object();
  project["format"] = project_rules::kFormatName;
  project["version"] = kProjectFormatVersion;
  project["tufts"] = *tufts;
  if (const Json* fills = find("fills")) project["fills"] = *fills;
  Project parsed = parseProject(json_io::writeText(project), source);
  preset.tufts = std::move(parsed.tufts);
  preset.fills = std::move(parsed.fills);
  return preset;
}

Preset loadPreset(const std::string& path) {
  const std::string text = detail::readBoundedFile(path, kMaxPresetFileBytes, "a preset file");
  if (const auto foreign = recogniseForeignFile(text))
    throw InvalidInput(path + ": " + foreign->what +
                       ", not a tuft preset (a .tuft-preset.json file)");
  return parsePreset(text, path);
}

std::string serializePreset(const Preset& preset) {
  // The project writer's tufts and fills, under the preset's own top-level keys.
  const Json project = json_io::parseText(serializeProject(asProject(preset)), "preset");
  Json root = Json::object();
  root["format"] = kPresetFormatName;
  root["version"] = preset.version;
  root["name"] = preset.name;
  root["tufts"] = project.at("tufts");
  root["fills"] = project.at("fills");
  return json_io::writeText(root);
}

void savePreset(const Preset& preset, const std::string& path) {
  if (path.empty()) throw IoError("cannot save a preset to an empty path");
  if (preset.tufts.empty()) throw InvalidInput(path + ": tufts: a preset needs at least one tuft");
  for (std::size_t i = 0; i < preset.tufts.size(); ++i)
    if (preset.tufts[i].fill)
      throw InvalidInput(path + ": " + member(element("tufts", i), "fill") +
                         ": not allowed in a preset (its tufts are user tufts, none is baked)");
  validateProject(asProject(preset), path);
  const std::string text = serializePreset(preset);
  if (text.size() > kMaxPresetFileBytes)
    throw InvalidInput(path + ": the preset would be larger than " +
                       std::to_string(kMaxPresetFileBytes >> 20) +
                       " MiB as a file (it could not be loaded again)");
  writeFileAtomically(path, text, path + ": cannot save");
}

} // namespace tuft
