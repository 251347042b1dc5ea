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

//! lockAt with a stroke that bends much more (five points round a square), so that it needs
//! more samples than lockAt.
inline TuftGeometry curlAt(int id, double x) {
  TuftGeometry t = lockAt(id, x);
  t.controlPoints = {{x, 0, 10}, {x + 3, 0, 11}, {x + 3, 3, 12}, {x, 3, 13}, {x, 0, 14}};
  return t;
}

//! A straight tuft standing on H's vertical for H at the origin: P_0 = (0, 0, 9),
//! S_1 = (0, 0, 10), tip (0, 0, 18), so s = (z - 9) / 9 and the root lies at s = 1/9. The
//! direction away from H is the tangent, so the first frame's normal is the sweep's fixed
//! choice for that case, +x, and the binormal +y: every ring lies in a plane z = const with
//! (x, y) = r (shape x, shape y). D = 2, p' = 0.4.
inline TuftGeometry straightTuft(int id = 1) {
  TuftGeometry t;
  t.id = id;
  t.controlPoints = {{0, 0, 10}, {0, 0, 14}, {0, 0, 18}};
  t.maxDiameter = 2.0;
  t.peak = 0.4;
  return t;
}

} // namespace tuft::test
