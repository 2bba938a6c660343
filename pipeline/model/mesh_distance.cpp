#include "pipeline/model/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvss::pipeline {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const V3& a) { return std::sqrt(dot(a, a)); }

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return length(ap);
  const V3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return length(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return length(sub(p, {a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]}));
  }
  const V3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return length(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return length(sub(p, {a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]}));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return length(sub(p, {b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])}));
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return length(sub(p, {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w}));
}

V3 corner(std::span<const float> positions, std::uint32_t index) {
  return {positions[3 * index], positions[3 * index + 1], positions[3 * index + 2]};
}

}  // namespace

SurfaceDistance::SurfaceDistance(std::span<const float> positions, std::span<const std::uint32_t> indices) {
  const std::size_t triangles = indices.size() / 3;
  V3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  V3 hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (std::size_t i = 0; i < 3 * triangles; ++i) {
    corners_.push_back(corner(positions, indices[i]));
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], corners_.back()[a]), hi[a] = std::max(hi[a], corners_.back()[a]);
  }
  if (triangles == 0) return;
  // About two triangles per cell of a cubic grid over the bounding box.
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-6});
  const double volume = std::max((hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]), extent * extent * extent * 1e-6);
  cell_ = std::max(std::cbrt(volume / std::max<double>(1, triangles / 2.0)), extent / 256);
  origin_ = lo;
  for (int a = 0; a < 3; ++a) cells_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)) + 1);
  grid_.resize(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2]);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    std::array<int, 3> from{}, to{};
    for (int a = 0; a < 3; ++a) {
      const double mn = std::min({corners_[3 * t][a], corners_[3 * t + 1][a], corners_[3 * t + 2][a]});
      const double mx = std::max({corners_[3 * t][a], corners_[3 * t + 1][a], corners_[3 * t + 2][a]});
      from[a] = std::clamp(static_cast<int>((mn - origin_[a]) / cell_), 0, cells_[a] - 1);
      to[a] = std::clamp(static_cast<int>((mx - origin_[a]) / cell_), 0, cells_[a] - 1);
    }
    for (int z = from[2]; z <= to[2]; ++z)
      for (int y = from[1]; y <= to[1]; ++y)
        for (int x = from[0]; x <= to[0]; ++x)
          grid_[(static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x].push_back(t);
  }
}

double SurfaceDistance::distance(const std::array<double, 3>& p) const {
  if (corners_.empty()) return std::numeric_limits<double>::infinity();
  std::array<int, 3> home{};
  for (int a = 0; a < 3; ++a) home[a] = static_cast<int>(std::floor((p[a] - origin_[a]) / cell_));
  double best = std::numeric_limits<double>::infinity();
  // Rings of cells around p's cell: after ring r every triangle within r * cell of p has been
  // seen (cells outside the grid hold nothing), so the search stops once best <= r * cell.
  const int max_ring = std::max({cells_[0], cells_[1], cells_[2]}) + std::max({std::abs(home[0]), std::abs(home[1]), std::abs(home[2])});
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int z = home[2] - ring; z <= home[2] + ring; ++z)
      for (int y = home[1] - ring; y <= home[1] + ring; ++y)
        for (int x = home[0] - ring; x <= home[0] + ring; ++x) {
          if (std::max({std::abs(x - home[0]), std::abs(y - home[1]), std::abs(z - home[2])}) != ring) continue;
          if (x < 0 || y < 0 || z < 0 || x >= cells_[0] || y >= cells_[1] || z >= cells_[2]) continue;
          for (std::uint32_t t : grid_[(static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x])
            best = std::min(best, point_triangle_distance(p, corners_[3 * t], corners_[3 * t + 1], corners_[3 * t + 2]));
        }
    if (best <= ring * cell_) break;
  }
  return best;
}

namespace {

struct Piece {
  V3 a, b, c;
  double da, db, dc;
};

double longest_edge(const Piece& p) { return std::max({length(sub(p.b, p.a)), length(sub(p.c, p.b)), length(sub(p.a, p.c))}); }

V3 midpoint(const V3& a, const V3& b) { return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}; }

}  // namespace

double directed_distance_bound(std::span<const float> from_positions, std::span<const std::uint32_t> from_indices,
                               const SurfaceDistance& to, double tolerance_m, double floor_m) {
  // Every point of a triangle with longest edge L lies within L / sqrt(3) of one of its corners
  // (the circumradius of an acute triangle, at most L / 2 otherwise), and the distance to a
  // surface is 1-Lipschitz: max over the triangle <= max over its corners + L / sqrt(3). Pieces
  // whose bound could exceed the largest distance found so far (plus the tolerance) are split
  // in four; the rest are settled by their bound.
  std::vector<Piece> pieces;
  double found = floor_m;
  for (std::size_t t = 0; t + 2 < from_indices.size(); t += 3) {
    Piece p{corner(from_positions, from_indices[t]), corner(from_positions, from_indices[t + 1]),
            corner(from_positions, from_indices[t + 2]), 0, 0, 0};
    p.da = to.distance(p.a), p.db = to.distance(p.b), p.dc = to.distance(p.c);
    found = std::max({found, p.da, p.db, p.dc});
    pieces.push_back(p);
  }
  const double smallest = tolerance_m / 4;
  double settled = 0;
  for (const Piece& p : pieces) settled = std::max({settled, p.da, p.db, p.dc});
  while (!pieces.empty()) {
    const Piece p = pieces.back();
    pieces.pop_back();
    const double edge = longest_edge(p);
    const double bound = std::max({p.da, p.db, p.dc}) + edge / std::sqrt(3.0);
    if (bound <= found + tolerance_m || edge < smallest) {
      settled = std::max(settled, bound);
      continue;
    }
    const V3 ab = midpoint(p.a, p.b), bc = midpoint(p.b, p.c), ca = midpoint(p.c, p.a);
    const double dab = to.distance(ab), dbc = to.distance(bc), dca = to.distance(ca);
    found = std::max({found, dab, dbc, dca});
    pieces.push_back({p.a, ab, ca, p.da, dab, dca});
    pieces.push_back({ab, p.b, bc, dab, p.db, dbc});
    pieces.push_back({ca, bc, p.c, dca, dbc, p.dc});
    pieces.push_back({ab, bc, ca, dab, dbc, dca});
  }
  return settled;
}

double hausdorff_bound(std::span<const float> a_positions, std::span<const std::uint32_t> a_indices,
                       std::span<const float> b_positions, std::span<const std::uint32_t> b_indices, double tolerance_m,
                       double floor_m) {
  const SurfaceDistance to_a(a_positions, a_indices), to_b(b_positions, b_indices);
  const double ab = directed_distance_bound(a_positions, a_indices, to_b, tolerance_m, floor_m);
  return std::max(ab, directed_distance_bound(b_positions, b_indices, to_a, tolerance_m, std::max(floor_m, ab)));
}

}  // namespace fvss::pipeline
