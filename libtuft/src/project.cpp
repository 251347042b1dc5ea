#include "tuft/project.h"
#include "tuft/error.h"

#include <algorithm>
#include <limits>
#include <string>

// The project as a value: comparison, lookup by id, the next free ids and the sweep input of a
// tuft. Validation is in project_validation.cpp, the JSON in project_json.cpp, files in
// project_file.cpp.

namespace tuft {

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
         sweep.maxDepth == o.sweep.maxDepth && rig == o.rig && spring == o.spring;
}

bool Tuft::operator==(const Tuft& o) const {
  return id == o.id && name == o.name && points == o.points && d == o.d && p == o.p &&
         profile == o.profile && color == o.color && fill == o.fill &&
         profileCurve == o.profileCurve && style == o.style && keepOutside == o.keepOutside &&
         rig == o.rig && spring == o.spring && mirrorOf == o.mirrorOf;
}

bool Fill::operator==(const Fill& o) const {
  return id == o.id && name == o.name && start == o.start && end == o.end && mW == o.mW &&
         mU == o.mU && mD == o.mD && random == o.random && seed == o.seed &&
         resample == o.resample && followScalp == o.followScalp && direction == o.direction &&
         keepOutside == o.keepOutside && rig == o.rig && spring == o.spring;
}

bool Project::operator==(const Project& o) const {
  return version == o.version && name == o.name && head == o.head && settings == o.settings &&
         tufts == o.tufts && fills == o.fills && references == o.references && groups == o.groups;
}

bool TuftGroup::operator==(const TuftGroup& o) const {
  return id == o.id && name == o.name && tufts == o.tufts && hidden == o.hidden &&
         locked == o.locked;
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

const TuftGroup* Project::findGroup(std::int32_t id) const {
  for (const TuftGroup& group : groups)
    if (group.id == id) return &group;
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
std::int32_t Project::nextGroupId() const {
  return nextId(groups, "group");
}

const char* fillDirectionName(FillDirection direction) {
  switch (direction) {
  case FillDirection::CounterClockwise:
    return "counterclockwise";
  case FillDirection::Clockwise:
    return "clockwise";
  case FillDirection::Shorter:
    return "shorter";
  }
  return "unknown";
}

std::optional<FillDirection> fillDirectionFromName(const std::string& name) {
  for (FillDirection d :
       {FillDirection::CounterClockwise, FillDirection::Clockwise, FillDirection::Shorter})
    if (name == fillDirectionName(d)) return d;
  return std::nullopt;
}

TuftGeometry tuftGeometry(const Tuft& tuft, const ProjectSettings& settings) {
  TuftGeometry geometry;
  geometry.id = tuft.id;
  geometry.controlPoints = tuft.points;
  geometry.maxDiameter = tuft.d * settings.diameterScale; // D = d * diameterScale (paper section 3)
  geometry.peak = peakFraction(tuft.p);                   // p' (paper section 3.2)
  geometry.profile = tuft.profile;
  geometry.color = tuft.color;
  geometry.profileCurve = tuft.profileCurve;
  geometry.style = tuft.style;
  return geometry;
}

} // namespace tuft
