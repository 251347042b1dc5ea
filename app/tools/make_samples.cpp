// tuft-make-samples OUTDIR: writes the hand-designed sample hairstyles on the builtin head:
//   fig9.tuft.json       the three strokes of the paper's Fig. 9, each with its two (d, p)
//   anime-bob.tuft.json  a full anime bob: fringe, side locks, back, crown and an ahoge, kept
//                        outside the head (docs/method.md); fig9 is the paper's, as drawn
//   anime-bob-rig.tuft.json  the anime bob with joint chains and spring bones (docs/rig.md)
// Every tuft is described by where its root sits (azimuth and elevation seen from H) and by the
// path its control points take around the head, so the strokes follow the real scalp: each
// point is placed at a height above the head surface found by a ray from H.

#include "sample_building.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/vtk/head_io.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using tuft::Vec3;
using tuft::tools::keptOutside;
using tuft::tools::newProject;
using tuft::tools::Placer;

// Fig. 9: three strokes, each shown with two (d, p) settings, around the back of the head.
tuft::Project fig9(const Placer& at) {
  tuft::Project project = newProject("Fig. 9: three strokes, two (d, p) each");
  struct Setting {
    int d, p;
  };
  const Setting settings[3][2] = {
      {{25, 50}, {50, 25}}, {{50, 40}, {75, 75}}, {{50, 65}, {100, 15}}};
  const double azimuths[3][2] = {{25, 52}, {79, 106}, {133, 160}};
  for (int stroke = 0; stroke < 3; ++stroke)
    for (int k = 0; k < 2; ++k) {
      const double a = azimuths[stroke][k];
      std::vector<Vec3> points;
      if (stroke == 0) // a gentle lock lying on the head
        points = {at.onScalp(a, 55, 0), at.onScalp(a, 30, 1.0), at.onScalp(a, 5, 1.4),
                  at.hanging(a, -6, 1.2)};
      else if (stroke == 1) // an S-curve flicking out at the end
        points = {at.onScalp(a, 60, 0), at.onScalp(a - 4, 35, 1.2), at.onScalp(a + 3, 10, 1.2),
                  at.hanging(a, -5, 1.6), at.hanging(a + 6, -9, 3.5)};
      else // a hook turning up at the tip
        points = {at.onScalp(a, 50, 0), at.onScalp(a, 25, 1.2), at.hanging(a, -3, 1.6),
                  at.hanging(a, -8, 2.6), at.hanging(a + 4, -7, 4.6)};
      const Setting s = settings[stroke][k];
      tuft::tools::addTuft(project,
                           "stroke " + std::to_string(stroke + 1) + " (" + std::to_string(s.d) +
                               ", " + std::to_string(s.p) + ")",
                           points, s.d, s.p,
                           stroke == 0   ? 0x6a4aa0
                           : stroke == 1 ? 0x3f6fb0
                                         : 0xb05a3c);
    }
  return project;
}

