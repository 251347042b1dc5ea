#pragma once
//! \file edits_internal.h
//! Internal to libtuft: what the edits of several files share (edits.cpp, groups.cpp,
//! selection_edits.cpp): finding a user tuft to edit, and the turn about the vertical axis
//! through H that Duplicate and a selection's turn make.

#include "tuft/error.h"
#include "tuft/project.h"
#include "tuft/types.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace tuft::edits_internal {

//! The user tuft `id` of a project being edited; InvalidInput "tuft <id> does not exist".
inline std::vector<Tuft>::iterator findUserTuft(Project& project, std::int32_t id) {
  const auto it = std::find_if(project.tufts.begin(), project.tufts.end(),
                               [id](const Tuft& t) { return t.id == id; });
  if (it == project.tufts.end())
    throw InvalidInput("tuft " + std::to_string(id) + " does not exist");
  return it;
}

//! The user tuft `id` of a project that is not to be changed; InvalidInput as findUserTuft.
inline const Tuft& userTuft(const Project& project, std::int32_t id) {
  const Tuft* tuft = project.findTuft(id);
  if (!tuft) throw InvalidInput("tuft " + std::to_string(id) + " does not exist");
  return *tuft;
}

//! `p` turned by `degrees` about the vertical (Z) axis through `h`, counter-clockwise seen from
//! above; Z is kept exactly.
inline Vec3 turnAboutVertical(const Vec3& h, double degrees, const Vec3& p) {
  const double angle = degrees * M_PI / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec3 r = p - h;
  return h + Vec3(c * r.x - s * r.y, s * r.x + c * r.y, r.z);
}

} // namespace tuft::edits_internal
