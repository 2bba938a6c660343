// The shared edge of two neighbouring tiles, simplified from its own samples alone: both tiles
// call this with the same samples, budget and height step and so lock identical vertices,
// whatever lies inside either tile. Greedy insertion in 1-D (equivalently Douglas-Peucker: the
// segments of a polyline are independent) against the quantised heights the tile will store.
#pragma once

#include <vector>

namespace fvss::pipeline::mesh {

struct PolylineResult {
  std::vector<int> kept;  // indices into the samples, ascending, always with 0 and the last
  double max_error_m = 0;  // max |sample - polyline| over every sample, after quantisation
};

// Precondition: samples.size() >= 2.
PolylineResult simplify_border(const std::vector<float>& samples_m, double budget_m, double height_step_m);

}  // namespace fvss::pipeline::mesh
