// tuft-make-style-samples OUTDIR: writes the samples of the tuft styles (docs/styles.md) on
// the builtin head:
//   styles-shapes.tuft.json     the cross-sections side by side, seen end-on from behind
//   styles-twists.tuft.json     twisted ribbons side by side, seen from behind
//   styles-curls.tuft.json      waves, spirals, a tip curl and profile curves side by side
//   styles-hairstyle.tuft.json  an anime hairstyle made with them: ribbon fringe, twisted side
//                               locks, drill curls and a twisted ahoge
// Every tuft is described by where its root sits (azimuth and elevation seen from H) and by the
// path its control points take around the head, as in tuft-make-samples, so the strokes follow
// the real scalp.

#include "sample_building.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using tuft::CrossSectionShape;
using tuft::CurlKind;
using tuft::Vec3;
using tuft::tools::addTuft;
using tuft::tools::kDeg;
using tuft::tools::newProject;
using tuft::tools::Placer;

// One lock of the samplers: from high on the back of the head, over the scalp, then hanging
// straight down behind the neck, like the first stroke of Fig. 9.
std::vector<Vec3> samplerStroke(const Placer& at, double azimuth) {
  return {at.onScalp(azimuth, 55, 0), at.onScalp(azimuth, 30, 1.0), at.onScalp(azimuth, 5, 1.4),
          at.hanging(azimuth, -8, 1.4), at.hanging(azimuth, -16, 1.6)};
}

// The samplers' tufts stand side by side around the back, from one ear to the other.
double samplerAzimuth(int i, int count) {
  return 22.0 + (180.0 - 2 * 22.0) * i / (count - 1);
}

// Cross-sections, seen end-on: locks that leave the back of the head and turn straight towards
// a camera behind it, so that each one's outline is its cross-section at its widest. Two rows
// of five, left to right and top to bottom as seen from behind.
tuft::Project shapesSampler(const Placer& at) {
  tuft::Project project = newProject("Tuft styles: cross-sections, seen end-on from behind");
  struct Setting {
    const char* name;
    CrossSectionShape shape;
    double flatness, twist;
  };
  const Setting rows[2][5] = {{{"round", CrossSectionShape::Round, 0.0, 0.0},
                               {"ellipse, flatness 0.5", CrossSectionShape::Ellipse, 0.5, 0.0},
                               {"triangle", CrossSectionShape::Triangle, 0.0, 0.0},
                               {"diamond", CrossSectionShape::Diamond, 0.0, 0.0},
                               {"crescent", CrossSectionShape::Crescent, 0.0, 0.0}},
                              {{"ellipse, flatness 0.9", CrossSectionShape::Ellipse, 0.9, 0.0},
                               {"ellipse 0.9, twist 90", CrossSectionShape::Ellipse, 0.9, 90.0},
                               {"triangle, flatness 0.6", CrossSectionShape::Triangle, 0.6, 0.0},
                               {"diamond, flatness 0.7", CrossSectionShape::Diamond, 0.7, 0.0},
                               {"crescent, flatness 0.7", CrossSectionShape::Crescent, 0.7, 0.0}}};
  const double elevations[2] = {38, 3};
  const Vec3 towardsCamera{0, 1, 0}; // the back of the head looks towards +y
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < 5; ++i) {
      const Setting& s = rows[row][i];
      // Seen from behind, azimuth grows from left to right; the roots are 3.2 cm apart across
      // the back (x), wherever the head is narrower.
      const double across = at.onScalp(90.0, elevations[row], 0).y;
      const double azimuth = 90.0 + std::asin(3.2 * (i - 2) / across) / kDeg;
      const Vec3 root = at.onScalp(azimuth, elevations[row], 0);
      const Vec3 bend = at.onScalp(azimuth, elevations[row] - 6, 1.0);
      tuft::Tuft& t = addTuft(project, s.name,
                              {root, bend, bend + 3.0 * towardsCamera, bend + 8.0 * towardsCamera},
                              56, 45, row == 0 ? 0x5a6fb8 : 0x4a8fb0);
      t.style.shape = s.shape;
      t.style.flatness = s.flatness;
      t.style.twist = s.twist;
    }
  return project;
}

