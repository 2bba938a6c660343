// One tile, from the finest sample grid to a formats::Tile, within its level's error budget:
// border polylines locked first, greedy insertion over the tile's posts (and, on coarse
// levels, per-cell extremes), then verification against every finest sample the tile covers
// (tile_verifier.h); samples still over budget become candidates and the loop repeats until
// none is. With the source samples between the posts (tile_truth.h), the same loop then runs
// against them at their own positions. The recorded error is the exact maximum over every
// post and every source sample inside, rounded up to a float.
#pragma once

#include <cstdint>

#include "formats/tile.h"
#include "pipeline/features/feature_graph.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"
#include "pipeline/truth/source_cache.h"
#include "pipeline/visual/tile_visuals.h"

namespace fvss::pipeline {

// Per level, shared by every tile of the level (so shared borders quantise alike).
struct LevelParams {
  int level = 0;
  double budget_m = 0;        // representable as a float, so the recorded budget is this value
  double height_step_m = 0;   // a power of two
  double skirt_depth_m = 0;   // a multiple of height_step_m
};

// Skirts hide the gap to a coarser neighbour of any level: the runtime's cut puts no bound on
// the level difference (a parent stays drawn while a missing child's siblings refine on, and
// screen-space selection near the eye drops several levels within a few tiles). Along a
// shared edge both meshes are linear between finest samples and each is within its own budget
// of every sample, so where a tile at level L lies above a neighbour at L - k the gap is at
// most e_L + e_{L-k} <= e_L + e_0; where the neighbour lies above, the neighbour's own skirt
// (e_{L-k} + e_0 >= e_{L-k} + e_L) covers it. So the depth is e_L + e_0, rounded up to the
// height step.
double skirt_depth_needed_m(const QuadtreePlan& plan, int level);

// Fails when the heights of `plan` cannot be stored at `budget_m` in 16 bits, and on absurd input.
Result<LevelParams> level_params(const QuadtreePlan& plan, int level, double min_height_m, double max_height_m);

struct BuiltTile {
  formats::Tile tile;
  int verification_rounds = 0;  // the last one found nothing over budget
  std::uint64_t samples_measured = 0;  // samples the verification read and measured
  // Against the source samples (zero without them): the last pass, which found none over.
  int source_rounds = 0;
  std::uint64_t source_samples = 0, border_samples = 0;
  double source_error_m = 0, border_error_m = 0;
  std::size_t feature_segments = 0;  // feature outline segments made edges (finest level)
};

// With `visuals`, the tile also gets its texture and (finest level) culture sections from the
// posts it was meshed from. With `sources` (and plan.vertex_units > 1), the source samples
// between the posts are met too. With `features`, a finest tile's feature outlines become
// exact edges of its mesh (feature_graph.h), `grid` then being the featured one
// (feature_field.h), and `field` says where the source samples give way to the features.
Result<BuiltTile> build_tile(const QuadtreePlan& plan, const LevelParams& params, const SampleGrid& grid,
                             const formats::TileKey& key, const TileVisuals* visuals = nullptr,
                             const truth::SourceCache* sources = nullptr, const FeatureGraph* features = nullptr,
                             const FeatureField* field = nullptr);

}  // namespace fvss::pipeline
