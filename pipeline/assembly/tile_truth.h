// A tile's mesh against the user's own source samples, each at its own position (what the
// error bound promises: DESIGN.md, "Error"), when those samples lie between the posts
// (QuadtreePlan::vertex_units > 1; where the posts are the samples, the post measurement of
// tile_verifier.h is already this one).
//
// Why the samples are inserted, not only measured: a post between samples is a blend of its
// neighbours, so a one-sample crest or pit is clipped before the simplifier sees it; on St
// Helens (30 m, NAD27 UTM into a local TM) the full post grid alone is 20 m from the crests, and
// no mesh of the posts can be within a 1 m budget of them. So the samples are candidates of the
// simplifier at the lattice point nearest their own position (at most a 2048th of a spacing
// away: pipeline/mesh/plane.h), and their error is measured where they are.
//
// Which samples, by measurement (fvss-db build + check --source, 2-core reference machine):
//  - finest tiles: all of them up front. There are about as many as posts, and 36 % of St
//    Helens' are over a 1 m budget of the posts' mesh: found by passes alone they would take
//    dozens of rounds. With all given, one pass usually finds none left.
//  - coarser tiles: only the violators each pass finds (a coarse tile covers up to every
//    sample of the input, too many to hold as candidates); passes measure again only the
//    cells whose triangles changed. On the 4096^2 bench input this is 36 s against 14 s for
//    posts alone (69.6 s when every pass measured every sample), 9.25 M triangles against
//    8.97 M, and every level within budget of all 16.8 M samples (533,595 over before).
//
// Coarser tiles prove most of their area instead of measuring it: the sample cache keeps, per
// block of 8 x 8 finest posts, a plane fitted to the block's samples and their largest distance
// from it (truth::SampleBlock). The mesh's largest distance from that plane over the block's
// square (exact: the corners of every triangle clipped to the square) plus that residual bounds
// the error of every sample in the block. Blocks so proven within budget are not measured
// sample by sample; the others are, so the violators found, and so the meshes, are the same as
// when every sample is measured. What a coarse tile records is then a proven upper bound
// (max over its blocks' bounds and its measured samples), not the exact maximum; the finest
// level records the exact maximum; `check --source` re-measures the exact values of both.
//
// Placement on the lattice: strictly inside the tile, never on a finest post's lattice point
// (a post may become a vertex there). Samples within one lattice unit of an edge join that
// edge's polyline instead (edge_samples), which both tiles along it build alike; they are
// measured at their own positions like the others and reported apart (border_*).
//
// Features (pipeline/features/feature_field.h): inside a feature or its band the surface is the
// feature's by design (a runway is flat whatever the samples under it say), so the samples
// there are neither candidates nor measured; the manifest records the features' cut and fill,
// and `check` proves their surface against the featured posts.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/mesh/border_polyline.h"
#include "pipeline/mesh/delaunay_tin.h"
#include "pipeline/mesh/greedy_mesher.h"
#include "pipeline/mesh/plane.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/truth/source_cache.h"

namespace fvss::pipeline {

struct SourceSamplePass {
  std::uint64_t samples = 0;         // inside, measured
  std::uint64_t proven_samples = 0;  // of those and the border's, through their block's bound
  double max_error_m = 0;            // over them, at their own positions
  std::uint64_t border_samples = 0;  // within a lattice unit of the border
  double border_max_error_m = 0;
  truth::SourcePoint border_worst;  // where that is (frame metres)
  std::vector<mesh::Sample> border_over;  // those over the budget, clamped onto the tile's lattice
  std::vector<mesh::Sample> over;    // inside and over the budget, on the lattice
  std::vector<int> over_triangle;    // the triangle holding each one's own position
  std::vector<double> over_error_m;  // each one's error there
};

class TileTruth {
 public:
  // `features`: where the samples give way to the features (null: nowhere).
  TileTruth(const truth::SourceCache& cache, const QuadtreePlan& plan, const formats::TileKey& key,
            const FeatureField* features = nullptr);

  // The tile's samples inside, on the lattice (given to the simplifier up front at the finest
  // level, where there are about as many as posts).
  Result<std::vector<mesh::Sample>> inside() const;
  // The samples within one lattice unit of each of the tile's edges (south, east, north, west),
  // along the edge (t from its west or south end) on the lattice strictly between its corners
  // and off the posts' points: what both tiles that share the edge merge into its polyline.
  // Decided on frame coordinates alone, so both tiles find the same points.
  Result<std::array<std::vector<mesh::BorderPoint>, 4>> edge_samples() const;
  // Every sample of the tile against the mesh at its own position (again only where the mesh
  // changed since the last call: the samples elsewhere keep their errors).
  Result<SourceSamplePass> measure(const mesh::DelaunayTin& tin, double budget_m);

  class TriangleGrid;  // measure's point location (tile_truth.cpp)

 private:
  // On the lattice; false for a sample within one unit of the border (then placed, clamped,
  // only to be measured).
  bool place(const truth::SourcePoint& p, mesh::Sample& s) const;

  static constexpr int kCells = 64;  // per side, for measure's change tracking
  struct CellState {
    bool measured = false;
    bool over = false;  // held a sample over budget: measured again whatever changed
    std::uint64_t hash = 0;
    std::uint64_t samples = 0, border_samples = 0, proven_samples = 0;
    double max_m = 0, border_max_m = 0;
    truth::SourcePoint border_worst;
  };

  // Per block of the tile (south-west first, row by row): its bound (tile_truth.cpp says when
  // it is NaN or infinite).
  std::vector<double> block_bounds(const mesh::DelaunayTin& tin, const TriangleGrid& grid,
                                   const std::vector<mesh::Plane>& planes, const std::vector<char>& dirty) const;

  // The tile's samples from the cache (cache_.for_each_in_tile), held after the first read at
  // the finest level (kHeldMarginUnits lattice units beyond the square: the edges' margin).
  static constexpr double kHeldMarginUnits = 1;
  Status each_sample(const truth::SourceCache::Chunk& chunk, double margin_m = 0,
                     const truth::SourceCache::TileFilter& wanted = {}) const;

  // The chunk without the samples the features take (a copy only where they reach the tile).
  truth::SourceCache::Chunk outside_features(const truth::SourceCache::Chunk& chunk) const;

  const truth::SourceCache& cache_;
  const FeatureField* features_ = nullptr;  // null when none reaches the tile
  mutable std::optional<std::vector<truth::SourcePoint>> held_;
  std::vector<CellState> cells_;
  formats::TileKey key_;
  std::int32_t unit_ = 1;   // lattice units per finest sample
  std::int32_t size_ = 0;   // lattice units per tile side
  double origin_x_m_ = 0, origin_y_m_ = 0, size_m_ = 0, unit_m_ = 0;
  double plan_x_m_ = 0, plan_y_m_ = 0;        // the plan's origin: global lattice coordinates
  std::int64_t first_u_ = 0, first_v_ = 0;    // the tile's south-west corner on the global lattice
  bool coarse_ = false;                       // coarser than the finest level: blocks may prove samples
  std::int64_t first_block_x_ = 0, first_block_y_ = 0, blocks_per_side_ = 0;  // truth::SampleBlock grid
};

}  // namespace fvss::pipeline