// Twists of flat locks hanging down the back, the untwisted one (blue) in the middle where it
// faces the camera; left to right as seen from behind.
tuft::Project twistSampler(const Placer& at) {
  tuft::Project project = newProject("Tuft styles: twists");
  struct Setting {
    const char* name;
    CrossSectionShape shape;
    double flatness, twist;
  };
  const Setting settings[] = {
      {"crescent 0.3, twist 180", CrossSectionShape::Crescent, 0.3, 180.0},
      {"twist 720", CrossSectionShape::Ellipse, 0.85, 720.0},
      {"twist 90", CrossSectionShape::Ellipse, 0.85, 90.0},
      {"ellipse 0.85, no twist", CrossSectionShape::Ellipse, 0.85, 0.0},
      {"twist 180", CrossSectionShape::Ellipse, 0.85, 180.0},
      {"twist 360", CrossSectionShape::Ellipse, 0.85, 360.0},
      {"twist -360", CrossSectionShape::Ellipse, 0.85, -360.0},
      {"diamond 0.6, twist 540", CrossSectionShape::Diamond, 0.6, 540.0},
  };
  const int count = int(std::size(settings));
  // Seen from behind, azimuth grows from left to right (the left ear is on the left).
  for (int i = 0; i < count; ++i) {
    const Setting& s = settings[i];
    tuft::Tuft& t = addTuft(project, s.name, samplerStroke(at, samplerAzimuth(i, count)), 62, 35,
                            s.twist == 0.0 ? 0x5a6fb8 : 0xb8663f);
    t.style.shape = s.shape;
    t.style.flatness = s.flatness;
    t.style.twist = s.twist;
  }
  return project;
}

// Curls and profile curves, left to right as seen from behind.
tuft::Project curlsSampler(const Placer& at) {
  tuft::Project project = newProject("Tuft styles: curls and profile curves");
  struct Setting {
    const char* name;
    tuft::Curl curl;
    std::vector<double> profile; // empty: the smooth profile
    CrossSectionShape shape;
    double flatness;
  };
  const Setting settings[] = {
      {"wave", {CurlKind::Wave, 0.5, 2.0, 0.2}, {}, CrossSectionShape::Round, 0.0},
      {"wave, ribbon", {CurlKind::Wave, 0.4, 2.0, 0.3}, {}, CrossSectionShape::Ellipse, 0.8},
      {"narrow spiral", {CurlKind::Spiral, 0.12, 4.0, 0.3}, {}, CrossSectionShape::Round, 0.0},
      {"wide spiral", {CurlKind::Spiral, 1.0, -2.5, 0.25}, {}, CrossSectionShape::Round, 0.0},
      {"tip curl", {CurlKind::Spiral, 1.2, 1.25, 0.6}, {}, CrossSectionShape::Round, 0.0},
      {"profile: two bulges", {}, {0.5, 1.0, 0.45, 0.9, 0.5, 0.2}, CrossSectionShape::Round, 0.0},
      {"profile: thin root, wide tip",
       {},
       {0.25, 0.35, 0.5, 0.75, 1.0, 0.8},
       CrossSectionShape::Ellipse,
       0.7},
  };
  const int count = int(std::size(settings));
  for (int i = 0; i < count; ++i) {
    const Setting& s = settings[i];
    tuft::Tuft& t = addTuft(project, s.name, samplerStroke(at, samplerAzimuth(i, count)), 44, 35,
                            i < 5 ? 0x6a4aa0 : 0x3f8f6f);
    t.style.curl = s.curl;
    t.style.shape = s.shape;
    t.style.flatness = s.flatness;
    if (!s.profile.empty()) {
      t.profile = tuft::ProfileShape::Curve;
      t.profileCurve = s.profile;
    }
  }
  return project;
}

