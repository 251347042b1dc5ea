#pragma once
//! \file hairstyle.h
//! From a project to what is drawn: the user tufts plus every fill's generated tufts,
//! numbered, and their sweep input.

#include "tuft/fill.h"
#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/project.h"

#include <vector>

namespace tuft {

//! Counts of one fill's output.
struct FillSummary {
  std::int32_t fillId = 0; //!< the fill
  int around = 0;          //!< N (4.1)
  int crown = 0;           //!< tufts towards the crown
  int neck = 0;            //!< tufts towards the neck
};

//! Every tuft of a project, user tufts first, then each fill's output in fill order
//! (around, crown, neck). Generated tufts get ids after the largest user id, in that order,
//! so baking keeps them.
struct Hairstyle {
  std::vector<Tuft> tufts;        //!< all tufts
  std::vector<FillSummary> fills; //!< one per fill, in order
};

//! Runs every fill of `project` on `head`. Throws InvalidInput naming the fill
//! ("fills[2]: ...") when one cannot be generated.
Hairstyle expandHairstyle(const Project& project, const HeadSurface& head);

//! Sweep input of every tuft of a hairstyle.
std::vector<TuftGeometry> hairGeometry(const std::vector<Tuft>& tufts,
                                       const ProjectSettings& settings);

} // namespace tuft
