// The plane through a mesh triangle, evaluated at finest-grid samples. The simplifier and the
// error measurement use this one definition, so "within budget" means the same to both down to
// the last bit (a sample the measurement flags is one the simplifier also sees as over).
//
// Mesh vertices lie on a lattice `unit` times finer than the finest samples (a power of two,
// QuadtreePlan::vertex_units: 1 when the posts are the source's samples, finer when source
// samples between the posts become vertices). The simplifier works in lattice units; the
// measurements over finest samples use plane_in_samples, the same plane scaled by powers of two,
// which are exact: its value at sample (u, v) is bit for bit the lattice plane's at
// (u * unit, v * unit).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>

#include "pipeline/mesh/delaunay_tin.h"

namespace fvss::pipeline::mesh {

struct Plane {
  double u0 = 0, v0 = 0, z0 = 0;
  double dz_du = 0, dz_dv = 0;

  // Evaluated by rows (the inner loops of scan and measurement): at(u, v) is exactly
  // row_base(v) + dz_du * u, wherever it is computed.
  double row_base(std::int64_t v) const { return z0 - dz_du * u0 + dz_dv * (static_cast<double>(v) - v0); }
  double at_row(double base, std::int64_t u) const { return base + dz_du * static_cast<double>(u); }
  double at(std::int64_t u, std::int64_t v) const { return at_row(row_base(v), u); }
  // At a point off the lattice: (u + du, v + dv), |du|, |dv| < 2 (a source sample's own
  // position next to the lattice point it is inserted at).
  double at_offset(std::int64_t u, std::int64_t v, double du, double dv) const { return at(u, v) + dz_du * du + dz_dv * dv; }
};

// Precondition: a, b, c counter-clockwise with positive area.
inline Plane plane_through(const TinPoint& a, const TinPoint& b, const TinPoint& c) {
  const double area = static_cast<double>(orient(a, b, c));
  const double bu = b.u - a.u, bv = b.v - a.v, cu = c.u - a.u, cv = c.v - a.v;
  const double bz = b.z - a.z, cz = c.z - a.z;
  return {static_cast<double>(a.u), static_cast<double>(a.v), a.z, (bz * cv - cz * bv) / area,
          (cz * bu - bz * cu) / area};
}

// The plane of a triangle given in lattice units, in finest-sample units (see the top).
inline Plane plane_in_samples(const TinPoint& a, const TinPoint& b, const TinPoint& c, std::int32_t unit) {
  Plane p = plane_through(a, b, c);
  const double k = static_cast<double>(unit);
  p.u0 /= k;
  p.v0 /= k;
  p.dz_du *= k;
  p.dz_dv *= k;
  return p;
}

// One edge's half-plane as a bound on u that is exact on every row: u <= floor(n / d) on an edge
// going north (an upper bound for a counter-clockwise triangle), u >= ceil(n / d) going south.
// n steps by a constant per row, so the bound is kept as quotient and remainder and needs no
// division or rounding per row.
class EdgeBound {
 public:
  EdgeBound(const TinPoint& s, const TinPoint& e, std::int64_t v, std::int64_t v_step) {
    const std::int64_t dx = e.u - s.u, dy = e.v - s.v;
    if (dy == 0) return;  // horizontal: no bound on u (for_each_row tests its rows instead)
    upper_ = dy > 0;
    d_ = upper_ ? dy : -dy;
    const std::int64_t n = upper_ ? std::int64_t{s.u} * dy + dx * (v - s.v) : std::int64_t{s.u} * d_ - dx * (v - s.v);
    split(n, q_, r_);
    split((upper_ ? dx : -dx) * v_step, dq_, dr_);
  }
  bool upper() const { return upper_; }
  std::int64_t bound() const { return upper_ || r_ == 0 ? q_ : q_ + 1; }
  void step() {
    q_ += dq_;
    r_ += dr_;
    if (r_ >= d_) {
      r_ -= d_;
      ++q_;
    }
  }

