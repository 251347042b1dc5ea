#pragma once
//! \file curl.h
//! The curl of a tuft (docs/styles.md): a wave or a spiral of the centre line around the
//! stroke, applied before the sweep, in the rotation-minimising frame of the stroke (the one
//! whose normal at the root points away from H). A wave swings the centre line from side to
//! side across the scalp (along the binormal); a spiral winds it around the stroke, starting
//! on the side away from the head.
//!
//! Along the tuft, u in [0, 1] is the fraction of arc length from where the curl starts to the
//! tip; the curl starts at the fraction `start` of the way from the root S_1 to the tip, so
//! the buried part and the root are never moved and a tip curl is a start near 1.

#include "tuft/types.h"

#include <optional>
#include <string>

namespace tuft {

//! What the centre line does.
enum class CurlKind {
  None,  //!< follows the stroke (the paper's tuft)
  Wave,  //!< A e(u) sin(phi) along the binormal
  Spiral //!< A e(u) (cos(phi) along the normal + sin(phi) along the binormal)
};

//! Largest |turns| a project may ask for: beyond it, a tuft of a few centimetres would need
//! thousands of samples, and no hair curls that tightly.
constexpr double kMaxCurlTurns = 20.0;
//! Largest amplitude, in units of the tuft's maximum diameter D.
constexpr double kMaxCurlAmplitude = 10.0;
//! The curl bends the centre line at most this much relative to the tube: curvature times the
//! ring's reach from the centre line stays at or below it (1 would fold the inner side of the
//! bend onto itself; the margin covers the stroke's own bending, the ramp and the polygonal
//! rings). The sweep checks the curled centre line sample by sample as well (docs/styles.md).
constexpr double kCurlBendLimit = 0.5;

//! A curl: off by default.
struct Curl {
  CurlKind kind = CurlKind::None; //!< none, wave or spiral
  double amplitude = 0.0; //!< distance of the centre line from the stroke, in units of D (0..10)
  double turns = 0.0;     //!< waves or turns from the start to the tip; the sign is the direction
  double start = 0.0;     //!< where it starts: 0 at the root S_1, towards 1 at the tip; [0, 1)
  bool operator==(const Curl& o) const {
    return kind == o.kind && amplitude == o.amplitude && turns == o.turns && start == o.start;
  }
  bool operator!=(const Curl& o) const { return !(*this == o); }
  //! Whether it moves the centre line at all (a kind, an amplitude and some turns).
  bool active() const { return kind != CurlKind::None && amplitude > 0.0 && turns != 0.0; }
};

//! The name of a kind in project files: "none", "wave", "spiral".
const char* curlName(CurlKind kind);

//! The kind with that name (as curlName writes it), or nullopt.
std::optional<CurlKind> curlFromName(const std::string& name);

//! The ramp of the envelope, as a fraction of the curled part: a quarter turn (the whole curl
//! when it has less), or longer where the amplitude A (world units) is large for the tube: the
//! envelope's own bend, 6 A / (ramp length)^2 at its start, is kept at or below
//! kCurlBendLimit / ringReach. At most 1.
double curlRamp(const Curl& curl, double amplitude, double curledLength, double ringReach);

//! The envelope e(u) in [0, 1]: a smoothstep from 0 at u = 0 to 1 at u = ramp, then 1, so that
//! the curled centre line leaves the stroke with the stroke's own tangent.
double curlEnvelope(double u, double ramp);

//! The phase phi(u) = 2 pi turns E(u) / E(1), E(u) the integral of the envelope from 0 to u: it
//! advances with the envelope, so a curl winds up as it widens (a spiral that turned at full
//! rate while still narrow would be a tight coil the tube cannot follow), and reaches 2 pi
//! turns at the tip.
double curlPhase(const Curl& curl, double u, double ramp);

//! The offset of the centre line from the stroke at u, for amplitude A in world units and the
//! envelope's ramp: x along the frame normal, y along the binormal. (0, 0) for u <= 0 or an
//! inactive curl.
Vec2 curlOffset(const Curl& curl, double u, double amplitude, double ramp);

//! d(curlOffset)/du at u: what the sweep needs for the tangent of the curled centre line.
Vec2 curlOffsetDerivative(const Curl& curl, double u, double amplitude, double ramp);

//! The amplitude (world units) to curl with when `amplitude` is asked for: `amplitude` itself
//! when the curl's own curvature times `ringReach` (how far the tuft's surface reaches from its
//! centre line, at the widest ring of the curled part) stays at or below kCurlBendLimit, else
//! the largest smaller amplitude that does, for a curl spread over `curledLength` of stroke.
//! With the angular rate w = 2 pi |turns| / curledLength, a wave bends most at its crests, by
//! A w^2; a spiral (a helix of radius A) by A w^2 / (1 + A^2 w^2), at most w / 2 for any A. So a
//! slow spiral keeps any amplitude; a fast one bends too much for A between two roots: below
//! them it is a narrow coil, above them a wide, loose one (a drill curl), kept when its turns
//! lie at least kSpiralSpacing reaches apart (closer, the tube would pass through its own
//! neighbouring turn); anything else is brought down to the smaller root.
double safeCurlAmplitude(const Curl& curl, double amplitude, double curledLength, double ringReach);

//! The largest amplitude (world units) of a narrow curl whose own curvature times `ringReach`
//! stays at or below kCurlBendLimit: c / w^2 for a wave (c = kCurlBendLimit / ringReach), the
//! smaller root above for a fast spiral, infinity for a slow one.
double narrowCurlLimit(const Curl& curl, double curledLength, double ringReach);

//! A wide spiral's turns must lie at least this many ring reaches apart along the stroke (two
//! reaches and the tube touches its neighbouring turn; the rest is a margin).
constexpr double kSpiralSpacing = 2.2;

} // namespace tuft
