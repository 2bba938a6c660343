// The plane through a mesh triangle, evaluated at finest-grid samples. The simplifier and the
// error measurement use this one definition, so "within budget" means the same to both down to
// the last bit (a sample the measurement flags is one the simplifier also sees as over).
#pragma once

#include <algorithm>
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
};

// Precondition: a, b, c counter-clockwise with positive area.
inline Plane plane_through(const TinPoint& a, const TinPoint& b, const TinPoint& c) {
  const double area = static_cast<double>(orient(a, b, c));
  const double bu = b.u - a.u, bv = b.v - a.v, cu = c.u - a.u, cv = c.v - a.v;
  const double bz = b.z - a.z, cz = c.z - a.z;
  return {static_cast<double>(a.u), static_cast<double>(a.v), a.z, (bz * cv - cz * bv) / area,
          (cz * bu - bz * cu) / area};
}

// Integer rows and exact column spans of the closed triangle (a, b, c): calls row(v, u_lo, u_hi)
// for every row v in [v_lo, v_hi] that the triangle meets. Exact integer edge functions, so a
// sample on an edge belongs to both triangles and no sample falls between two. A span end is
// first estimated in floating point, then corrected with the exact integer predicate: no
// division per row (rows of finest-level triangles are a few samples long, so per-row cost
// is what scanning costs).
template <class RowFn>
void for_each_row(const TinPoint& a, const TinPoint& b, const TinPoint& c, std::int64_t v_lo, std::int64_t v_hi,
                  RowFn&& row) {
  const TinPoint* p[3] = {&a, &b, &c};
  std::int64_t vmin = std::min({a.v, b.v, c.v}), vmax = std::max({a.v, b.v, c.v});
  const std::int64_t umin = std::min({a.u, b.u, c.u}), umax = std::max({a.u, b.u, c.u});
  vmin = std::max(vmin, v_lo);
  vmax = std::min(vmax, v_hi);
  struct Edge {
    std::int64_t su, sv, dx, dy;
    double slope;
    // inside: dx (v - sv) - dy (u - su) >= 0
    bool inside(std::int64_t u, std::int64_t v) const { return dx * (v - sv) - dy * (u - su) >= 0; }
  };
  Edge edges[3];
  for (int k = 0; k < 3; ++k) {
    const TinPoint& s = *p[k];
    const TinPoint& e = *p[(k + 1) % 3];
    edges[k] = {s.u, s.v, e.u - s.u, e.v - s.v, e.v != s.v ? static_cast<double>(e.u - s.u) / (e.v - s.v) : 0.0};
  }
  for (std::int64_t v = vmin; v <= vmax; ++v) {
    std::int64_t lo = umin, hi = umax;
    bool empty = false;
    for (const Edge& e : edges) {
      if (e.dy == 0) {
        empty |= e.dx * (v - e.sv) < 0;
        continue;
      }
      const double at = static_cast<double>(e.su) + e.slope * static_cast<double>(v - e.sv);
      std::int64_t u = static_cast<std::int64_t>(std::floor(at));
      if (e.dy > 0) {  // inside is u <= bound: the largest u inside
        while (!e.inside(u, v)) --u;
        while (e.inside(u + 1, v)) ++u;
        hi = std::min(hi, u);
      } else {  // inside is u >= bound: the smallest u inside
        u += 1;
        while (!e.inside(u, v)) ++u;
        while (e.inside(u - 1, v)) --u;
        lo = std::max(lo, u);
      }
    }
    if (!empty && lo <= hi) row(v, lo, hi);
  }
}

}  // namespace fvss::pipeline::mesh
