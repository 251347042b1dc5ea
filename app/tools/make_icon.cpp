//! \file make_icon.cpp
//! tuft-make-icon OUT.svg: makes the modeler's icon (packaging/icons, docs/install.md): a head
//! seen from the front under a fringe of seven tufts, each drawn the way the core shapes a
//! tuft (paper section 3.1 and 3.2): its stroke the C1 Bezier curve through its control points
//! (makeCurve), its width the smooth diameter profile (profileDiameter) along the arc length,
//! 0 at the root, the maximum at p' and 0 at the tip. The PNG sizes are rendered from the SVG
//! (packaging/icons/make-icons.sh). Deterministic: the committed SVG is checked against a
//! fresh run (tests/install).

#include "tuft/profile.h"
#include "tuft/stroke.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace {

using tuft::Vec3;

struct IconTuft {
  std::vector<Vec3> points; //!< control points in icon pixels (x right, y down, z = 0)
  double diameter;          //!< D, pixels
  int peak;                 //!< p (1..100)
};

std::string number(double v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << (std::abs(v) < 0.05 ? 0.0 : v);
  return out.str();
}

//! The outline of a tuft: its centre line offset by half the profile's diameter on both
//! sides, as a closed SVG path.
std::string tuftPath(const IconTuft& t) {
  const tuft::Stroke stroke = tuft::makeCurve(t.points);
  const double length = tuft::strokeLength(stroke);
  const double peak = tuft::peakFraction(t.peak);
  constexpr int kSamples = 40;
  std::vector<Vec3> left, right;
  for (int i = 0; i <= kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    const double u = tuft::parameterAtLength(stroke, s * length);
    const Vec3 p = tuft::strokePoint(stroke, u);
    const Vec3 d = tuft::strokeTangent(stroke, u);
    const Vec3 n(-d.y, d.x, 0.0);
    const double r = 0.5 * tuft::profileDiameter(tuft::ProfileShape::Smooth, s, t.diameter, peak);
    left.push_back(p + r * n);
    right.push_back(p - r * n);
  }
  std::string path = "M" + number(left.front().x) + "," + number(left.front().y);
  for (std::size_t i = 1; i < left.size(); ++i)
    path += " L" + number(left[i].x) + "," + number(left[i].y);
  for (std::size_t i = right.size(); i-- > 0;)
    path += " L" + number(right[i].x) + "," + number(right[i].y);
  return path + " Z";
}

std::string icon() {
  // Roots along the hairline of a head centred at (128, 132), tips falling over the forehead
  // and the sides; the outer ones sweep outwards like the sample bob's.
  const std::vector<IconTuft> tufts = {
      {{{128, 40, 0}, {70, 70, 0}, {46, 140, 0}, {50, 210, 0}}, 46, 45},
      {{{128, 40, 0}, {186, 70, 0}, {210, 140, 0}, {206, 210, 0}}, 46, 45},
      {{{128, 42, 0}, {92, 74, 0}, {76, 126, 0}, {84, 170, 0}}, 44, 40},
      {{{128, 42, 0}, {164, 74, 0}, {180, 126, 0}, {172, 170, 0}}, 44, 40},
      {{{128, 44, 0}, {104, 86, 0}, {98, 124, 0}, {110, 148, 0}}, 40, 35},
      {{{128, 44, 0}, {152, 86, 0}, {158, 124, 0}, {146, 148, 0}}, 40, 35},
      {{{128, 46, 0}, {124, 90, 0}, {128, 128, 0}, {136, 140, 0}}, 34, 35},
  };
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Made by tuft-make-icon (app/tools/make_icon.cpp): do not edit. -->\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"256\" height=\"256\" "
         "viewBox=\"0 0 256 256\">\n"
      << "  <rect x=\"8\" y=\"8\" width=\"240\" height=\"240\" rx=\"44\" fill=\"#f3e6f7\"/>\n"
      << "  <ellipse cx=\"128\" cy=\"136\" rx=\"68\" ry=\"84\" fill=\"#f6d7c3\" "
         "stroke=\"#2b2440\" stroke-width=\"4\"/>\n";
  for (const IconTuft& t : tufts)
    svg << "  <path d=\"" << tuftPath(t)
        << "\" fill=\"#4b3f8f\" stroke=\"#2b2440\" stroke-width=\"4\" "
           "stroke-linejoin=\"round\"/>\n";
  svg << "</svg>\n";
  return svg.str();
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tuft-make-icon OUT.svg\n");
    return 2;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << icon();
  out.close();
  if (!out) {
    std::fprintf(stderr, "tuft-make-icon: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
