//! \file edits.cpp
//! The project edits of the modeler and the CLI (tuft/edits.h).

#include "tuft/edits.h"

#include "edits_internal.h"
#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/profile.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <utility>

namespace tuft {

namespace fs = std::filesystem;

namespace {

using edits_internal::findUserTuft;
using edits_internal::userTuft;

std::vector<Fill>::iterator findFill(Project& project, std::int32_t id) {
  const auto it = std::find_if(project.fills.begin(), project.fills.end(),
                               [id](const Fill& f) { return f.id == id; });
  if (it == project.fills.end())
    throw InvalidInput("fill " + std::to_string(id) + " does not exist");
  return it;
}

// A tuft baked from `fill` (the fill is about to go): its rig and spring become the tuft's own,
// under what the tuft sets itself, so that its chain and its spring settings stay as they were
// (buildRigs takes a tuft's rig, else its fill's; buildSpringRig the fill's keys, then the
// tuft's). A fill without them changes nothing.
void takeFillRig(Tuft& tuft, const Fill& fill) {
  const auto sets = [](const std::optional<RigSettings>& rig) {
    return rig && (rig->joints || rig->jointSpacing);
  };
  if (fill.rig && !sets(tuft.rig) && (!tuft.rig || sets(fill.rig))) tuft.rig = fill.rig;
  if (fill.spring) {
    SpringOverrides merged = *fill.spring;
    if (const std::optional<SpringOverrides>& own = tuft.spring) {
      if (own->stiffness) merged.stiffness = own->stiffness;
      if (own->gravityPower) merged.gravityPower = own->gravityPower;
      if (own->gravityDir) merged.gravityDir = own->gravityDir;
      if (own->dragForce) merged.dragForce = own->dragForce;
      if (own->hitRadiusScale) merged.hitRadiusScale = own->hitRadiusScale;
    }
    tuft.spring = merged;
  }
}

void checkFillEnds(const Project& project, const Fill& fill) {
  const std::string what = fill.id ? "fill " + std::to_string(fill.id) : std::string("new fill");
  if (!project.findTuft(fill.start))
    throw InvalidInput(what + ": its start tuft " + std::to_string(fill.start) +
                       " is not a drawn tuft of the project");
  if (!project.findTuft(fill.end))
    throw InvalidInput(what + ": its end tuft " + std::to_string(fill.end) +
                       " is not a drawn tuft of the project");
}

// A new user tuft made from `source`: the next id, `suffix` after its name, no fill, in the
// source's group (at its end) when the source is in one (groups.h).
EditResult addDerived(const Project& project, const Tuft& source, Tuft derived,
                      const std::string& suffix, const HeadSurface& head) {
  derived.id = project.nextTuftId();
  derived.name =
      source.name.empty() ? "Tuft " + std::to_string(source.id) + suffix : source.name + suffix;
  derived.fill.reset();
  derived.mirrorOf.reset(); // a copy is nobody's twin (symmetry.h)
  snapRootToScalp(derived, head);
  EditResult result{project, derived.id, {}};
  for (TuftGroup& group : result.project.groups)
    if (std::find(group.tufts.begin(), group.tufts.end(), source.id) != group.tufts.end()) {
      group.tufts.push_back(derived.id);
      break;
    }
  result.project.tufts.push_back(std::move(derived));
  return result;
}

} // namespace

EditResult addTuft(const Project& project, Tuft tuft) {
  if (tuft.points.size() < 2)
    throw InvalidInput("a tuft needs at least 2 control points, got " +
                       std::to_string(tuft.points.size()));
  tuft.id = project.nextTuftId();
  if (tuft.name.empty()) tuft.name = "Tuft " + std::to_string(tuft.id);
  EditResult result{project, tuft.id, {}};
  result.project.tufts.push_back(std::move(tuft));
  return result;
}

EditResult deleteTuft(const Project& project, std::int32_t id) {
  EditResult result{project, 0, {}};
  Project& edited = result.project;
  edited.tufts.erase(findUserTuft(edited, id));
  for (Tuft& t : edited.tufts) // its twin, if any, is a twin no longer (symmetry.h)
    if (t.mirrorOf == id) t.mirrorOf.reset();
  for (TuftGroup& group : edited.groups) // groups left empty stay (groups.h)
    group.tufts.erase(std::remove(group.tufts.begin(), group.tufts.end(), id), group.tufts.end());
  for (const Fill& f : edited.fills)
    if (f.start == id || f.end == id) result.removedFills.push_back(f.id);
  edited.fills.erase(std::remove_if(edited.fills.begin(), edited.fills.end(),
                                    [id](const Fill& f) { return f.start == id || f.end == id; }),
                     edited.fills.end());
  return result;
}

Project updateTuft(const Project& project, const Tuft& tuft) {
  Project edited = project;
  *findUserTuft(edited, tuft.id) = tuft;
  return edited;
}

Project editTuft(const Project& project, std::int32_t id, const std::function<void(Tuft&)>& edit) {
  Project edited = project;
  Tuft& tuft = *findUserTuft(edited, id);
  edit(tuft);
  if (tuft.id != id) throw InvalidInput("tuft " + std::to_string(id) + ": an edit changed its id");
  return edited;
}

Project editSpringSettings(const Project& project,
                           const std::function<void(SpringSettings&)>& edit) {
  Project edited = project;
  SpringSettings spring = project.settings.spring.value_or(SpringSettings{});
  edit(spring);
  edited.settings.spring = spring;
  return edited;
}

EditResult duplicateTuft(const Project& project, std::int32_t id, const HeadSurface& head) {
  const Tuft& source = userTuft(project, id);
  Tuft turned = source;
  for (Vec3& p : turned.points)
    p = edits_internal::turnAboutVertical(head.center(), kDuplicateTurnDegrees, p);
  return addDerived(project, source, std::move(turned), " copy", head);
}

EditResult mirrorTuft(const Project& project, std::int32_t id, const HeadSurface& head) {
  const Tuft& source = userTuft(project, id);
  Tuft mirrored = source;
  // The plane x = H.x: the head's plane of symmetry in the modelling frame (front = -Y).
  const double hx = head.center().x;
  for (Vec3& p : mirrored.points) p.x = 2 * hx - p.x;
  return addDerived(project, source, std::move(mirrored), " mirrored", head);
}

Project moveControlPoint(const Project& project, std::int32_t tuftId, std::size_t index,
                         const Vec3& position, const HeadSurface& head) {
  Project edited = project;
  Tuft& tuft = *findUserTuft(edited, tuftId);
  if (index >= tuft.points.size())
    throw InvalidInput("tuft " + std::to_string(tuftId) + " has no control point " +
                       std::to_string(index + 1) + " (it has " +
                       std::to_string(tuft.points.size()) + ")");
  Vec3 target = position;
  if (index == 0) {
    const Vec3 direction = position - head.center();
    const std::optional<SurfaceHit> hit =
        glm::length(direction) > 0 ? head.scalpPoint(direction) : std::nullopt;
    if (!hit)
      throw InvalidInput("tuft " + std::to_string(tuftId) +
                         ": the root must lie on the scalp, and no ray from the head's centre "
                         "towards that point leaves the head");
    target = hit->point;
  }
  tuft.points[index] = target;
  return edited;
}

void snapRootToScalp(Tuft& tuft, const HeadSurface& head) {
  if (tuft.points.empty()) return;
  const Vec3 direction = tuft.points.front() - head.center();
  if (glm::length(direction) == 0) return;
  const std::optional<SurfaceHit> hit = head.scalpPoint(direction);
  if (!hit) return;
  const Vec3 shift = hit->point - tuft.points.front();
  for (Vec3& p : tuft.points) p += shift;
}

void setProfileShape(Tuft& tuft, ProfileShape shape) {
  if (shape == ProfileShape::Curve && tuft.profileCurve.empty())
    tuft.profileCurve = startingProfileCurve(tuft);
  tuft.profile = shape;
}

std::vector<double> startingProfileCurve(const Tuft& tuft) {
  const ProfileShape shape =
      tuft.profile == ProfileShape::Curve ? ProfileShape::Smooth : tuft.profile;
  std::vector<double> values(kStartingProfileCurveValues);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double s = curvePosition(i, values.size());
    const double v = profileDiameter(shape, s, 1.0, peakFraction(tuft.p));
    values[i] = std::clamp(v, kMinProfileCurveValue, 1.0);
  }
  return values;
}

