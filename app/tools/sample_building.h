#pragma once
//! \file sample_building.h
//! What the sample-making tools (tuft-make-samples, tuft-make-fill-samples,
//! tuft-make-style-samples) share: control points placed by their direction from H and their
//! height above the scalp, and tufts and projects with the fields the samples set.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/keep_outside.h"
#include "tuft/project.h"
#include "tuft/vtk/head_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tuft::tools {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

//! The unit direction of (azimuth, elevation) in degrees, z up.
inline Vec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * kDeg, e = elevationDeg * kDeg;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

//! Places control points on and around a head.
class Placer {
public:
  explicit Placer(const HeadSurface& head) : head_(head) {}

  //! The point `lift` above the scalp in the direction (azimuth, elevation) from H.
  Vec3 onScalp(double azimuthDeg, double elevationDeg, double lift) const {
    const Vec3 d = direction(azimuthDeg, elevationDeg);
    const auto hit = head_.scalpPoint(d);
    if (!hit)
      throw Error("no scalp at azimuth " + std::to_string(azimuthDeg) + ", elevation " +
                  std::to_string(elevationDeg));
    return hit->point + lift * d;
  }

  //! A point of hair hanging straight down at height z, on the azimuth's side, `lift` outside
  //! the widest part of the head above z (so it clears ears and jaw).
  Vec3 hanging(double azimuthDeg, double z, double lift) const {
    const Vec3 d{std::cos(azimuthDeg * kDeg), std::sin(azimuthDeg * kDeg), 0.0};
    double widest = 0.0;
    const Vec3& h = head_.center();
    for (double zz = z; zz <= h.z; zz += 0.5)
      if (const auto hit = head_.lastHit({h.x, h.y, zz}, d))
        widest = std::max(widest, hit->distance);
    return Vec3{h.x, h.y, z} + (widest + lift) * d;
  }

private:
  const HeadSurface& head_;
};

//! 0xRRGGBB as a tuft colour.
inline Color color(unsigned rgb) {
  return {std::uint8_t(rgb >> 16), std::uint8_t(rgb >> 8), std::uint8_t(rgb)};
}

//! A project on the builtin mannequin head.
inline Project newProject(const std::string& name) {
  Project project;
  project.name = name;
  project.head.builtin = "mannequin";
  return project;
}

//! Appends a tuft with the next free id; the reference is valid until the next append.
inline Tuft& addTuft(Project& project, const std::string& name, std::vector<Vec3> points, int d,
                     int p, unsigned rgb) {
  Tuft t;
  t.id = project.nextTuftId();
  t.name = name;
  t.points = std::move(points);
  t.d = d;
  t.p = p;
  t.color = color(rgb);
  project.tufts.push_back(std::move(t));
  return project.tufts.back();
}

//! `project` with every tuft and fill kept outside the head by `margin` (docs/method.md,
//! "Keeping hair outside the head"), as the modeler makes them.
inline Project keptOutside(Project project, double margin = kDefaultOutsideMargin) {
  for (Tuft& t : project.tufts) t.keepOutside = margin;
  for (Fill& f : project.fills) f.keepOutside = margin;
  return project;
}

//! The projects a sample tool makes, by file name.
using SampleProjects = std::vector<std::pair<std::string, Project>>;

//! The whole of a sample tool's main: `<tool> OUTDIR` places the projects `make` returns on the
//! builtin mannequin head, writes each into OUTDIR (validated, atomically) and says what it
//! wrote; `report`, when given, may say more about each. Exit status 2 for a wrong command
//! line, 1 for an error (its message on stderr), 0 otherwise.
inline int
runSampleTool(int argc, char** argv, const char* tool,
              const std::function<SampleProjects(const Placer&)>& make,
              const std::function<void(const Project&, const HeadSurface&)>& report = {}) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", tool);
    return 2;
  }
  try {
    const HeadMesh head = vtk::loadBuiltinHead("mannequin");
    const HeadSurface surface(head);
    const std::string dir = argv[1];
    for (const auto& [file, project] : make(Placer(surface))) {
      saveProject(project, dir + "/" + file);
      std::printf("%s/%s: %zu tufts, %zu fills\n", dir.c_str(), file.c_str(), project.tufts.size(),
                  project.fills.size());
      if (report) report(project, surface);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 1;
  }
  return 0;
}

} // namespace tuft::tools
