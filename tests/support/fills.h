#pragma once
//! \file fills.h
//! A sphere head and tufts hanging from it, for the tests of fills and of the edits that
//! bake them.

#include "tuft/head.h"
#include "tuft/project.h"

#include "shapes.h"

#include <cmath>
#include <string>

namespace tuft::test {

//! The unit vector of azimuth theta and elevation phi (radians).
inline Vec3 dir(double theta, double phi) {
  return {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
}

//! A sphere head of radius 9.5 cm around the origin, like the cranium of the builtin head.
inline const HeadSurface& sphereHead() {
  static const HeadSurface head(icosphere(4, 9.5));
  return head;
}

//! A tuft hanging down along sphereHead() from the scalp point in direction (theta, phi): its
//! points leave the scalp outwards and fall towards the neck, all at the root's azimuth.
inline Tuft hangingTuft(std::int32_t id, double theta, double phi, int d = 50, int p = 50,
                        int points = 4) {
  Tuft t;
  t.id = id;
  t.name = "base " + std::to_string(id);
  t.d = d;
  t.p = p;
  const auto hit = sphereHead().scalpPoint(dir(theta, phi));
  t.points.push_back(hit ? hit->point : 9.5 * dir(theta, phi));
  for (int i = 1; i < points; ++i)
    t.points.push_back((9.8 + 0.4 * i) * dir(theta + 0.05 * i, phi - 0.3 * i));
  return t;
}

//! A fill (id 2) from `start` to `end` with the given densities.
inline Fill makeFill(std::int32_t start, std::int32_t end, int mW, int mU = 1, int mD = 1) {
  Fill f;
  f.id = 2;
  f.start = start;
  f.end = end;
  f.mW = mW;
  f.mU = mU;
  f.mD = mD;
  return f;
}

//! Three hanging tufts (ids 1, 5, 3) and two fills: 1 from tuft 1 to tuft 5 (m_W 50, m_U 40,
//! m_D 60), 4 once around from tuft 3 (m_W 30, m_D 80, random placement with seed 99).
inline Project twoFillProject() {
  constexpr double kPi = 3.14159265358979323846;
  Project project;
  project.name = "fills";
  project.tufts.push_back(hangingTuft(1, 0.0, 0.3, 60));
  project.tufts.push_back(hangingTuft(5, kPi / 2, 0.3, 40));
  project.tufts.push_back(hangingTuft(3, 2.5, 0.4, 50));
  Fill f1 = makeFill(1, 5, 50, 40, 60);
  f1.id = 1;
  Fill f2 = makeFill(3, 3, 30, 1, 80);
  f2.id = 4;
  f2.random = true;
  f2.seed = 99;
  project.fills = {f1, f2};
  return project;
}

} // namespace tuft::test
