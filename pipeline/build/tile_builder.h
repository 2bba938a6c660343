// One tile, from the finest sample grid to a formats::Tile, within its level's error budget:
// border polylines locked first, greedy insertion over the tile's posts (and, on coarse
// levels, per-cell extremes), then verification against every finest sample the tile covers
// (tile_verifier.h); samples still over budget become candidates and the loop repeats until
// none is. The recorded error is the exact maximum over every sample, rounded up to a float.
#pragma once

#include <cstdint>

#include "formats/tile.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline {

// Per level, shared by every tile of the level (so shared borders quantise alike).
struct LevelParams {
  int level = 0;
  double budget_m = 0;        // representable as a float, so the recorded budget is this value
  double height_step_m = 0;   // a power of two
  double skirt_depth_m = 0;   // a multiple of height_step_m
};

// Skirts hide the gap to a neighbour one level coarser. Along a shared edge both meshes are
// linear between finest samples and each is within its own budget of every sample, so the
// gap is at most e_L + e_{L-1} = 3 e_L: that is the depth (rounded up to the height step).
inline constexpr double kSkirtDepthPerBudget = 3.0;

// Fails when the heights of `plan` cannot be stored at `budget_m` in 16 bits, and on absurd input.
Result<LevelParams> level_params(const QuadtreePlan& plan, int level, double min_height_m, double max_height_m);

struct BuiltTile {
  formats::Tile tile;
  int verification_rounds = 0;  // the last one found nothing over budget
  std::uint64_t samples_measured = 0;  // samples the verification read and measured
};

Result<BuiltTile> build_tile(const QuadtreePlan& plan, const LevelParams& params, const SampleGrid& grid,
                             const formats::TileKey& key);

}  // namespace fvss::pipeline
