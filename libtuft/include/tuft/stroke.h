#pragma once
//! \file stroke.h
//! The stroke of a tuft (paper section 3.1, docs/method.md): the buried root P_0 followed by the
//! user's control points S_1..S_n, joined by C1 cubic Bezier segments whose tangents come from
//! centripetal Catmull-Rom.
//!
//! The curve is parametrised by its centripetal knots: t_0 = 0, t_{i+1} = t_i + |P_{i+1}-P_i|^1/2.
//! Segment i spans [t_i, t_{i+1}] and passes exactly through P_i and P_{i+1}; the derivative
//! with respect to t is continuous at every joint (C1).

#include "tuft/types.h"

#include <vector>

namespace tuft {

//! A composite cubic Bezier curve through a list of points.
struct Stroke {
  std::vector<Vec3> points;                  //!< the interpolated points, P_0 first
  std::vector<double> knots;                 //!< centripetal parameter of each point
  std::vector<std::array<Vec3, 4>> segments; //!< Bezier control polygons, one per segment
  double parameterBegin() const { return knots.front(); }
  double parameterEnd() const { return knots.back(); }
};

//! P_0 = S_1 + f (H - S_1)/|H - S_1|: the root moved a distance f towards H, so that the tuft
//! starts inside the head. Throws InvalidInput when S_1 coincides with H.
Vec3 buriedRoot(const Vec3& root, const Vec3& headCenter, double f);

//! The C1 composite Bezier curve through `points` (at least 2, consecutive points distinct,
//! else InvalidInput). Tangents: centripetal Catmull-Rom inside, one-sided at both ends.
Stroke makeCurve(const std::vector<Vec3>& points);

//! The stroke of a tuft: makeCurve({P_0, S_1, ..., S_n}) with P_0 = buriedRoot(S_1, H, f).
Stroke makeStroke(const std::vector<Vec3>& controlPoints, const Vec3& headCenter, double f);

//! Index of the segment that contains parameter t (clamped into the curve's range).
std::size_t segmentAt(const Stroke& stroke, double t);

//! Position at parameter t in [parameterBegin(), parameterEnd()].
Vec3 strokePoint(const Stroke& stroke, double t);

//! Derivative d(position)/dt at parameter t (continuous across joints).
Vec3 strokeDerivative(const Stroke& stroke, double t);

//! Unit tangent at parameter t.
Vec3 strokeTangent(const Stroke& stroke, double t);

//! Arc length between parameters t0 <= t1 (Gauss-Legendre quadrature, relative error < 1e-10
//! for strokes of a few segments).
double strokeLength(const Stroke& stroke, double t0, double t1);

//! Arc length of the whole stroke.
double strokeLength(const Stroke& stroke);

//! The parameter at which the arc length from the start equals `length` (clamped).
double parameterAtLength(const Stroke& stroke, double length);

} // namespace tuft
