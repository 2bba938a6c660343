#include "tests/bench/alternative_simplifiers.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>

#include "pipeline/mesh/greedy_mesher.h"

namespace fvss::pipeline::mesh {
namespace {

// Corner coordinates of internal RTIN triangle i (its hypotenuse a-b; the right angle c
// follows from them), enumerated so that children always come after parents: the index's
// bits spell the path from one of the two root triangles.
void rtin_triangle(std::int32_t i, std::int32_t size, std::int32_t& ax, std::int32_t& ay, std::int32_t& bx, std::int32_t& by) {
  std::int32_t id = i + 2, cx = 0, cy = 0;
  ax = ay = bx = by = 0;
  if (id & 1) {
    bx = by = cx = size;  // south-east root: (0,0), (size,size), right angle (size,0)
  } else {
    ax = ay = cy = size;  // north-west root: (size,size), (0,0), right angle (0,size)
  }
  while ((id >>= 1) > 1) {
    const std::int32_t mx = (ax + bx) >> 1, my = (ay + by) >> 1;
    if (id & 1) {
      bx = ax;
      by = ay;
      ax = cx;
      ay = cy;
    } else {
      ax = bx;
      ay = by;
      bx = cx;
      by = cy;
    }
    cx = mx;
    cy = my;
  }
}

}  // namespace

// Errors accumulate bottom-up into the hypotenuse midpoints, shared by the two triangles on
// either side of it, which is what makes the extracted mesh conforming.
Rtin::Rtin(const GridTile& grid) : grid_(grid), errors_(static_cast<std::size_t>(grid.size + 1) * (grid.size + 1), 0.0f) {
  const std::int32_t n = grid.size, side = n + 1;
  const std::int32_t triangles = n * n * 2 - 2, parents = triangles - n * n;
  for (std::int32_t i = triangles - 1; i >= 0; --i) {
    std::int32_t ax, ay, bx, by;
    rtin_triangle(i, n, ax, ay, bx, by);
    const std::int32_t mx = (ax + bx) >> 1, my = (ay + by) >> 1;
    const std::int32_t cx = mx + my - ay, cy = my + ax - mx;
    float& e = errors_[static_cast<std::size_t>(my) * side + mx];
    e = std::max(e, std::abs((grid.at(ax, ay) + grid.at(bx, by)) / 2 - grid.at(mx, my)));
    if (i < parents) {
      e = std::max({e, errors_[static_cast<std::size_t>((ay + cy) >> 1) * side + ((ax + cx) >> 1)],
                    errors_[static_cast<std::size_t>((by + cy) >> 1) * side + ((bx + cx) >> 1)]});
    }
  }
}

SimpleMesh Rtin::mesh(double threshold_m, double height_step_m) const {
  SimpleMesh out;
  const std::int32_t n = grid_.size, side = n + 1;
  std::vector<std::int32_t> index(static_cast<std::size_t>(side) * side, -1);
  auto vertex = [&](std::int32_t u, std::int32_t v) {
    std::int32_t& k = index[static_cast<std::size_t>(v) * side + u];
    if (k < 0) {
      k = static_cast<std::int32_t>(out.points.size());
      out.points.push_back({u, v, quantise_height(grid_.at(u, v), height_step_m)});
    }
    return k;
  };
  struct Tri {
    std::int32_t ax, ay, bx, by, cx, cy;
  };
  std::vector<Tri> stack{{0, 0, n, n, n, 0}, {n, n, 0, 0, 0, n}};
  while (!stack.empty()) {
    const Tri t = stack.back();
    stack.pop_back();
    const std::int32_t mx = (t.ax + t.bx) >> 1, my = (t.ay + t.by) >> 1;
    if (std::abs(t.ax - t.cx) + std::abs(t.ay - t.cy) > 1 && errors_[static_cast<std::size_t>(my) * side + mx] > threshold_m) {
      stack.push_back({t.cx, t.cy, t.ax, t.ay, mx, my});
      stack.push_back({t.bx, t.by, t.cx, t.cy, mx, my});
      continue;
    }
    // Counter-clockwise seen from above.
    const std::int32_t a = vertex(t.ax, t.ay), b = vertex(t.bx, t.by), c = vertex(t.cx, t.cy);
    const bool ccw = orient(out.points[a], out.points[b], out.points[c]) > 0;
    out.triangles.insert(out.triangles.end(), {a, ccw ? b : c, ccw ? c : b});
  }
  return out;
}

SimpleMesh meshopt_edge_collapse(const GridTile& grid, double spacing_m, float target_error, double height_step_m) {
  const std::int32_t n = grid.size, side = n + 1;
  std::vector<float> positions;
  positions.reserve(static_cast<std::size_t>(side) * side * 3);
  for (std::int32_t v = 0; v <= n; ++v)
    for (std::int32_t u = 0; u <= n; ++u)
      positions.insert(positions.end(), {static_cast<float>(u * spacing_m), static_cast<float>(v * spacing_m), grid.at(u, v)});
  std::vector<std::uint32_t> indices;
  for (std::int32_t v = 0; v < n; ++v)
    for (std::int32_t u = 0; u < n; ++u) {
      const std::uint32_t k = static_cast<std::uint32_t>(v * side + u);
      indices.insert(indices.end(), {k, k + 1, k + side + 1, k, k + side + 1, k + side});
    }
  std::vector<std::uint32_t> kept(indices.size());
  float achieved = 0;
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(), positions.size() / 3,
                               sizeof(float) * 3, 0, target_error, meshopt_SimplifyLockBorder, &achieved));
  SimpleMesh out;
  std::vector<std::int32_t> index(static_cast<std::size_t>(side) * side, -1);
  for (std::uint32_t k : kept) {
    std::int32_t& id = index[k];
    if (id < 0) {
      id = static_cast<std::int32_t>(out.points.size());
      const std::int32_t u = static_cast<std::int32_t>(k % side), v = static_cast<std::int32_t>(k / side);
      out.points.push_back({u, v, quantise_height(grid.at(u, v), height_step_m)});
    }
    out.triangles.push_back(id);
  }
  return out;
}

}  // namespace fvss::pipeline::mesh