EditResult addFill(const Project& project, Fill fill) {
  fill.id = 0;
  checkFillEnds(project, fill);
  fill.id = project.nextFillId();
  if (fill.name.empty()) fill.name = "Fill " + std::to_string(fill.id);
  EditResult result{project, fill.id, {}};
  result.project.fills.push_back(std::move(fill));
  return result;
}

Project deleteFill(const Project& project, std::int32_t id) {
  Project edited = project;
  edited.fills.erase(findFill(edited, id));
  return edited;
}

Project updateFill(const Project& project, const Fill& fill) {
  Project edited = project;
  Fill& target = *findFill(edited, fill.id);
  checkFillEnds(project, fill);
  target = fill;
  return edited;
}

Project bakeFill(const Project& project, std::int32_t id, const HeadSurface& head) {
  Project baked = project;
  const auto gone = findFill(baked, id);
  const Fill fill = *gone;
  baked.fills.erase(gone);
  // A tuft baked from it before keeps what the fill gave it too.
  for (Tuft& tuft : baked.tufts)
    if (tuft.fill == id) takeFillRig(tuft, fill);
  Hairstyle style = expandHairstyle(project, head);
  for (std::size_t i = 0; i < style.tufts.size(); ++i) {
    if (style.generatingFill(i) != id) continue;
    takeFillRig(style.tufts[i], fill);
    baked.tufts.push_back(std::move(style.tufts[i]));
  }
  return baked;
}