 private:
  // n = q d + r with 0 <= r < d. The quotient comes from a double division (a 64-bit integer
  // division costs several times as long, and a scan makes six): tile coordinates stay below
  // 2^26 (kMaxPlanLevel), so |n| < 2^53 is exact as a double, the double quotient is within one
  // of floor(n / d), and the remainder puts it right exactly.
  void split(std::int64_t n, std::int64_t& q, std::int64_t& r) const {
    q = static_cast<std::int64_t>(std::floor(static_cast<double>(n) / static_cast<double>(d_)));
    r = n - q * d_;
    if (r < 0) {
      r += d_;
      --q;
    } else if (r >= d_) {
      r -= d_;
      ++q;
    }
  }
  bool upper_ = false;
  std::int64_t d_ = 1, q_ = 0, r_ = 0, dq_ = 0, dr_ = 0;
};

// Integer rows and exact column spans of the closed triangle (a, b, c), counter-clockwise with
// positive area: calls row(v, u_lo, u_hi) for every row v in [v_lo, v_hi] that is a multiple
// of v_step and that the triangle meets. Exact integer edge functions, so a sample on an edge
// belongs to both triangles and no sample falls between two.
template <class RowFn>
void for_each_row(const TinPoint& a, const TinPoint& b, const TinPoint& c, std::int64_t v_lo, std::int64_t v_hi,
                  RowFn&& row, std::int64_t v_step = 1) {
  const std::int64_t vmin = std::max<std::int64_t>(std::min({a.v, b.v, c.v}), v_lo);
  const std::int64_t vmax = std::min<std::int64_t>(std::max({a.v, b.v, c.v}), v_hi);
  const std::int64_t v_first = (vmin + v_step - 1) / v_step * v_step;  // v >= 0
  if (v_first > vmax) return;
  const std::int64_t umin = std::min({a.u, b.u, c.u}), umax = std::max({a.u, b.u, c.u});
  const TinPoint* p[3] = {&a, &b, &c};
  EdgeBound edges[3] = {{a, b, v_first, v_step}, {b, c, v_first, v_step}, {c, a, v_first, v_step}};
  bool sloped[3];
  for (int k = 0; k < 3; ++k) sloped[k] = p[k]->v != p[(k + 1) % 3]->v;
  for (std::int64_t v = v_first; v <= vmax; v += v_step) {
    std::int64_t lo = umin, hi = umax;
    bool empty = false;
    for (int k = 0; k < 3; ++k) {
      if (!sloped[k]) {  // a horizontal edge bounds rows only: inside is dx (v - v_edge) >= 0
        empty |= std::int64_t{p[(k + 1) % 3]->u - p[k]->u} * (v - p[k]->v) < 0;
        continue;
      }
      const std::int64_t u = edges[k].bound();
      if (edges[k].upper()) hi = std::min(hi, u);
      else lo = std::max(lo, u);
      edges[k].step();
    }
    if (!empty && lo <= hi) row(v, lo, hi);
  }
}

// for_each_row over finest samples of a triangle given in lattice units: rows v_lo..v_hi and
// the column spans are in samples (sample (u, v) is lattice point (u * unit, v * unit)).
template <class RowFn>
void for_each_sample_row(const TinPoint& a, const TinPoint& b, const TinPoint& c, std::int64_t v_lo, std::int64_t v_hi,
                         std::int32_t unit, RowFn&& row) {
  if (unit == 1) return for_each_row(a, b, c, v_lo, v_hi, row);
  const int shift = std::countr_zero(static_cast<std::uint32_t>(unit));
  for_each_row(a, b, c, v_lo << shift, v_hi << shift, [&](std::int64_t v, std::int64_t lo, std::int64_t hi) {
    const std::int64_t s_lo = (lo + unit - 1) >> shift, s_hi = hi >> shift;  // lo, hi >= 0
    if (s_lo <= s_hi) row(v >> shift, s_lo, s_hi);
  }, unit);
}

}  // namespace fvss::pipeline::mesh
