#include "pipeline/ingest/fractal_detail.h"

#include <cmath>
#include <vector>

namespace fvss::pipeline {
namespace {

// splitmix64's finaliser (Steele, Lea, Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): a bijective 64-bit mix with full avalanche.
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Parents (and their neighbours two deep: the quartic stencil) of a rectangle of children.
PixelRect parents_needed(const PixelRect& r, long long parent_w, long long parent_h) {
  return clamp_rect({floor_half(r.c0) - 2, floor_half(r.r0) - 2, floor_half(r.c1 - 1) + 3, floor_half(r.r1 - 1) + 3},
                    parent_w, parent_h);
}

// The quartic average-interpolating correction of the right (or lower) child, from the five
// cells p[-2..2] around the parent (coefficients from integrating the interpolating quartic).
double quartic_half(const double* p) { return 11.0 / 64.0 * (p[3] - p[1]) - 3.0 / 128.0 * (p[4] - p[0]); }


struct Tap {
  long long lo, hi;
  double f;
};

// Bilinear taps, in coarse cells, of the centres of cells [i0, i1) of a level whose cells are
// `to_coarse` coarse cells wide (clamped to the n coarse cells).
std::vector<Tap> coarse_taps(long long i0, long long i1, double to_coarse, long long n) {
  std::vector<Tap> taps;
  taps.reserve(static_cast<std::size_t>(i1 - i0));
  for (long long i = i0; i < i1; ++i) {
    const double x = std::clamp((i + 0.5) * to_coarse - 0.5, 0.0, static_cast<double>(n - 1));
    const long long lo = static_cast<long long>(std::floor(x));
    taps.push_back({lo, std::min(lo + 1, n - 1), x - static_cast<double>(lo)});
  }
  return taps;
}

}  // namespace

std::uint64_t level_key(std::uint64_t seed, long long level) {
  return mix64(mix64(seed ^ 0x9e3779b97f4a7c15ULL) ^ static_cast<std::uint64_t>(level));
}

double hash_unit(std::uint64_t key, long long col, long long row) {
  const std::uint64_t h = mix64(key ^ (static_cast<std::uint64_t>(col) + (static_cast<std::uint64_t>(row) << 32)));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // [-1, 1) from 53 bits
}

PixelRect FractalDetail::coarse_needed(const PixelRect& fine) const {
  PixelRect r = fine;
  for (int level = p_.levels; level > 0; --level)
    r = parents_needed(r, at_.coarse_width << (level - 1), at_.coarse_height << (level - 1));
  // The relief of a coarse cell looks at its 3 x 3 neighbourhood.
  return clamp_rect({r.c0 - 1, r.r0 - 1, r.c1 + 1, r.r1 + 1}, at_.coarse_width, at_.coarse_height);
}

void FractalDetail::synthesize(const RectGrid<float>& coarse, const PixelRect& fine, RectGrid<double>& out) const {
  const int m = p_.levels;
  std::vector<PixelRect> need(m + 1);
  need[m] = fine;
  for (int level = m; level > 0; --level)
    need[level - 1] = parents_needed(need[level], at_.coarse_width << (level - 1), at_.coarse_height << (level - 1));

  const long long cw = at_.coarse_width, ch = at_.coarse_height;
  RectGrid<double> relief, current, next;
  relief.reset(need[0]);
  current.reset(need[0]);
  for (long long r = need[0].r0; r < need[0].r1; ++r)
    for (long long c = need[0].c0; c < need[0].c1; ++c) {
      double lo = coarse.at(c, r), hi = lo;
      for (long long dr = -1; dr <= 1; ++dr)
        for (long long dc = -1; dc <= 1; ++dc) {
          const double v = coarse.at(std::clamp(c + dc, 0LL, cw - 1), std::clamp(r + dr, 0LL, ch - 1));
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      relief.at(c, r) = p_.roughness * std::max(hi - lo, kMinReliefM);
      current.at(c, r) = coarse.at(c, r);
    }

  for (int level = 1; level <= m; ++level) {
    split_level(level, current, relief, need[level], next);
    std::swap(current, next);
  }
  out = std::move(current);
}

// One subdivision: the quartic split is separable, so each parent row is split in x once
// (mid value and half-difference per parent), then each parent column of those in y.
void FractalDetail::split_level(int level, const RectGrid<double>& parents, const RectGrid<double>& relief,
                                const PixelRect& cr, RectGrid<double>& out) const {
  const long long pw = at_.coarse_width << (level - 1), ph = at_.coarse_height << (level - 1);
  const double decay = std::pow(2.0, -level * p_.hurst);
  const double to_coarse = std::ldexp(1.0, -(level - 1));
  const std::uint64_t key = level_key(p_.seed, level);
  const long long wrap = at_.wrap_columns << level, col_origin = at_.origin_col << level, row_origin = at_.origin_row << level;
  const PixelRect pr = clamp_rect({floor_half(cr.c0), floor_half(cr.r0), floor_half(cr.c1 - 1) + 1, floor_half(cr.r1 - 1) + 1}, pw, ph);
  // x split of rows pr.r0 - 2 .. pr.r1 + 1 (clamped to the level), at the parents' columns.
  const PixelRect rows = clamp_rect({pr.c0, pr.r0 - 2, pr.c1, pr.r1 + 2}, pw, ph);
  RectGrid<double> mid, half;
  mid.reset(rows);
  half.reset(rows);
  for (long long r = rows.r0; r < rows.r1; ++r)
    for (long long c = rows.c0; c < rows.c1; ++c) {
      double p[5];
      for (int d = 0; d < 5; ++d) p[d] = parents.at(std::clamp(c + d - 2, 0LL, pw - 1), r);
      mid.at(c, r) = p[2];
      half.at(c, r) = quartic_half(p);
    }
  // The amplitude's bilinear taps between coarse cells, per parent column and per parent row.
  const std::vector<Tap> tap_x = coarse_taps(pr.c0, pr.c1, to_coarse, at_.coarse_width);
  const std::vector<Tap> tap_y = coarse_taps(pr.r0, pr.r1, to_coarse, at_.coarse_height);
  out.reset(cr);
  for (long long r = pr.r0; r < pr.r1; ++r)
    for (long long c = pr.c0; c < pr.c1; ++c) {
      double m5[5], h5[5];
      for (int d = 0; d < 5; ++d) {
        const long long rr = std::clamp(r + d - 2, 0LL, ph - 1);
        m5[d] = mid.at(c, rr);
        h5[d] = half.at(c, rr);
      }
      const double y_of_mid = quartic_half(m5), y_of_half = quartic_half(h5);
      double u[4];
      for (int k = 0; k < 4; ++k) {
        long long abs_col = col_origin + 2 * c + (k & 1);
        if (wrap > 0) abs_col += abs_col < 0 ? wrap : abs_col >= wrap ? -wrap : 0;
        u[k] = hash_unit(key, abs_col, row_origin + 2 * r + (k >> 1));
      }
      const double mean_u = 0.25 * (u[0] + u[1] + u[2] + u[3]);
      const Tap& tx = tap_x[c - pr.c0];
      const Tap& ty = tap_y[r - pr.r0];
      const double amp = ((1 - ty.f) * ((1 - tx.f) * relief.at(tx.lo, ty.lo) + tx.f * relief.at(tx.hi, ty.lo)) +
                          ty.f * ((1 - tx.f) * relief.at(tx.lo, ty.hi) + tx.f * relief.at(tx.hi, ty.hi))) *
                         decay;
      for (int k = 0; k < 4; ++k) {
        const long long cc = 2 * c + (k & 1), rc = 2 * r + (k >> 1);
        if (cc < cr.c0 || cc >= cr.c1 || rc < cr.r0 || rc >= cr.r1) continue;
        const double sx = (k & 1) ? 1.0 : -1.0, sy = (k >> 1) ? 1.0 : -1.0;
        out.at(cc, rc) = mid.at(c, r) + sx * half.at(c, r) + sy * (y_of_mid + sx * y_of_half) + amp * (u[k] - mean_u);
      }
    }
}

}  // namespace fvss::pipeline
