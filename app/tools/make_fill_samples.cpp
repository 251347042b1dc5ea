// tuft-make-fill-samples OUTDIR: writes the sample hairstyles of the tuft generator on the
// builtin head:
//   fig10-base.tuft.json         the two base tufts of the paper's Fig. 10
//   fig11a..fig11h.tuft.json     Fig. 11: the same two tufts with one fill each, (mW, mU, mD) =
//                                (33,1,1) (80,1,1) (42,46,1) (42,90,1) (42,1,70) (42,1,100)
//                                (42,90,98) and (42,90,98) with random placement
//   anime-fill.tuft.json         a full hairstyle made mostly by fills from six user tufts,
//                                kept outside the head (docs/method.md); the Fig. 10 and 11
//                                samples are the paper's, as generated
// Every control point is placed by where it sits seen from H (azimuth and elevation, degrees)
// and how far above the scalp (found by a ray from H), so the strokes follow the real head.

#include "sample_building.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/vtk/head_io.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using tuft::Vec3;
using tuft::tools::addTuft;
using tuft::tools::newProject;
using tuft::tools::Placer;

tuft::Fill& addFill(tuft::Project& project, const std::string& name, std::int32_t start,
                    std::int32_t end, int mW, int mU, int mD) {
  tuft::Fill f;
  f.id = project.nextFillId();
  f.name = name;
  f.start = start;
  f.end = end;
  f.mW = mW;
  f.mU = mU;
  f.mD = mD;
  project.fills.push_back(f);
  return project.fills.back();
}

// A lock lying on the back of the head: from its root at elevation 25 degrees down over the
// occiput to the nape, a little above the scalp all the way, so that the rotations of 4.2 keep
// it on the head.
std::vector<Vec3> backLock(const Placer& at, double azimuth) {
  return {at.onScalp(azimuth, 25, 0), at.onScalp(azimuth, 8, 0.9), at.onScalp(azimuth, -12, 1.3),
          at.onScalp(azimuth, -30, 1.4)};
}

// Fig. 10: two base tufts on the back of the head, the first wider than the second. They are
// 110 degrees apart (about 18 cm along the scalp) so that, with the default k, Fig. 11's
// densities give visibly different counts: N = 2 at mW = 33, 3 at 42, 6 at 80.
tuft::Project fig10(const Placer& at) {
  tuft::Project project = newProject("Fig. 10: two base tufts");
  addTuft(project, "T_A", backLock(at, 35), 70, 35, 0x3f5aa8);
  addTuft(project, "T_B", backLock(at, 145), 35, 35, 0x8a4fb0);
  return project;
}

struct Variant {
  const char* file;
  int mW, mU, mD;
  bool random;
};

tuft::Project fig11(const Placer& at, const Variant& v) {
  tuft::Project project = fig10(at);
  char name[96];
  std::snprintf(name, sizeof name, "Fig. 11: (mW, mU, mD) = (%d, %d, %d)%s", v.mW, v.mU, v.mD,
                v.random ? ", random" : "");
  project.name = name;
  tuft::Fill& f = addFill(project, "between T_A and T_B", 1, 2, v.mW, v.mU, v.mD);
  f.random = v.random;
  f.seed = 11;
  return project;
}

// A full anime hairstyle from six user tufts and three fills: the back and sides all from two
// side locks (with crown and neck columns), the fringe from two bangs, and an ahoge on top.
tuft::Project animeFill(const Placer& at) {
  tuft::Project project = newProject("Anime hairstyle from fills");
  // Side locks in front of the ears, down to the jaw: the fill runs from the left one
  // counter-clockwise seen from above (behind the head) to the right one.
  const std::int32_t left =
      addTuft(project, "left side lock",
              {at.onScalp(-25, 20, 0), at.onScalp(-22, 2, 1.0), at.onScalp(-20, -20, 1.4),
               at.onScalp(-18, -38, 1.6), at.onScalp(-16, -52, 1.8)},
              70, 30, 0x4b3a7a)
          .id;
  const std::int32_t right =
      addTuft(project, "right side lock",
              {at.onScalp(-155, 20, 0), at.onScalp(-158, 2, 1.0), at.onScalp(-160, -20, 1.4),
               at.onScalp(-162, -38, 1.6), at.onScalp(-164, -52, 1.8)},
              70, 30, 0x5d4a94)
          .id;
  tuft::Fill& sides = addFill(project, "sides and back", left, right, 100, 90, 1);
  sides.random = true;
  sides.seed = 2024;

  // Bangs: over the forehead, ending above the eyes; the fill spreads them across the front.
  const std::int32_t bangRight = addTuft(project, "fringe right",
                                         {at.onScalp(-138, 62, 0), at.onScalp(-136, 45, 0.9),
                                          at.onScalp(-134, 28, 1.3), at.onScalp(-132, 14, 1.4)},
                                         55, 30, 0x5d4a94)
                                     .id;
  const std::int32_t bangLeft = addTuft(project, "fringe left",
                                        {at.onScalp(-42, 62, 0), at.onScalp(-44, 45, 0.9),
                                         at.onScalp(-46, 28, 1.3), at.onScalp(-48, 14, 1.4)},
                                        55, 30, 0x4b3a7a)
                                    .id;
  tuft::Fill& fringe = addFill(project, "fringe", bangRight, bangLeft, 100, 70, 1);
  fringe.random = true;
  fringe.seed = 7;

  // Crown cover: one lock from the top of the head down the back, filled once around so
  // that the whorl at the crown is covered whatever the other fills leave.
  const std::int32_t crown =
      addTuft(project, "crown",
              {at.onScalp(90, 84, 0), at.onScalp(90, 64, 0.8), at.onScalp(90, 44, 1.2)}, 80, 30,
              0x4b3a7a)
          .id;
  addFill(project, "crown whorl", crown, crown, 60, 1, 1);

  // Ahoge: the antenna lock standing up and curling forwards.
  addTuft(project, "ahoge",
          {at.onScalp(-70, 80, 0), at.onScalp(-80, 84, 2.5), at.onScalp(-92, 78, 4.5),
           at.onScalp(-100, 68, 4.8)},
          22, 25, 0x5d4a94);
  return project;
}

} // namespace

int main(int argc, char** argv) {
  return tuft::tools::runSampleTool(argc, argv, "tuft-make-fill-samples", [](const Placer& at) {
    tuft::tools::SampleProjects projects;
    projects.emplace_back("fig10-base.tuft.json", fig10(at));
    const Variant variants[] = {{"fig11a", 33, 1, 1, false},   {"fig11b", 80, 1, 1, false},
                                {"fig11c", 42, 46, 1, false},  {"fig11d", 42, 90, 1, false},
                                {"fig11e", 42, 1, 70, false},  {"fig11f", 42, 1, 100, false},
                                {"fig11g", 42, 90, 98, false}, {"fig11h", 42, 90, 98, true}};
    for (const Variant& v : variants)
      projects.emplace_back(std::string(v.file) + ".tuft.json", fig11(at, v));
    projects.emplace_back("anime-fill.tuft.json", tuft::tools::keptOutside(animeFill(at)));
    return projects;
  });
}
