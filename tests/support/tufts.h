#pragma once
//! \file tufts.h
//! Small tufts for tests of the sweep and of what is built on it.

#include "tuft/sweep.h"

#include <cstdint>

namespace tuft::test {

//! A lock of four control points standing up from (x, 0, 10) and leaning a little, D = 1.5,
//! p' = 0.4, coloured by its id: tufts at different x never touch.
inline TuftGeometry lockAt(int id, double x) {
  TuftGeometry t;
  t.id = id;
  t.controlPoints = {{x, 0, 10}, {x + 1, 0, 13}, {x + 1.5, 0.5, 16}, {x + 1, 1, 19}};
  t.maxDiameter = 1.5;
  t.peak = 0.4;
  t.color = {std::uint8_t(10 * id), 20, 30};
  return t;
}

} // namespace tuft::test
