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

long long wrap(long long v, long long n) { return n > 0 ? ((v % n) + n) % n : v; }

}  // namespace

double hash_unit(std::uint64_t seed, long long level, long long col, long long row) {
  std::uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ static_cast<std::uint64_t>(level));
  h = mix64(h ^ static_cast<std::uint64_t>(col));
  h = mix64(h ^ static_cast<std::uint64_t>(row));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;  // [-1, 1) from 53 bits
}

double FractalDetail::noise(int level, long long col, long long row) const {
  const long long abs_col = wrap((at_.origin_col << level) + col, at_.wrap_columns << level);
  return hash_unit(p_.seed, level, abs_col, (at_.origin_row << level) + row);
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
    const long long pw = cw << (level - 1), ph = ch << (level - 1);
    const double decay = std::pow(2.0, -level * p_.hurst);
    const double to_coarse = std::ldexp(1.0, -(level - 1));
    const PixelRect& cr = need[level];
    next.reset(cr);
    const auto nb = [&](long long c, long long r) { return current.at(std::clamp(c, 0LL, pw - 1), std::clamp(r, 0LL, ph - 1)); };
    const PixelRect pr = clamp_rect({floor_half(cr.c0), floor_half(cr.r0), floor_half(cr.c1 - 1) + 1, floor_half(cr.r1 - 1) + 1}, pw, ph);
    for (long long pr_r = pr.r0; pr_r < pr.r1; ++pr_r)
      for (long long pr_c = pr.c0; pr_c < pr.c1; ++pr_c) {
        // Rows -2..2 around the parent, each split in x; then the parent's column split in y.
        double row_mid[5], row_half[5];
        for (int dy = 0; dy < 5; ++dy) {
          double p[5];
          for (int dx = 0; dx < 5; ++dx) p[dx] = nb(pr_c + dx - 2, pr_r + dy - 2);
          row_mid[dy] = p[2];
          row_half[dy] = quartic_half(p);
        }
        const double y_of_mid = quartic_half(row_mid), y_of_half = quartic_half(row_half);
        double u[4];
        for (int k = 0; k < 4; ++k) u[k] = noise(level, 2 * pr_c + (k & 1), 2 * pr_r + (k >> 1));
        const double mean_u = 0.25 * (u[0] + u[1] + u[2] + u[3]);
        const double amp = relief_at(relief, (pr_c + 0.5) * to_coarse - 0.5, (pr_r + 0.5) * to_coarse - 0.5) * decay;
        for (int k = 0; k < 4; ++k) {
          const long long c = 2 * pr_c + (k & 1), r = 2 * pr_r + (k >> 1);
          if (c < cr.c0 || c >= cr.c1 || r < cr.r0 || r >= cr.r1) continue;
          const double sx = (k & 1) ? 1.0 : -1.0, sy = (k >> 1) ? 1.0 : -1.0;
          next.at(c, r) = row_mid[2] + sx * row_half[2] + sy * (y_of_mid + sx * y_of_half) + amp * (u[k] - mean_u);
        }
      }
    std::swap(current, next);
  }
  out = std::move(current);
}

double FractalDetail::relief_at(const RectGrid<double>& relief, double col, double row) const {
  const long long cw = at_.coarse_width, ch = at_.coarse_height;
  const double cc = std::clamp(col, 0.0, static_cast<double>(cw - 1)), rc = std::clamp(row, 0.0, static_cast<double>(ch - 1));
  const long long c0 = static_cast<long long>(std::floor(cc)), r0 = static_cast<long long>(std::floor(rc));
  const long long c1 = std::min(c0 + 1, cw - 1), r1 = std::min(r0 + 1, ch - 1);
  const double fx = cc - c0, fy = rc - r0;
  return (1 - fy) * ((1 - fx) * relief.at(c0, r0) + fx * relief.at(c1, r0)) +
         fy * ((1 - fx) * relief.at(c0, r1) + fx * relief.at(c1, r1));
}

}  // namespace fvss::pipeline
