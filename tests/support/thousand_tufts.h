#pragma once
//! \file thousand_tufts.h
//! The 1 000-tuft hairstyle that the modeler's timing test and its benchmark edit.

#include "tuft/head.h"
#include "tuft/project.h"

#include <cmath>

namespace tuft::test {

//! `project` with 1 000 user tufts (ids 1..1000) on a grid of directions over the upper head:
//! 20 rows of elevation 0.1 + 1.2 r / 20 rad by 50 azimuths 2 pi c / 50, each rooted where the
//! ray from H in that direction leaves the head, with two more points out and down, d = 30. A
//! direction without such a point is skipped, so callers check the count.
inline Project withThousandTufts(Project project, const HeadSurface& head) {
  constexpr double kPi = 3.14159265358979323846;
  std::int32_t id = 1;
  for (int row = 0; row < 20; ++row) {
    for (int column = 0; column < 50; ++column) {
      const double theta = 2 * kPi * column / 50.0;
      const double phi = 0.1 + 1.2 * row / 20.0;
      const Vec3 direction(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta),
                           std::sin(phi));
      const auto root = head.scalpPoint(direction);
      if (!root) continue;
      Tuft tuft;
      tuft.id = id++;
      tuft.points = {root->point, root->point + direction * 1.5 - Vec3(0, 0, 1.0),
                     root->point + direction * 2.0 - Vec3(0, 0, 3.0)};
      tuft.d = 30;
      project.tufts.push_back(tuft);
    }
  }
  return project;
}

} // namespace tuft::test
