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

namespace {

// A node's box: the triangles under it lie within [lo, hi].
struct Box {
  V3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  V3 hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  void add(const V3& p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
};

double box_distance_squared(const V3& p, const V3& lo, const V3& hi) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = p[a] < lo[a] ? lo[a] - p[a] : p[a] > hi[a] ? p[a] - hi[a] : 0;
    d2 += d * d;
  }
  return d2;
}

constexpr std::uint32_t kLeafTriangles = 4;

}  // namespace

SurfaceDistance::SurfaceDistance(std::span<const float> positions, std::span<const std::uint32_t> indices) {
  const std::size_t triangles = indices.size() / 3;
  if (triangles == 0) return;
  std::vector<std::uint32_t> order(triangles);
  std::vector<V3> centroids(triangles);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    order[t] = t;
    const V3 a = corner(positions, indices[3 * t]), b = corner(positions, indices[3 * t + 1]),
             c = corner(positions, indices[3 * t + 2]);
    centroids[t] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  }
  // Top-down median split on the longest axis of the centroids' box; a node's two children
  // are stored side by side.
  struct Pending {
    std::uint32_t node, begin, end;
  };
  std::vector<Pending> pending{{0, 0, static_cast<std::uint32_t>(triangles)}};
  nodes_.emplace_back();
  while (!pending.empty()) {
    const Pending job = pending.back();
    pending.pop_back();
    Box box, centres;
    for (std::uint32_t i = job.begin; i < job.end; ++i) {
      for (int k = 0; k < 3; ++k) box.add(corner(positions, indices[3 * order[i] + k]));
      centres.add(centroids[order[i]]);
    }
    nodes_[job.node].lo = box.lo;
    nodes_[job.node].hi = box.hi;
    if (job.end - job.begin <= kLeafTriangles) {
      nodes_[job.node].first = static_cast<std::uint32_t>(corners_.size() / 3);
      nodes_[job.node].count = job.end - job.begin;
      for (std::uint32_t i = job.begin; i < job.end; ++i) {
        Box triangle;
        for (int k = 0; k < 3; ++k) {
          corners_.push_back(corner(positions, indices[3 * order[i] + k]));
          triangle.add(corners_.back());
        }
        boxes_.push_back(triangle.lo);
        boxes_.push_back(triangle.hi);
      }
      continue;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (centres.hi[a] - centres.lo[a] > centres.hi[axis] - centres.lo[axis]) axis = a;
    const std::uint32_t middle = job.begin + (job.end - job.begin) / 2;
    std::nth_element(order.begin() + job.begin, order.begin() + middle, order.begin() + job.end,
                     [&](std::uint32_t x, std::uint32_t y) {
                       return centroids[x][axis] < centroids[y][axis] || (centroids[x][axis] == centroids[y][axis] && x < y);
                     });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[job.node].first = left;  // count 0: an inner node
    // Depth first, left before right, so leaves are laid out in the order of the tree.
    pending.push_back({left + 1, middle, job.end});
    pending.push_back({left, job.begin, middle});
  }
}

double SurfaceDistance::distance(const std::array<double, 3>& p) const {
  std::uint32_t near = 0;
  return distance(p, near);
}

double SurfaceDistance::distance(const std::array<double, 3>& p, std::uint32_t& near) const {
  if (nodes_.empty()) return std::numeric_limits<double>::infinity();
  const auto triangles = static_cast<std::uint32_t>(corners_.size() / 3);
  if (near >= triangles) near = 0;
  // The start is one triangle's distance: the minimum over all of them is unchanged by it.
  double best = point_triangle_distance(p, corners_[3 * near], corners_[3 * near + 1], corners_[3 * near + 2]);
  // A subtree is skipped only when its box is farther than the best distance found (with a
  // margin far above the rounding of either distance): no triangle in it can be nearer, so
  // the result is the minimum over every triangle, the same number a brute-force scan gives.
  const auto beyond = [&](double box_d2) {
    const double reach = best + 1e-9 + best * 1e-12;
    return box_d2 > reach * reach;
  };
  std::uint32_t stack[64];
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (beyond(box_distance_squared(p, node.lo, node.hi))) continue;
    if (node.count > 0) {
      for (std::uint32_t t = node.first; t < node.first + node.count; ++t) {
        if (beyond(box_distance_squared(p, boxes_[2 * t], boxes_[2 * t + 1]))) continue;
        const double d = point_triangle_distance(p, corners_[3 * t], corners_[3 * t + 1], corners_[3 * t + 2]);
        if (d < best) best = d, near = t;
      }
      continue;
    }
    const std::uint32_t left = node.first, right = node.first + 1;
    const double dl = box_distance_squared(p, nodes_[left].lo, nodes_[left].hi);
    const double dr = box_distance_squared(p, nodes_[right].lo, nodes_[right].hi);
    // Nearer child last, so it is visited first and tightens `best` for the other.
    if (dl <= dr) {
      if (!beyond(dr)) stack[depth++] = right;
      if (!beyond(dl)) stack[depth++] = left;
    } else {
      if (!beyond(dl)) stack[depth++] = left;
      if (!beyond(dr)) stack[depth++] = right;
    }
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
  std::uint32_t near = 0;  // queries follow the mesh: the last nearest triangle starts the next
  // A vertex is a corner of about six triangles: its distance is asked for once (NaN: not yet).
  std::vector<double> vertex_distance(from_positions.size() / 3, std::numeric_limits<double>::quiet_NaN());
  const auto corner_distance = [&](std::uint32_t index) {
    double& d = vertex_distance[index];
    if (std::isnan(d)) d = to.distance(corner(from_positions, index), near);
    return d;
  };
  for (std::size_t t = 0; t + 2 < from_indices.size(); t += 3) {
    Piece p{corner(from_positions, from_indices[t]), corner(from_positions, from_indices[t + 1]),
            corner(from_positions, from_indices[t + 2]), 0, 0, 0};
    p.da = corner_distance(from_indices[t]), p.db = corner_distance(from_indices[t + 1]),
    p.dc = corner_distance(from_indices[t + 2]);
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
    const double dab = to.distance(ab, near), dbc = to.distance(bc, near), dca = to.distance(ca, near);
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
