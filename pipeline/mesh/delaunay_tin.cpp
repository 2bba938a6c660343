#include "pipeline/mesh/delaunay_tin.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <unordered_map>

namespace fvss::pipeline::mesh {
namespace {

int next(int e) { return e % 3 == 2 ? e - 2 : e + 1; }
int prev(int e) { return e % 3 == 0 ? e + 2 : e - 1; }

// > 0 when d lies strictly inside the circumcircle of the counter-clockwise triangle abc.
// Coordinates are below 2^20, so each lifted term is below 2^82: exact in 128 bits.
bool in_circle(const TinPoint& a, const TinPoint& b, const TinPoint& c, const TinPoint& d) {
  __extension__ typedef __int128 I;
  const I adx = a.u - d.u, ady = a.v - d.v;
  const I bdx = b.u - d.u, bdy = b.v - d.v;
  const I cdx = c.u - d.u, cdy = c.v - d.v;
  const I det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return det > 0;
}

}  // namespace

DelaunayTin::DelaunayTin(std::int32_t size, double z_sw, double z_se, double z_ne, double z_nw) : size_(size) {
  assert(size >= 1);
  const int sw = add_point({0, 0, z_sw}), se = add_point({size, 0, z_se});
  const int ne = add_point({size, size, z_ne}), nw = add_point({0, size, z_nw});
  const int t0 = add_triangle(), t1 = add_triangle();
  set_triangle(t0, sw, se, ne);
  set_triangle(t1, sw, ne, nw);
  link_inner(3 * t0 + 2, 3 * t1 + 0, 0);  // ne -> sw is the diagonal, shared
}

DelaunayTin::DelaunayTin(std::int32_t size, std::vector<TinPoint> points, std::vector<std::int32_t> triangles,
                         const std::vector<char>& constrained)
    : size_(size), points_(std::move(points)), triangles_(std::move(triangles)) {
  assert(triangles_.size() % 3 == 0 && constrained.size() == triangles_.size());
  opposite_.assign(triangles_.size(), -1);
  constrained_ = constrained;
  changed_flag_.assign(triangles_.size() / 3, 0);
  std::unordered_map<std::uint64_t, int> open;  // directed edge (from, to) -> half-edge
  auto key = [](std::int32_t a, std::int32_t b) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
  };
  for (int e = 0; e < static_cast<int>(triangles_.size()); ++e) {
    const auto twin = open.find(key(triangles_[next(e)], triangles_[e]));
    if (twin == open.end()) {
      open.emplace(key(triangles_[e], triangles_[next(e)]), e);
      continue;
    }
    opposite_[e] = twin->second;
    opposite_[twin->second] = e;
    constrained_[e] = constrained_[twin->second] = static_cast<char>(constrained_[e] | constrained_[twin->second]);
    open.erase(twin);
  }
  for (int t = 0; t < triangle_count(); ++t) mark(t);
}

int DelaunayTin::add_point(const TinPoint& p) {
  points_.push_back(p);
  return static_cast<int>(points_.size() - 1);
}

int DelaunayTin::add_triangle() {
  triangles_.resize(triangles_.size() + 3, -1);
  opposite_.resize(opposite_.size() + 3, -1);
  constrained_.resize(constrained_.size() + 3, 0);
  changed_flag_.push_back(0);
  return triangle_count() - 1;
}

void DelaunayTin::set_triangle(int t, int a, int b, int c) {
  triangles_[3 * t] = a;
  triangles_[3 * t + 1] = b;
  triangles_[3 * t + 2] = c;
  mark(t);
}

void DelaunayTin::link(int e, int twin) {
  opposite_[e] = twin;
  constrained_[e] = 0;
  if (twin < 0) return;
  opposite_[twin] = e;
  constrained_[e] = constrained_[twin];
}

void DelaunayTin::link_inner(int e, int twin, char constrained) {
  opposite_[e] = twin;
  opposite_[twin] = e;
  constrained_[e] = constrained_[twin] = constrained;
}

void DelaunayTin::mark(int t) {
  if (changed_flag_[t]) return;
  changed_flag_[t] = 1;
  changed_.push_back(t);
}

std::vector<int> DelaunayTin::take_changed() {
  std::vector<int> out;
  out.swap(changed_);
  for (int t : out) changed_flag_[t] = 0;
  std::sort(out.begin(), out.end());
  return out;
}

int DelaunayTin::insert_on_boundary(const TinPoint& p) {
  const int id = add_point(p);
  for (int e = 0; e < static_cast<int>(triangles_.size()); ++e) {
    if (opposite_[e] >= 0) continue;
    const TinPoint& a = points_[triangles_[e]];
    const TinPoint& b = points_[triangles_[next(e)]];
    if (orient(a, b, p) != 0) continue;
    const bool between = std::min(a.u, b.u) <= p.u && p.u <= std::max(a.u, b.u) &&
                         std::min(a.v, b.v) <= p.v && p.v <= std::max(a.v, b.v);
    if (!between) continue;
    split_edge(e, id);
    return id;
  }
  assert(false && "boundary point not on the boundary");
  return id;
}

