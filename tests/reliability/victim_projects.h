#pragma once
//! \file victim_projects.h
//! The two projects the atomic-save test alternates between (save_victim.cpp writes them,
//! kill_test.cpp checks the file against them). Both are large enough that one save takes
//! many milliseconds, so that random kills land inside the write, and they differ in every
//! tuft, so that a file mixing the two cannot equal either.

#include "tuft/project.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace tuft::reliability {

//! Tufts in each victim project, and control points in each tuft.
constexpr int kVictimTufts = 600;
constexpr int kVictimPoints = 40;

//! Victim project `which` (0 or 1): kVictimTufts tufts of kVictimPoints points each, on
//! spirals around the builtin head; about 1.6 MB of text.
inline Project victimProject(int which) {
  Project project;
  project.name = which == 0 ? "victim A" : "victim B";
  project.head.center = Vec3(0.0, 0.0, 1.2);
  const double phase = which == 0 ? 0.0 : 0.5;
  for (int t = 0; t < kVictimTufts; ++t) {
    Tuft tuft;
    tuft.id = t + 1;
    tuft.name = "tuft " + std::to_string(t) + (which == 0 ? "a" : "b");
    tuft.d = 1 + (t * 7 + which) % 100;
    tuft.p = 1 + (t * 13 + 50 * which) % 100;
    tuft.color = Color{static_cast<std::uint8_t>(t % 256), static_cast<std::uint8_t>(which * 200),
                       static_cast<std::uint8_t>((t * 3) % 256)};
    const double azimuth = 2.0 * 3.141592653589793 * t / kVictimTufts + phase;
    for (int i = 0; i < kVictimPoints; ++i) {
      const double r = 1.0 + 0.01 * i;
      tuft.points.emplace_back(r * std::cos(azimuth + 0.02 * i), r * std::sin(azimuth + 0.02 * i),
                               1.5 - 0.03 * i);
    }
    project.tufts.push_back(std::move(tuft));
  }
  return project;
}

} // namespace tuft::reliability
