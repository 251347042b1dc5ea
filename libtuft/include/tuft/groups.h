#pragma once
//! \file groups.h
//! Groups of user tufts (Project::groups): named sets of tufts that an editor shows together in
//! its list, hides and shows, and locks against edits in the view. A tuft is in one group at
//! most. Groups change nothing a project makes: exports, renders and `tuft info` include hidden
//! and locked tufts as any other (hiding is what an editor draws). The file keeps them
//! (docs/project-format.md, "groups"), written only when there are some. Like edits.h, each
//! function leaves its input untouched and throws InvalidInput, naming the group or tuft, when
//! the edit cannot be made.

#include "tuft/edits.h"
#include "tuft/project.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tuft {

//! The group the user tuft `id` is in; null when it is in none.
const TuftGroup* groupOf(const Project& project, std::int32_t tuftId);

//! What an editor calls the group: its name, or "Group <id>" when it has none.
std::string groupLabel(const TuftGroup& group);

//! Whether the tuft `id` is in a hidden group.
bool isTuftHidden(const Project& project, std::int32_t tuftId);
//! Whether the tuft `id` is in a locked group.
bool isTuftLocked(const Project& project, std::int32_t tuftId);

//! A new group with the next free id (Project::nextGroupId) holding `tufts` (in the order given,
//! duplicates dropped), each taken out of the group it was in; a group left empty by that stays.
//! An empty name becomes "Group <id>". InvalidInput for an empty list or an id that is not a user
//! tuft. EditResult::id is the group's id.
EditResult createGroup(const Project& project, const std::string& name,
                       const std::vector<std::int32_t>& tufts);

//! Removes the group `id`; its tufts stay, in no group. InvalidInput for an unknown group.
Project ungroup(const Project& project, std::int32_t groupId);

//! Renames the group `id` (an empty name becomes "Group <id>"). InvalidInput for an unknown
//! group.
Project renameGroup(const Project& project, std::int32_t groupId, const std::string& name);

//! Hides or shows the group `id`. InvalidInput for an unknown group.
Project setGroupHidden(const Project& project, std::int32_t groupId, bool hidden);

//! Locks or unlocks the group `id`. InvalidInput for an unknown group.
Project setGroupLocked(const Project& project, std::int32_t groupId, bool locked);

//! Adds `tufts` to the group `id` (at its end, those already in it staying where they are),
//! taking each out of the group it was in (an empty list changes nothing). InvalidInput for an
//! unknown group or tuft.
Project addToGroup(const Project& project, std::int32_t groupId,
                   const std::vector<std::int32_t>& tufts);

//! Takes `tufts` out of their groups (groups left empty stay; a tuft in none is no error).
//! InvalidInput for an unknown tuft.
Project removeFromGroups(const Project& project, const std::vector<std::int32_t>& tufts);

} // namespace tuft