int DelaunayTin::insert_in_triangle(int t, const TinPoint& p) {
  const int id = add_point(p);
  for (int k = 0; k < 3; ++k) {
    const int e = 3 * t + k;
    if (orient(points_[triangles_[e]], points_[triangles_[next(e)]], p) == 0) {
      split_edge(e, id);
      return id;
    }
  }
  // Strictly inside: (A, B, p), (B, C, p), (C, A, p), each with its outer edge first.
  const int a = triangles_[3 * t], b = triangles_[3 * t + 1], c = triangles_[3 * t + 2];
  const int h_ab = opposite_[3 * t], h_bc = opposite_[3 * t + 1], h_ca = opposite_[3 * t + 2];
  const int t1 = add_triangle(), t2 = add_triangle();
  set_triangle(t, a, b, id);
  set_triangle(t1, b, c, id);
  set_triangle(t2, c, a, id);
  link(3 * t, h_ab);
  link(3 * t1, h_bc);
  link(3 * t2, h_ca);
  link_inner(3 * t + 1, 3 * t1 + 2, 0);
  link_inner(3 * t1 + 1, 3 * t2 + 2, 0);
  link_inner(3 * t2 + 1, 3 * t + 2, 0);
  legalize(3 * t);
  legalize(3 * t1);
  legalize(3 * t2);
  return id;
}

// Splits half-edge e (P -> Q, in triangle (P, Q, R)) at point p, and its twin's triangle
// (Q, P, S) too when there is one. Every new triangle has p as its third vertex and its outer
// edge first, which is the edge legalize() examines.
void DelaunayTin::split_edge(int e, int p) {
  const int ta = e / 3;
  const int P = triangles_[e], Q = triangles_[next(e)], R = triangles_[prev(e)];
  const int h_qr = opposite_[next(e)], h_rp = opposite_[prev(e)];
  const int b = opposite_[e];
  const char split_constrained = constrained_[e];  // its halves P-p and p-Q inherit it
  const int ta1 = add_triangle();
  set_triangle(ta, R, P, p);
  set_triangle(ta1, Q, R, p);
  link(3 * ta, h_rp);
  link(3 * ta1, h_qr);
  link_inner(3 * ta + 2, 3 * ta1 + 1, 0);
  if (b < 0) {
    opposite_[3 * ta + 1] = -1;
    opposite_[3 * ta1 + 2] = -1;
    constrained_[3 * ta + 1] = constrained_[3 * ta1 + 2] = 0;
    legalize(3 * ta);
    legalize(3 * ta1);
    return;
  }
  const int tb = b / 3;
  const int S = triangles_[prev(b)];
  const int h_ps = opposite_[next(b)], h_sq = opposite_[prev(b)];
  const int tb1 = add_triangle();
  set_triangle(tb, P, S, p);
  set_triangle(tb1, S, Q, p);
  link(3 * tb, h_ps);
  link(3 * tb1, h_sq);
  link_inner(3 * ta + 1, 3 * tb + 2, split_constrained);
  link_inner(3 * tb + 1, 3 * tb1 + 2, 0);
  link_inner(3 * tb1 + 1, 3 * ta1 + 2, split_constrained);
  legalize(3 * ta);
  legalize(3 * ta1);
  legalize(3 * tb);
  legalize(3 * tb1);
}

// Lawson flips outward from a new point: `e` runs P -> Q in (P, Q, R) with R the new point;
// if the twin's apex S lies inside the circumcircle, P-Q becomes R-S and the two outer edges
// of the new pair are examined in turn.
void DelaunayTin::legalize(int e) {
  pending_.push_back(e);
  while (!pending_.empty()) {
    const int a = pending_.back();
    pending_.pop_back();
    const int b = opposite_[a];
    if (b < 0 || constrained_[a]) continue;
    const int P = triangles_[a], Q = triangles_[next(a)], R = triangles_[prev(a)];
    const int S = triangles_[prev(b)];
    if (!in_circle(points_[P], points_[Q], points_[R], points_[S])) continue;
    const int ta = a / 3, tb = b / 3;
    const int h_qr = opposite_[next(a)], h_rp = opposite_[prev(a)];
    const int h_ps = opposite_[next(b)], h_sq = opposite_[prev(b)];
    set_triangle(ta, P, S, R);
    set_triangle(tb, S, Q, R);
    link(3 * ta, h_ps);
    link(3 * ta + 2, h_rp);
    link(3 * tb, h_sq);
    link(3 * tb + 1, h_qr);
    link_inner(3 * ta + 1, 3 * tb + 2, 0);
    pending_.push_back(3 * ta);
    pending_.push_back(3 * tb);
  }
}

}  // namespace fvss::pipeline::mesh
