#pragma once
// Evaluation of one cubic Bezier segment, shared by stroke.cpp (the public curve queries) and
// sweep.cpp (which knows the segment of every sample and skips the search). One definition,
// so both give bit-identical values.

#include "tuft/types.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>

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

inline double gaussLength(const std::array<Vec3, 4>& b, double u0, double u1) {
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u1 + u0);
#if defined(__SSE2__)
  // The speeds |bezierDerivative| at the eight nodes, two at a time (the arc length is most
  // of the sampler's work). Each lane performs the scalar code's operations in its order, so
  // the sum is the same to the bit.
  const Vec3 d10 = b[1] - b[0], d21 = b[2] - b[1], d32 = b[3] - b[2];
  const __m128d halfs = _mm_set1_pd(half), mids = _mm_set1_pd(mid);
  const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0), three = _mm_set1_pd(3.0);
  alignas(16) double speed[8];
  for (int i = 0; i < 8; i += 2) {
    const __m128d u = _mm_add_pd(mids, _mm_mul_pd(halfs, _mm_loadu_pd(kGaussNodes + i)));
    const __m128d v = _mm_sub_pd(one, u);
    const __m128d p = _mm_mul_pd(v, v), q = _mm_mul_pd(_mm_mul_pd(two, v), u), r = _mm_mul_pd(u, u);
    const auto component = [&](double a, double c, double e) {
      return _mm_mul_pd(three, _mm_add_pd(_mm_add_pd(_mm_mul_pd(p, _mm_set1_pd(a)),
                                                     _mm_mul_pd(q, _mm_set1_pd(c))),
                                          _mm_mul_pd(r, _mm_set1_pd(e))));
    };
    const __m128d x = component(d10.x, d21.x, d32.x), y = component(d10.y, d21.y, d32.y),
                  z = component(d10.z, d21.z, d32.z);
    _mm_store_pd(speed + i, _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)),
                                                   _mm_mul_pd(z, z))));
  }
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) sum += kGaussWeights[i] * speed[i];
  return sum * half;
#else
  double sum = 0.0;
  for (int i = 0; i < 8; ++i)
    sum += kGaussWeights[i] * glm::length(bezierDerivative(b, mid + half * kGaussNodes[i]));
  return sum * half;
#endif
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