// A full anime bob: 7 fringe tufts, 3 side locks each side, 9 back tufts over 8 under them,
// 5 crown tufts, 4 at the temples and an ahoge.
tuft::Project animeBob(const Placer& at) {
  tuft::Project project = newProject("Anime bob");
  const unsigned base = 0x4b3a7a, light = 0x5d4a94, dark = 0x3c2d63;

  // Fringe: from the front of the crown over the forehead, ending above the eyes, the middle
  // ones shortest, the outer ones sweeping a little outwards.
  const double fringe[7] = {-90, -78, -102, -66, -114, -54, -126};
  for (int i = 0; i < 7; ++i) {
    const double a = fringe[i], out = (a + 90) * 0.25; // outer tufts fan outwards
    const double end = -1.0 - 0.6 * std::abs(a + 90) / 12.0;
    tuft::tools::addTuft(project, "fringe " + std::to_string(i + 1),
                         {at.onScalp(a, 62, 0), at.onScalp(a + out * 0.3, 42, 0.9),
                          at.onScalp(a + out * 0.7, 22, 1.3), at.onScalp(a + out, 8 + end, 1.4)},
                         i == 0 ? 45 : 50, 30, i % 2 ? light : base);
  }

  // Side locks framing the face, down to the chin, in front of and over the ears.
  const double sides[3] = {-40, -22, -4};
  for (int mirror = 0; mirror < 2; ++mirror)
    for (int i = 0; i < 3; ++i) {
      const double a = mirror ? -180 - sides[i] : sides[i];
      const double length = -9.5 - 1.2 * i;
      tuft::tools::addTuft(
          project, std::string(mirror ? "right" : "left") + " side " + std::to_string(i + 1),
          {at.onScalp(a, 52, 0), at.onScalp(a, 30, 1.1), at.hanging(a, -1, 1.4),
           at.hanging(a, length * 0.6, 1.5), at.hanging(a + (mirror ? -5 : 5), length, 1.2)},
          65, 35, i == 1 ? light : base);
    }

  // Back: a curtain from the crown to the nape, slightly flared at the bottom.
  for (int i = 0; i < 9; ++i) {
    const double a = 15 + 150.0 * i / 8.0;
    const double flare = (a - 90) * 0.08;
    tuft::tools::addTuft(project, "back " + std::to_string(i + 1),
                         {at.onScalp(a, 58, 0), at.onScalp(a, 30, 1.2), at.onScalp(a, 0, 1.6),
                          at.hanging(a + flare, -8, 1.8), at.hanging(a + 2 * flare, -12.5, 2.4)},
                         80, 30, i % 2 ? dark : base);
  }
  // Under the back curtain, between its tufts, so that no scalp shows through at the nape.
  for (int i = 0; i < 8; ++i) {
    const double a = 15 + 150.0 * (i + 0.5) / 8.0;
    tuft::tools::addTuft(project, "under " + std::to_string(i + 1),
                         {at.onScalp(a, 40, 0), at.onScalp(a, 15, 0.8), at.hanging(a, -6, 0.9),
                          at.hanging(a, -11, 1.2)},
                         70, 30, dark);
  }

  // Crown: from the front of the crown over the top and down the back, close to the scalp.
  for (int i = 0; i < 5; ++i) {
    const double a = 50 + 20.0 * i;
    tuft::tools::addTuft(project, "crown " + std::to_string(i + 1),
                         {at.onScalp(a - 180, 70, 0), at.onScalp(a, 84, 0.5),
                          at.onScalp(a, 60, 0.9), at.onScalp(a, 30, 1.1)},
                         80, 35, i % 2 ? base : light);
  }

  // Temples: the sides of the crown, above the side locks.
  const double temples[4] = {-15, 10, -165, 170};
  for (int i = 0; i < 4; ++i)
    tuft::tools::addTuft(project, "temple " + std::to_string(i + 1),
                         {at.onScalp(temples[i] + (i < 2 ? -20 : 20), 78, 0),
                          at.onScalp(temples[i], 62, 0.8), at.onScalp(temples[i], 40, 1.3),
                          at.onScalp(temples[i], 20, 1.5)},
                         80, 35, i % 2 ? base : light);

  // Ahoge: the single antenna lock standing up from the crown and curling forwards.
  tuft::tools::addTuft(project, "ahoge",
                       {at.onScalp(-60, 80, 0), at.onScalp(-70, 84, 2.5), at.onScalp(-85, 78, 4.5),
                        at.onScalp(-95, 68, 4.8)},
                       22, 25, light);
  return project;
}

// The anime bob with a joint chain per tuft and spring bones (docs/rig.md): the locks that
// hang (back, sides) swing freely, the fringe and the curtain under the back less, the tufts
// lying on the crown and the temples hardly at all, and the ahoge, without gravity and with
// little drag, bounces.
tuft::Project rigged(tuft::Project project) {
  project.name = "Anime bob, rigged";
  tuft::RigSettings rig;
  rig.jointSpacing = 2.5;
  project.settings.rig = rig;
  tuft::SpringSettings spring;
  spring.stiffness = 1.0;
  spring.gravityPower = 0.3;
  spring.dragForce = 0.45;
  project.settings.spring = spring;
  auto starts = [](const std::string& name, const char* prefix) {
    return name.rfind(prefix, 0) == 0;
  };
  for (tuft::Tuft& tuft : project.tufts) {
    tuft::SpringOverrides own;
    if (starts(tuft.name, "fringe") || starts(tuft.name, "under")) {
      own.stiffness = 2.0;
    } else if (starts(tuft.name, "crown") || starts(tuft.name, "temple")) {
      own.stiffness = 4.0;
      own.gravityPower = 0.1;
      own.dragForce = 0.7;
    } else if (starts(tuft.name, "ahoge")) {
      own.stiffness = 1.5;
      own.gravityPower = 0.0;
      own.dragForce = 0.2;
    } else {
      continue;
    }
    tuft.spring = own;
  }
  return project;
}

} // namespace

int main(int argc, char** argv) {
  return tuft::tools::runSampleTool(argc, argv, "tuft-make-samples", [](const Placer& at) {
    return tuft::tools::SampleProjects{
        {"fig9.tuft.json", fig9(at)},
        {"anime-bob.tuft.json", keptOutside(animeBob(at))},
        {"anime-bob-rig.tuft.json", rigged(keptOutside(animeBob(at)))}};
  });
}