Project bakeAllFills(const Project& project, const HeadSurface& head) {
  Hairstyle style = expandHairstyle(project, head);
  Project baked = project;
  baked.fills.clear();
  // Every tuft that names a fill of the project (generated ones, and user tufts baked before)
  // keeps that fill's rig and spring.
  for (std::size_t i = 0; i < style.tufts.size(); ++i) {
    Tuft& tuft = i < style.userTufts ? baked.tufts[i] : style.tufts[i];
    if (!tuft.fill) continue;
    if (const Fill* fill = project.findFill(*tuft.fill)) takeFillRig(tuft, *fill);
  }
  // The user's own tufts as the project has them (a stroke kept outside the head keeps the
  // points it was drawn with, and its option), then every generated one.
  baked.tufts.insert(
      baked.tufts.end(),
      std::make_move_iterator(style.tufts.begin() + static_cast<std::ptrdiff_t>(style.userTufts)),
      std::make_move_iterator(style.tufts.end()));
  return baked;
}

Project withAbsoluteHeadPath(Project project, const std::string& projectDir) {
  project = withAbsoluteReferencePaths(std::move(project), projectDir); // references.h
  if (project.head.path.empty()) return project;
  fs::path head(project.head.path);
  if (head.is_relative()) {
    const fs::path base = projectDir.empty() ? fs::current_path() : fs::path(projectDir);
    head = fs::absolute(base / head);
  }
  project.head.path = head.lexically_normal().string();
  return project;
}

Project withHeadPathRelativeTo(Project project, const std::string& folder) {
  project = withReferencePathsRelativeTo(std::move(project), folder); // references.h
  if (project.head.path.empty() || folder.empty()) return project;
  std::error_code error;
  const fs::path base = fs::absolute(folder, error);
  if (error) return project;
  const fs::path relative = fs::path(project.head.path).lexically_relative(base);
  if (!relative.empty()) project.head.path = relative.generic_string();
  return project;
}

Project relocateProject(Project project, const std::string& projectDir,
                        const std::string& targetFile) {
  // Reference images may lie anywhere (references.h): relative to the target's folder.
  project = withReferencePathsRelativeTo(
      withAbsoluteReferencePaths(std::move(project), projectDir),
      fs::absolute(fs::path(targetFile)).parent_path().lexically_normal().string());
  if (project.head.path.empty()) return project;
  const fs::path head = withAbsoluteHeadPath(project, projectDir).head.path;
  const fs::path targetFolder = fs::absolute(fs::path(targetFile)).parent_path().lexically_normal();
  const fs::path relative = head.lexically_relative(targetFolder);
  if (relative.empty() || *relative.begin() == "..")
    throw InvalidInput(targetFile + ": the head file " + head.string() +
                       " would lie outside the project's folder (head paths stay inside it); "
                       "write the project into " +
                       head.parent_path().string() + " or a folder above it");
  project.head.path = relative.generic_string();
  return project;
}

} // namespace tuft
