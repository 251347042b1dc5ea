#pragma once
// Evaluation of one cubic Bezier segment, shared by stroke.cpp (the public curve queries) and
// sweep_sampler.cpp (which knows the segment of every sample and skips the search). One definition,
// so both give bit-identical values.

#include "tuft/types.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The squared speed |bezierDerivative(b, u)|^2 as the quartic c[0] + c[1] u + ... + c[4] u^4.
// The derivative is A + B u + C u^2 with A = 3 (b1 - b0), B = 6 (b2 - 2 b1 + b0) and
// C = 3 (b3 - 3 b2 + 3 b1 - b0), so |.|^2 = A.A + 2 A.B u + (B.B + 2 A.C) u^2 + 2 B.C u^3 +
// C.C u^4: one polynomial per segment instead of three per node.
inline std::array<double, 5> squaredSpeed(const std::array<Vec3, 4>& b) {
  const Vec3 d10 = b[1] - b[0], d21 = b[2] - b[1], d32 = b[3] - b[2];
  const Vec3 A = 3.0 * d10, B = 6.0 * (d21 - d10), C = 3.0 * ((d32 - d21) - (d21 - d10));
  return {glm::dot(A, A), 2.0 * glm::dot(A, B), glm::dot(B, B) + 2.0 * glm::dot(A, C),
          2.0 * glm::dot(B, C), glm::dot(C, C)};
}

// Arc length between u0 and u1 by 8-point Gauss-Legendre on the squared-speed quartic q.
inline double gaussLength(const std::array<double, 5>& q, double u0, double u1) {
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u1 + u0);
#if defined(__SSE2__)
  // Two nodes at a time; each lane performs the scalar code's operations in its order, so the
  // sum is the same to the bit.
  const __m128d halfs = _mm_set1_pd(half), mids = _mm_set1_pd(mid);
  const __m128d q0 = _mm_set1_pd(q[0]), q1 = _mm_set1_pd(q[1]), q2 = _mm_set1_pd(q[2]),
                q3 = _mm_set1_pd(q[3]), q4 = _mm_set1_pd(q[4]);
  // The weighted speeds are summed in pairs, (w0 + w4) + (w2 + w6) + ..., so that the
  // additions do not wait on each other one by one; the scalar code below uses the same order.
  __m128d sum[2];
  for (int i = 0; i < 8; i += 2) {
    const __m128d u = _mm_add_pd(mids, _mm_mul_pd(halfs, _mm_loadu_pd(kGaussNodes + i)));
    // Estrin's scheme, (q0 + q1 u) + u^2 ((q2 + q3 u) + q4 u^2): half the dependent steps of
    // Horner's, and the sampler waits on each length before it decides the next split.
    const __m128d u2 = _mm_mul_pd(u, u);
    const __m128d low = _mm_add_pd(q0, _mm_mul_pd(q1, u));
    const __m128d high = _mm_add_pd(_mm_add_pd(q2, _mm_mul_pd(q3, u)), _mm_mul_pd(q4, u2));
    const __m128d p = _mm_add_pd(low, _mm_mul_pd(u2, high));
    const __m128d speed = _mm_sqrt_pd(_mm_max_pd(p, _mm_setzero_pd()));
    const __m128d weighted = _mm_mul_pd(_mm_loadu_pd(kGaussWeights + i), speed);
    if (i < 4)
      sum[i / 2] = weighted;
    else
      sum[(i - 4) / 2] = _mm_add_pd(sum[(i - 4) / 2], weighted);
  }
  const __m128d pairs = _mm_add_pd(sum[0], sum[1]);
  return (_mm_cvtsd_f64(pairs) + _mm_cvtsd_f64(_mm_unpackhi_pd(pairs, pairs))) * half;
#else
  double weighted[8];
  for (int i = 0; i < 8; ++i) {
    const double u = mid + half * kGaussNodes[i];
    const double u2 = u * u;
    const double p = (q[0] + q[1] * u) + u2 * ((q[2] + q[3] * u) + q[4] * u2);
    weighted[i] = kGaussWeights[i] * std::sqrt(p > 0.0 ? p : 0.0); // as _mm_max_pd
  }
  const double even = (weighted[0] + weighted[4]) + (weighted[2] + weighted[6]);
  const double odd = (weighted[1] + weighted[5]) + (weighted[3] + weighted[7]);
  return (even + odd) * half;
#endif
}

// Length of a segment between local parameters u0 <= u1.
inline double segmentLength(const std::array<double, 5>& squaredSpeed, double u0, double u1) {
  double total = 0.0;
  const double step = 1.0 / kQuadraturePieces;
  // From the piece that holds u0 (the pieces before it add nothing) to the one that holds u1.
  const int first = u0 > 0.0 ? std::min(int(u0 * kQuadraturePieces), kQuadraturePieces - 1) : 0;
  for (int k = first; k < kQuadraturePieces && k * step < u1; ++k) {
    const double a = std::max(u0, k * step), b = std::min(u1, (k + 1) * step);
    if (b > a) total += gaussLength(squaredSpeed, a, b);
  }
  return total;
}

inline double segmentLength(const std::array<Vec3, 4>& segment, double u0, double u1) {
  return segmentLength(squaredSpeed(segment), u0, u1);
}

} // namespace tuft::detail
