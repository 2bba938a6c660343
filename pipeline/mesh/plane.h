// The plane through a mesh triangle, evaluated at finest-grid samples. The simplifier and the
// error measurement use this one definition, so "within budget" means the same to both down to
// the last bit (a sample the measurement flags is one the simplifier also sees as over).
#pragma once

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
// sample on an edge belongs to both triangles and no sample falls between two.
template <class RowFn>
void for_each_row(const TinPoint& a, const TinPoint& b, const TinPoint& c, std::int64_t v_lo, std::int64_t v_hi,
                  RowFn&& row) {
  const TinPoint* p[3] = {&a, &b, &c};
  std::int64_t vmin = std::min({a.v, b.v, c.v}), vmax = std::max({a.v, b.v, c.v});
  const std::int64_t umin = std::min({a.u, b.u, c.u}), umax = std::max({a.u, b.u, c.u});
  vmin = std::max(vmin, v_lo);
  vmax = std::min(vmax, v_hi);
  auto floor_div = [](std::int64_t n, std::int64_t d) { return n / d - ((n % d != 0) && ((n < 0) != (d < 0))); };
  auto ceil_div = [&](std::int64_t n, std::int64_t d) { return -floor_div(-n, d); };
  for (std::int64_t v = vmin; v <= vmax; ++v) {
    std::int64_t lo = umin, hi = umax;
    bool empty = false;
    for (int k = 0; k < 3 && !empty; ++k) {
      const TinPoint& s = *p[k];
      const TinPoint& e = *p[(k + 1) % 3];
      const std::int64_t dx = e.u - s.u, dy = e.v - s.v;
      const std::int64_t rhs = dx * (v - s.v);  // inside: dx (v - sv) - dy (u - su) >= 0
      if (dy > 0) hi = std::min(hi, s.u + floor_div(rhs, dy));
      else if (dy < 0) lo = std::max(lo, s.u + ceil_div(rhs, dy));
      else if (rhs < 0) empty = true;
    }
    if (!empty && lo <= hi) row(v, lo, hi);
  }
}

}  // namespace fvss::pipeline::mesh
