#pragma once
// Evaluation of one cubic Bezier segment, shared by stroke.cpp (the public curve queries) and
// sweep.cpp (which knows the segment of every sample and skips the search). One definition,
// so both give bit-identical values.

#include "tuft/types.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>

namespace tuft::detail {

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                   -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                   0.7966664774136267,  0.9602898564975363};
constexpr double kGaussWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                     0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                     0.2223810344533745, 0.1012285362903763};

// Pieces per segment for quadrature: a cubic's speed is smooth, so 4 pieces of 8-point
// Gauss-Legendre reach ~1e-12 relative error on any stroke a user can draw.
constexpr int kQuadraturePieces = 4;

inline Vec3 bezierPoint(const std::array<Vec3, 4>& b, double u) {
  const double v = 1.0 - u;
  return v * v * v * b[0] + 3.0 * v * v * u * b[1] + 3.0 * v * u * u * b[2] + u * u * u * b[3];
}

// Derivative with respect to the local parameter u in [0, 1].
inline Vec3 bezierDerivative(const std::array<Vec3, 4>& b, double u) {
  const double v = 1.0 - u;
  return 3.0 * (v * v * (b[1] - b[0]) + 2.0 * v * u * (b[2] - b[1]) + u * u * (b[3] - b[2]));
}

inline double gaussLength(const std::array<Vec3, 4>& b, double u0, double u1) {
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u1 + u0);
  double sum = 0.0;
  for (int i = 0; i < 8; ++i)
    sum += kGaussWeights[i] * glm::length(bezierDerivative(b, mid + half * kGaussNodes[i]));
  return sum * half;
}

// Length of a segment between local parameters u0 <= u1.
inline double segmentLength(const std::array<Vec3, 4>& segment, double u0, double u1) {
  double total = 0.0;
  const double step = 1.0 / kQuadraturePieces;
  for (int k = 0; k < kQuadraturePieces; ++k) {
    const double a = std::max(u0, k * step), b = std::min(u1, (k + 1) * step);
    if (b > a) total += gaussLength(segment, a, b);
  }
  return total;
}

} // namespace tuft::detail