// An anime hairstyle in the styles' own words: a fringe of flat ribbons, twisted locks framing
// the face, a crescent-shaped back, twin drill curls and a twisted ahoge.
tuft::Project styledHairstyle(const Placer& at) {
  tuft::Project project = newProject("Styled anime hairstyle");
  const unsigned base = 0xc89a4a, light = 0xd8ae62, dark = 0xa87a36;

  // Fringe: flat ribbons (ellipse) from the front of the crown over the forehead, the middle
  // ones shortest, each with a slight twist towards the outside.
  const double fringe[7] = {-90, -77, -103, -64, -116, -51, -129};
  for (int i = 0; i < 7; ++i) {
    const double a = fringe[i], out = (a + 90) * 0.25;
    const double end = -1.0 - 0.6 * std::abs(a + 90) / 13.0;
    tuft::Tuft& t = addTuft(project, "fringe " + std::to_string(i + 1),
                            {at.onScalp(a, 62, 0), at.onScalp(a + out * 0.3, 42, 0.9),
                             at.onScalp(a + out * 0.7, 22, 1.3), at.onScalp(a + out, 8 + end, 1.4)},
                            i == 0 ? 48 : 52, 30, i % 2 ? light : base);
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.75;
    t.style.twist = (a + 90) * 0.8;
  }

  // Side locks framing the face: twisted ribbons down to the chin.
  for (int mirror = 0; mirror < 2; ++mirror) {
    const double a = mirror ? -180 + 30 : -30;
    tuft::Tuft& t = addTuft(project, std::string(mirror ? "right" : "left") + " side lock",
                            {at.onScalp(a, 52, 0), at.onScalp(a, 30, 1.1), at.hanging(a, -1, 1.4),
                             at.hanging(a, -6, 1.5), at.hanging(a + (mirror ? -6 : 6), -11, 1.3)},
                            60, 35, light);
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.8;
    t.style.twist = mirror ? -200 : 200;
  }

  // Back: crescent-shaped tufts that hug the head, from the crown to the nape.
  for (int i = 0; i < 9; ++i) {
    const double a = 15 + 150.0 * i / 8.0;
    const double flare = (a - 90) * 0.08;
    tuft::Tuft& t = addTuft(project, "back " + std::to_string(i + 1),
                            {at.onScalp(a, 58, 0), at.onScalp(a, 30, 1.2), at.onScalp(a, 0, 1.6),
                             at.hanging(a + flare, -8, 1.8), at.hanging(a + 2 * flare, -12, 2.2)},
                            82, 30, i % 2 ? dark : base);
    t.style.shape = CrossSectionShape::Crescent;
    t.style.flatness = 0.35;
  }
  // Crown: wide flat tufts over the top.
  for (int i = 0; i < 5; ++i) {
    const double a = 50 + 20.0 * i;
    tuft::Tuft& t = addTuft(project, "crown " + std::to_string(i + 1),
                            {at.onScalp(a - 180, 70, 0), at.onScalp(a, 84, 0.5),
                             at.onScalp(a, 60, 0.9), at.onScalp(a, 30, 1.1)},
                            85, 35, i % 2 ? base : light);
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.5;
  }
  // Temples, between the crown and the side locks.
  const double temples[4] = {-15, 10, -165, 170};
  for (int i = 0; i < 4; ++i) {
    tuft::Tuft& t = addTuft(project, "temple " + std::to_string(i + 1),
                            {at.onScalp(temples[i] + (i < 2 ? -20 : 20), 78, 0),
                             at.onScalp(temples[i], 62, 0.8), at.onScalp(temples[i], 40, 1.3),
                             at.onScalp(temples[i], 20, 1.5)},
                            80, 35, i % 2 ? base : light);
    t.style.shape = CrossSectionShape::Ellipse;
    t.style.flatness = 0.5;
  }

  // Twin drills: spiral curls hanging behind the ears, with a profile that stays wide to the
  // end and closes quickly.
  for (int mirror = 0; mirror < 2; ++mirror) {
    const double a = mirror ? 180 - 35 : 35;
    tuft::Tuft& t = addTuft(project, std::string(mirror ? "right" : "left") + " drill",
                            {at.onScalp(a, 40, 0), at.onScalp(a, 18, 1.5), at.hanging(a, -6, 2.5),
                             at.hanging(a, -14, 3.0), at.hanging(a, -22, 3.0)},
                            60, 50, light);
    t.style.curl = {CurlKind::Spiral, 0.9, mirror ? -3.0 : 3.0, 0.3};
    t.profile = tuft::ProfileShape::Curve;
    t.profileCurve = {0.45, 0.8, 0.95, 1.0, 1.0, 0.9, 0.6};
  }

  // Ahoge: the antenna lock, a thin twisted ribbon standing up from the crown.
  tuft::Tuft& ahoge = addTuft(project, "ahoge",
                              {at.onScalp(-60, 80, 0), at.onScalp(-70, 84, 2.5),
                               at.onScalp(-85, 78, 4.5), at.onScalp(-95, 68, 4.8)},
                              26, 25, light);
  ahoge.style.shape = CrossSectionShape::Ellipse;
  ahoge.style.flatness = 0.8;
  ahoge.style.twist = 120;
  return project;
}

} // namespace

int main(int argc, char** argv) {
  return tuft::tools::runSampleTool(
      argc, argv, "tuft-make-style-samples",
      [](const Placer& at) {
        // All kept outside the head (docs/method.md), as the modeler makes tufts.
        using tuft::tools::keptOutside;
        return tuft::tools::SampleProjects{
            {"styles-shapes.tuft.json", keptOutside(shapesSampler(at))},
            {"styles-twists.tuft.json", keptOutside(twistSampler(at))},
            {"styles-curls.tuft.json", keptOutside(curlsSampler(at))},
            {"styles-hairstyle.tuft.json", keptOutside(styledHairstyle(at))}};
      },
      [](const tuft::Project& project, const tuft::HeadSurface& surface) {
        // Curls the sweep brings down (docs/styles.md), so that a sample shows what it says.
        for (const tuft::Tuft& t : project.tufts) {
          if (!t.style.curl.active()) continue;
          const double used =
              tuft::sweptCurlAmplitude(tuft::tuftGeometry(t, project.settings), surface.center(),
                                       project.settings.f, project.settings.sweep);
          if (used < t.style.curl.amplitude)
            std::printf("  %s: curl amplitude %.3g is swept as %.3g\n", t.name.c_str(),
                        t.style.curl.amplitude, used);
        }
      });
}
