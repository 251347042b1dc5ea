//! \file selection_edits.cpp
//! Edits of several user tufts at once (tuft/selection_edits.h).

#include "tuft/selection_edits.h"

#include "edits_internal.h"
#include "json_io.h"
#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace tuft {

namespace {

// The ids as a set; InvalidInput for an empty list or one that is not a user tuft.
std::unordered_set<std::int32_t> selectedTufts(const Project& project,
                                               const std::vector<std::int32_t>& ids) {
  if (ids.empty()) throw InvalidInput("no tufts selected");
  for (const std::int32_t id : ids) edits_internal::userTuft(project, id);
  return {ids.begin(), ids.end()};
}

// The largest magnitude of the components: 0 for no direction, and what a direction is divided
// by before it is normalised, so that neither a tiny nor a huge one underflows or overflows.
double largest(const Vec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void checkTransform(const SelectionTransform& t) {
  if (!(std::isfinite(t.scale) && t.scale > 0.0))
    throw InvalidInput("the scale must be a finite number above 0, got " +
                       json_io::formatNumber(t.scale));
  if (!std::isfinite(t.turnDegrees))
    throw InvalidInput("the turn must be a finite number of degrees, got " +
                       json_io::formatNumber(t.turnDegrees));
  if (!finite(t.axis)) throw InvalidInput("the turn's axis must be finite");
  if (t.turnDegrees != 0.0 && !(largest(t.axis) > 0.0))
    throw InvalidInput("the turn's axis has no direction (it is zero)");
  if (!finite(t.offset)) throw InvalidInput("the offset must be finite");
}

} // namespace

bool SelectionTransform::isIdentity() const {
  return offset == Vec3(0.0) && turnDegrees == 0.0 && scale == 1.0;
}

Vec3 transformPoint(const SelectionTransform& transform, const Vec3& center, const Vec3& p) {
  Vec3 q = transform.scale == 1.0 ? p : center + transform.scale * (p - center);
  if (transform.turnDegrees != 0.0) {
    const Vec3& a = transform.axis;
    if (a.x == 0.0 && a.y == 0.0 && a.z != 0.0) {
      // About the vertical: Duplicate's turn, Z kept exactly.
      const double degrees = a.z > 0.0 ? transform.turnDegrees : -transform.turnDegrees;
      q = edits_internal::turnAboutVertical(center, degrees, q);
    } else {
      // Rodrigues' rotation formula about the unit axis k.
      const Vec3 k = glm::normalize(a / largest(a));
      const double angle = transform.turnDegrees * M_PI / 180.0;
      const double c = std::cos(angle), s = std::sin(angle);
      const Vec3 r = q - center;
      q = center + (c * r + s * glm::cross(k, r) + (1.0 - c) * glm::dot(k, r) * k);
    }
  }
  return q + transform.offset;
}

Project transformTufts(const Project& project, const std::vector<std::int32_t>& ids,
                       const SelectionTransform& transform, const HeadSurface& head) {
  const std::unordered_set<std::int32_t> selected = selectedTufts(project, ids);
  checkTransform(transform);
  Project edited = project;
  if (transform.isIdentity()) return edited;
  const Vec3 h = head.center();
  for (Tuft& tuft : edited.tufts) {
    if (selected.count(tuft.id) == 0) continue;
    for (Vec3& p : tuft.points) p = transformPoint(transform, h, p);
    snapRootToScalp(tuft, head);
  }
  return edited;
}

Project editTufts(const Project& project, const std::vector<std::int32_t>& ids,
                  const std::function<void(Tuft&)>& edit) {
  const std::unordered_set<std::int32_t> selected = selectedTufts(project, ids);
  Project edited = project;
  for (Tuft& tuft : edited.tufts) {
    if (selected.count(tuft.id) == 0) continue;
    const std::int32_t id = tuft.id;
    edit(tuft);
    if (tuft.id != id)
      throw InvalidInput("tuft " + std::to_string(id) + ": an edit changed its id");
  }
  return edited;
}

EditResult deleteTufts(const Project& project, const std::vector<std::int32_t>& ids) {
  const std::unordered_set<std::int32_t> selected = selectedTufts(project, ids);
  // deleteTuft of each, in one go (one copy of the project, however many tufts go).
  const auto gone = [&](std::int32_t id) { return selected.count(id) != 0; };
  EditResult result{project, 0, {}};
  Project& edited = result.project;
  edited.tufts.erase(std::remove_if(edited.tufts.begin(), edited.tufts.end(),
                                    [&](const Tuft& t) { return gone(t.id); }),
                     edited.tufts.end());
  for (Tuft& t : edited.tufts) // a twin left behind is a twin no longer (symmetry.h)
    if (t.mirrorOf && gone(*t.mirrorOf)) t.mirrorOf.reset();
  for (TuftGroup& group : edited.groups) // groups left empty stay (groups.h)
    group.tufts.erase(std::remove_if(group.tufts.begin(), group.tufts.end(), gone),
                      group.tufts.end());
  for (const Fill& f : edited.fills)
    if (gone(f.start) || gone(f.end)) result.removedFills.push_back(f.id);
  edited.fills.erase(std::remove_if(edited.fills.begin(), edited.fills.end(),
                                    [&](const Fill& f) { return gone(f.start) || gone(f.end); }),
                     edited.fills.end());
  return result;
}

} // namespace tuft
