//! \file symmetry.cpp
//! Mirror twins (tuft/symmetry.h).

#include "tuft/symmetry.h"

#include "tuft/error.h"

#include <algorithm>
#include <string>
#include <utility>

namespace tuft {

namespace {

Tuft& userTuft(Project& project, std::int32_t id) {
  const auto it = std::find_if(project.tufts.begin(), project.tufts.end(),
                               [id](const Tuft& t) { return t.id == id; });
  if (it == project.tufts.end())
    throw InvalidInput("tuft " + std::to_string(id) + " does not exist");
  return *it;
}

const Tuft& userTuft(const Project& project, std::int32_t id) {
  const Tuft* tuft = project.findTuft(id);
  if (!tuft) throw InvalidInput("tuft " + std::to_string(id) + " does not exist");
  return *tuft;
}

// The twin of `tuft`, which must exist when the link is set (validateProject's rule).
Tuft& twinTuft(Project& project, const Tuft& tuft) {
  if (!project.findTuft(*tuft.mirrorOf))
    throw InvalidInput("tuft " + std::to_string(tuft.id) + ": its twin " +
                       std::to_string(*tuft.mirrorOf) + " does not exist");
  return userTuft(project, *tuft.mirrorOf);
}

} // namespace

std::int32_t twinOf(const Project& project, std::int32_t id) {
  const Tuft* tuft = project.findTuft(id);
  return tuft && tuft->mirrorOf ? *tuft->mirrorOf : 0;
}

void mirrorInto(const Tuft& source, Tuft& twin, const HeadSurface& head) {
  Tuft mirrored = source;
  mirrored.id = twin.id;
  mirrored.name = std::move(twin.name);
  mirrored.mirrorOf = twin.mirrorOf;
  mirrored.fill = twin.fill;
  // The plane x = H.x, as mirrorTuft (edits.cpp).
  const double hx = head.center().x;
  for (Vec3& p : mirrored.points) p.x = 2 * hx - p.x;
  snapRootToScalp(mirrored, head);
  twin = std::move(mirrored);
}

EditResult addTwin(const Project& project, std::int32_t id, const HeadSurface& head) {
  const Tuft& source = userTuft(project, id);
  if (source.mirrorOf)
    throw InvalidInput("tuft " + std::to_string(id) + " already has a twin (tuft " +
                       std::to_string(*source.mirrorOf) + ")");
  EditResult result = mirrorTuft(project, id, head);
  userTuft(result.project, id).mirrorOf = result.id;
  userTuft(result.project, result.id).mirrorOf = id;
  return result;
}

Project linkTwins(const Project& project, std::int32_t a, std::int32_t b) {
  if (a == b) throw InvalidInput("tuft " + std::to_string(a) + " cannot be its own twin");
  for (const std::int32_t id : {a, b}) {
    const Tuft& tuft = userTuft(project, id);
    const std::int32_t other = id == a ? b : a;
    if (tuft.mirrorOf && *tuft.mirrorOf != other)
      throw InvalidInput("tuft " + std::to_string(id) + " already has a twin (tuft " +
                         std::to_string(*tuft.mirrorOf) + ")");
  }
  Project edited = project;
  userTuft(edited, a).mirrorOf = b;
  userTuft(edited, b).mirrorOf = a;
  return edited;
}

Project propagateToTwin(const Project& project, std::int32_t id, const HeadSurface& head) {
  const Tuft& source = userTuft(project, id);
  if (!source.mirrorOf) return project;
  Project edited = project;
  mirrorInto(source, twinTuft(edited, source), head);
  return edited;
}

EditResult deleteWithTwin(const Project& project, std::int32_t id) {
  const std::int32_t twin = twinOf(project, id);
  EditResult result = deleteTuft(project, id);
  if (twin == 0 || !result.project.findTuft(twin)) return result;
  EditResult second = deleteTuft(result.project, twin);
  // Both tufts' fills, in the order the project had them.
  std::vector<std::int32_t> removed;
  for (const Fill& f : project.fills)
    if (f.start == id || f.end == id || f.start == twin || f.end == twin) removed.push_back(f.id);
  second.removedFills = std::move(removed);
  return second;
}

Project unlinkTwin(const Project& project, std::int32_t id) {
  const Tuft& source = userTuft(project, id);
  if (!source.mirrorOf) throw InvalidInput("tuft " + std::to_string(id) + " has no twin");
  Project edited = project;
  Tuft& twin = twinTuft(edited, source);
  if (twin.mirrorOf == id) twin.mirrorOf.reset();
  userTuft(edited, id).mirrorOf.reset();
  return edited;
}

Fill mirroredFill(const Project& project, const Fill& fill) {
  Fill mirrored = fill;
  for (std::int32_t* end : {&mirrored.start, &mirrored.end}) {
    const std::int32_t twin = twinOf(project, *end);
    if (!twin)
      throw InvalidInput("fill " + std::to_string(fill.id) + ": tuft " + std::to_string(*end) +
                         " has no twin");
    *end = twin;
  }
  if (fill.direction == FillDirection::CounterClockwise)
    mirrored.direction = FillDirection::Clockwise;
  else if (fill.direction == FillDirection::Clockwise)
    mirrored.direction = FillDirection::CounterClockwise;
  return mirrored;
}

std::int32_t mirrorFillOf(const Project& project, std::int32_t id) {
  const Fill* fill = project.findFill(id);
  if (!fill) throw InvalidInput("fill " + std::to_string(id) + " does not exist");
  const std::int32_t start = twinOf(project, fill->start);
  const std::int32_t end = twinOf(project, fill->end);
  if (!start || !end) return 0;
  for (const Fill& other : project.fills)
    if (other.id != id && other.start == start && other.end == end) return other.id;
  return 0;
}

bool hasMirrorFill(const Project& project, const Fill& fill) {
  const std::int32_t start = twinOf(project, fill.start);
  const std::int32_t end = twinOf(project, fill.end);
  return start && end && !(start == fill.end && end == fill.start);
}

std::vector<std::int32_t> oneOfEachTwin(const Project& project,
                                        const std::vector<std::int32_t>& ids) {
  std::vector<std::int32_t> kept;
  for (const std::int32_t id : ids) {
    const std::int32_t twin = twinOf(project, id);
    if (twin && std::find(kept.begin(), kept.end(), twin) != kept.end()) continue;
    kept.push_back(id);
  }
  return kept;
}

} // namespace tuft
