// The checks on one decoded tile that need no other tile: geometry against the plan, the
// surface tiling its square, skirts under every border edge, and (with sources) its error
// re-measured. Also extracts its border vertices for the neighbour comparison.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "formats/tile.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline {

// Along one edge: (position along the edge in finest samples, decoded height), ascending.
using BorderLine = std::vector<std::pair<std::uint32_t, double>>;

struct TileAudit {
  std::vector<std::string> failures;
  BorderLine south, east, north, west;
  std::uint64_t triangles = 0;
  double remeasured_error_m = -1;  // -1 when not re-measured
};

// `sources` may be null (no re-measurement).
TileAudit audit_tile(const formats::Tile& tile, const QuadtreePlan& plan, const SampleGrid* sources);

}  // namespace fvss::pipeline
