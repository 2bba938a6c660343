// The shared edge of two neighbouring tiles, simplified from its own samples alone: both tiles
// call this with the same samples, budget and height step and so lock identical vertices,
// whatever lies inside either tile. Greedy insertion in 1-D (equivalently Douglas-Peucker: the
// segments of a polyline are independent) against the quantised heights the tile will store.
#pragma once

#include <cstdint>
#include <vector>

namespace fvss::pipeline::mesh {

struct PolylineResult {
  std::vector<int> kept;  // indices into the samples, ascending, always with 0 and the last
  double max_error_m = 0;  // max |sample - polyline| over every sample, after quantisation
};

// Precondition: samples.size() >= 2.
PolylineResult simplify_border(const std::vector<float>& samples_m, double budget_m, double height_step_m);

// The same over points anywhere along the edge (posts, and source samples between them: their
// error is taken at `t`, their own position along the edge). Ascending t, at least 2 points.
struct BorderPoint {
  double t = 0;          // own position, lattice units from the edge's start
  float z = 0;
  std::int32_t at = 0;   // lattice point a kept point becomes a vertex at (= t for posts)
};
PolylineResult simplify_border(const std::vector<BorderPoint>& points, double budget_m, double height_step_m);

}  // namespace fvss::pipeline::mesh
