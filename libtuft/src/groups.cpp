//! \file groups.cpp
//! Groups of user tufts (tuft/groups.h).

#include "tuft/groups.h"

#include "edits_internal.h"
#include "tuft/error.h"

#include <algorithm>
#include <unordered_set>
#include <utility>

namespace tuft {

namespace {

std::vector<TuftGroup>::iterator findGroup(Project& project, std::int32_t id) {
  const auto it = std::find_if(project.groups.begin(), project.groups.end(),
                               [id](const TuftGroup& g) { return g.id == id; });
  if (it == project.groups.end())
    throw InvalidInput("group " + std::to_string(id) + " does not exist");
  return it;
}

bool contains(const std::vector<std::int32_t>& ids, std::int32_t id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// `tufts` without repeats, in the order given; InvalidInput for one that is not a user tuft.
std::vector<std::int32_t> knownTufts(const Project& project,
                                     const std::vector<std::int32_t>& tufts) {
  std::vector<std::int32_t> unique;
  std::unordered_set<std::int32_t> seen;
  for (const std::int32_t id : tufts) {
    edits_internal::userTuft(project, id);
    if (seen.insert(id).second) unique.push_back(id);
  }
  return unique;
}

// Takes `tufts` out of every group but `keep` (0: out of all of them).
void takeOut(Project& project, const std::vector<std::int32_t>& tufts, std::int32_t keep = 0) {
  const std::unordered_set<std::int32_t> gone(tufts.begin(), tufts.end());
  for (TuftGroup& group : project.groups) {
    if (group.id == keep && keep != 0) continue;
    group.tufts.erase(std::remove_if(group.tufts.begin(), group.tufts.end(),
                                     [&](std::int32_t id) { return gone.count(id) != 0; }),
                      group.tufts.end());
  }
}

std::string groupName(const std::string& name, std::int32_t id) {
  return name.empty() ? "Group " + std::to_string(id) : name;
}

} // namespace

const TuftGroup* groupOf(const Project& project, std::int32_t tuftId) {
  for (const TuftGroup& group : project.groups)
    if (contains(group.tufts, tuftId)) return &group;
  return nullptr;
}

bool isTuftHidden(const Project& project, std::int32_t tuftId) {
  const TuftGroup* group = groupOf(project, tuftId);
  return group && group->hidden;
}

bool isTuftLocked(const Project& project, std::int32_t tuftId) {
  const TuftGroup* group = groupOf(project, tuftId);
  return group && group->locked;
}

EditResult createGroup(const Project& project, const std::string& name,
                       const std::vector<std::int32_t>& tufts) {
  if (tufts.empty()) throw InvalidInput("a new group needs at least one tuft");
  const std::vector<std::int32_t> members = knownTufts(project, tufts);
  TuftGroup group;
  group.id = project.nextGroupId();
  group.name = groupName(name, group.id);
  group.tufts = members;
  EditResult result{project, group.id, {}};
  takeOut(result.project, members);
  result.project.groups.push_back(std::move(group));
  return result;
}

Project ungroup(const Project& project, std::int32_t groupId) {
  Project edited = project;
  edited.groups.erase(findGroup(edited, groupId));
  return edited;
}

Project renameGroup(const Project& project, std::int32_t groupId, const std::string& name) {
  Project edited = project;
  findGroup(edited, groupId)->name = groupName(name, groupId);
  return edited;
}

Project setGroupHidden(const Project& project, std::int32_t groupId, bool hidden) {
  Project edited = project;
  findGroup(edited, groupId)->hidden = hidden;
  return edited;
}

Project setGroupLocked(const Project& project, std::int32_t groupId, bool locked) {
  Project edited = project;
  findGroup(edited, groupId)->locked = locked;
  return edited;
}

Project addToGroup(const Project& project, std::int32_t groupId,
                   const std::vector<std::int32_t>& tufts) {
  Project edited = project;
  findGroup(edited, groupId);
  const std::vector<std::int32_t> members = knownTufts(project, tufts);
  takeOut(edited, members, groupId);
  TuftGroup& group = *findGroup(edited, groupId);
  for (const std::int32_t id : members)
    if (!contains(group.tufts, id)) group.tufts.push_back(id);
  return edited;
}

Project removeFromGroups(const Project& project, const std::vector<std::int32_t>& tufts) {
  Project edited = project;
  takeOut(edited, knownTufts(project, tufts));
  return edited;
}

std::string groupLabel(const TuftGroup& group) {
  return group.name.empty() ? "Group " + std::to_string(group.id) : group.name;
}

std::vector<std::int32_t> hiddenTufts(const Project& project, const Hairstyle& hairstyle) {
  std::vector<std::int32_t> hidden;
  if (std::none_of(project.groups.begin(), project.groups.end(),
                   [](const TuftGroup& g) { return g.hidden; }))
    return hidden;
  for (std::size_t i = 0; i < hairstyle.tufts.size(); ++i) {
    const Tuft& tuft = hairstyle.tufts[i];
    const std::optional<std::int32_t> fill = hairstyle.generatingFill(i);
    const Fill* from = fill ? project.findFill(*fill) : nullptr;
    const bool out =
        fill ? from && isTuftHidden(project, from->start) && isTuftHidden(project, from->end)
             : isTuftHidden(project, tuft.id);
    if (out) hidden.push_back(tuft.id);
  }
  return hidden;
}

} // namespace tuft
