// The inner loops over one row of samples: the sample farthest from a mesh plane (the
// simplifier's scan, the build's verification, check's measurement) and a row's extremes above
// and below a line (the coarse cells' deviation from their posts).
//
// Vectors (SSE2, part of every x86-64) do the very IEEE operations of the scalar code in the
// same order, and ties go to the first sample, so the result is bit for bit what the scalar
// loop gives: errors here are the errors Plane::at_row defines, whichever path ran.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fvss::pipeline::mesh {

struct RowFarthest {
  double error = 0;
  std::int64_t index = -1;  // -1: no sample beyond the floor
};

namespace detail {

#if defined(__SSE2__)
inline __m128d load_two_floats(const float* z) {
  return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(z))));
}

inline double larger_lane(__m128d v) {
  return std::max(_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)));
}
#endif

}  // namespace detail

// Over k in [0, count), e_k = |z[k] - (base + dz_du * ((i0 + k) * stride))|: the largest e_k,
// or `floor` when none exceeds it.
inline double row_max_error(const float* z, std::int64_t count, std::int64_t i0, std::int64_t stride, double base,
                            double dz_du, double floor) {
  double largest = floor;
  std::int64_t k = 0;
#if defined(__SSE2__)
  if (count >= 4) {
    const __m128d sign = _mm_set1_pd(-0.0), b = _mm_set1_pd(base), g = _mm_set1_pd(dz_du);
    // Two independent chains of two lanes (u stays an exact integer in either), so the
    // latency of max and add is paid once per four samples; max is exact in any order.
    const __m128d du = _mm_set1_pd(static_cast<double>(4 * stride));
    __m128d u0 = _mm_set_pd(static_cast<double>((i0 + 1) * stride), static_cast<double>(i0 * stride));
    __m128d u1 = _mm_set_pd(static_cast<double>((i0 + 3) * stride), static_cast<double>((i0 + 2) * stride));
    __m128d m0 = _mm_set1_pd(floor), m1 = m0;
    for (; k + 3 < count; k += 4) {
      const __m128d e0 = _mm_andnot_pd(sign, _mm_sub_pd(detail::load_two_floats(z + k), _mm_add_pd(b, _mm_mul_pd(g, u0))));
      const __m128d e1 =
          _mm_andnot_pd(sign, _mm_sub_pd(detail::load_two_floats(z + k + 2), _mm_add_pd(b, _mm_mul_pd(g, u1))));
      m0 = _mm_max_pd(m0, e0);
      m1 = _mm_max_pd(m1, e1);
      u0 = _mm_add_pd(u0, du);
      u1 = _mm_add_pd(u1, du);
    }
    largest = detail::larger_lane(_mm_max_pd(m0, m1));
  }
#endif
  // At most three samples are left (a short row, or the vectors' tail): their errors are
  // independent, and the largest of them is taken at the end rather than one after another.
  const auto error = [&](std::int64_t j) {
    return std::abs(static_cast<double>(z[j]) - (base + dz_du * static_cast<double>((i0 + j) * stride)));
  };
  switch (count - k) {
    case 3: return std::max(largest, std::max(std::max(error(k), error(k + 1)), error(k + 2)));
    case 2: return std::max(largest, std::max(error(k), error(k + 1)));
    case 1: return std::max(largest, error(k));
    default: return largest;
  }
}

// The first k whose e_k (as above) is `error`. Precondition: one is.
inline std::int64_t first_with_error(const float* z, std::int64_t i0, std::int64_t stride, double base, double dz_du,
                                     double error) {
  std::int64_t k = 0;
  while (std::abs(static_cast<double>(z[k]) - (base + dz_du * static_cast<double>((i0 + k) * stride))) != error) ++k;
  return k;
}

// The first k of the largest e_k if that exceeds `floor` (index -1 and error = floor otherwise).
inline RowFarthest farthest_in_row(const float* z, std::int64_t count, std::int64_t i0, std::int64_t stride,
                                   double base, double dz_du, double floor) {
  const double largest = row_max_error(z, count, i0, stride, base, dz_du, floor);
  if (!(largest > floor)) return {floor, -1};
  return {largest, first_with_error(z, i0, stride, base, dz_du, largest)};
}

struct RowExtremes {
  double above = 0, below = 0;                // the largest of z - line and of line - z, or the floors
  std::int64_t above_at = -1, below_at = -1;  // first index of each, -1 when not beyond its floor
};

// Over k in [0, count), d_k = z[k] - (z0 + dz * ((k0 + k) * inv_n)): the largest d_k beyond
// `above_floor` and the largest -d_k beyond `below_floor`.
inline RowExtremes extremes_in_row(const float* z, std::int64_t count, std::int64_t k0, double inv_n, double z0,
                                   double dz, double above_floor, double below_floor) {
  auto d_at = [&](std::int64_t k) {
    return static_cast<double>(z[k]) - (z0 + dz * (static_cast<double>(k0 + k) * inv_n));
  };
  double above = above_floor, below = below_floor;
  std::int64_t k = 0;
#if defined(__SSE2__)
  if (count >= 4) {
    const __m128d base = _mm_set1_pd(z0), g = _mm_set1_pd(dz), inv = _mm_set1_pd(inv_n), four = _mm_set1_pd(4.0);
    // Two independent chains, as in row_max_error.
    __m128d k_a = _mm_set_pd(static_cast<double>(k0 + 1), static_cast<double>(k0));
    __m128d k_b = _mm_set_pd(static_cast<double>(k0 + 3), static_cast<double>(k0 + 2));
    __m128d hi_a = _mm_set1_pd(above), lo_a = _mm_set1_pd(-below), hi_b = hi_a, lo_b = lo_a;
    for (; k + 3 < count; k += 4) {
      const __m128d d_a = _mm_sub_pd(detail::load_two_floats(z + k), _mm_add_pd(base, _mm_mul_pd(g, _mm_mul_pd(k_a, inv))));
      const __m128d d_b =
          _mm_sub_pd(detail::load_two_floats(z + k + 2), _mm_add_pd(base, _mm_mul_pd(g, _mm_mul_pd(k_b, inv))));
      hi_a = _mm_max_pd(hi_a, d_a);
      lo_a = _mm_min_pd(lo_a, d_a);
      hi_b = _mm_max_pd(hi_b, d_b);
      lo_b = _mm_min_pd(lo_b, d_b);
      k_a = _mm_add_pd(k_a, four);
      k_b = _mm_add_pd(k_b, four);
    }
    const __m128d hi = _mm_max_pd(hi_a, hi_b), lo = _mm_min_pd(lo_a, lo_b);
    above = detail::larger_lane(hi);
    below = -std::min(_mm_cvtsd_f64(lo), _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo)));
  }
#endif
  for (; k < count; ++k) {
    const double d = d_at(k);
    above = std::max(above, d);
    below = std::max(below, -d);
  }
  RowExtremes r{above_floor, below_floor, -1, -1};
  if (above > above_floor) {
    for (k = 0; d_at(k) != above; ++k) {
    }
    r.above = above;
    r.above_at = k;
  }
  if (below > below_floor) {
    for (k = 0; -d_at(k) != below; ++k) {
    }
    r.below = below;
    r.below_at = k;
  }
  return r;
}

}  // namespace fvss::pipeline::mesh
