// The build's copy of the source samples (source_points.h) in the database frame, bucketed by
// finest tile: every sample is transformed once (SourcePoints::Placement::kInterpolated, within
// a micrometre of PROJ's own position) and then read by the tiles of every level that cover it,
// instead of each tile reading and transforming the source files again.
//
// On disk under the build state (DB/.fvss-build/points/), one file per row of finest tiles, so
// the rows are written in parallel and a tile reads only the rows it covers; removed with the
// build state. A sample is stored once, in the finest tile whose half-open square holds it
// (clamped into the grid), those within two lattice units of that square's edges first (the
// band); a tile's reader also reads the bands of the finest tiles around it, so a sample on a
// shared edge reaches both tiles, without reading the neighbours whole.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/common/cluster.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/truth/source_points.h"

namespace fvss::pipeline::truth {

// The samples of one block of kBlockPosts x kBlockPosts finest post intervals, summarised: a
// plane fitted to them (least squares) and the largest vertical distance of any of them from
// it. Whatever surface S lies within D of the plane over the block's square is within
// D + residual_m of every sample in it: how coarse tiles prove most of their area within budget
// without touching the samples (pipeline/assembly/tile_truth.h).
inline constexpr int kBlockPosts = 8;
inline constexpr int kBlocksPerTile = kTileIntervals / kBlockPosts;  // per finest tile side
struct SampleBlock {
  std::uint32_t samples = 0;
  double z_m = 0;               // the plane at the block's centre
  double dz_dx = 0, dz_dy = 0;  // its slopes, per metre east and north
  double residual_m = 0;        // max |z - plane| over the block's samples
};

class SourceCache {
 public:
  // Reads and transforms every source sample of the plan's finest tile grid into `dir`, the
  // rows of finest tiles handed out over every rank's pool (in a distributed build `dir` is on
  // the output's shared filesystem; each row file is closed by its writer before any rank
  // reads it, and the block summaries are united over the ranks). `rows_done` is told how many
  // rows of finest tiles are written, from any thread of the root.
  static Result<std::unique_ptr<SourceCache>> create(const SourcePoints& points, const QuadtreePlan& plan,
                                                     const std::string& dir, Cluster& cluster, WorkerPool& pool,
                                                     const std::function<void(std::int64_t)>& rows_done);

  // Calls `chunk` with the samples that lie in the tile's closed square (kEdgeSlackM) and in the
  // data box (beyond it a tile that hangs over the data's edge holds the posts' clamped edge,
  // not data), one row
  // of finest tiles at a time, in an order fixed by the plan. Thread-safe.
  using Chunk = std::function<Status(std::span<const SourcePoint>)>;
  // `margin_m` widens the square on every side (border samples of the neighbours' edges).
  // `wanted`, when given, says which of the tile's own finest tiles (column, row of the finest
  // grid) to read; the neighbours' around it are read whatever it says.
  using TileFilter = std::function<bool(std::int64_t column, std::int64_t row)>;
  Status for_each_in_tile(const formats::TileKey& key, const Chunk& chunk, double margin_m = 0,
                          const TileFilter& wanted = {}) const;

  // Blocks on the grid of the plan's origin, kBlocksPerTile per finest tile side. A sample
  // belongs to the block whose half-open square holds it (clamped into the grid, like tiles).
  double block_size_m() const { return block_m_; }
  std::int64_t block_columns() const { return block_columns_; }
  std::int64_t block_of(double x_m, double y_m) const;  // column + row * block_columns()
  std::int64_t block_rows() const { return block_rows_; }
  const SampleBlock& block(std::int64_t index) const { return blocks_[static_cast<std::size_t>(index)]; }
  // Per finest tile (row-major from the south), a digest of the samples stored in it: what an
  // update compares besides the posts (pipeline/assembly/input_digests.h).
  const std::vector<std::uint64_t>& tile_digests() const { return digests_; }

 private:
  SourceCache(const QuadtreePlan& plan, std::string dir);
  std::string row_file(std::int64_t row) const;
  void summarise(std::span<const SourcePoint> points);  // into blocks_, one finest tile's samples
  void unite_blocks(Cluster& cluster);  // each block was summarised by one rank, zero elsewhere

  const QuadtreePlan& plan_;
  std::string dir_;
  double block_m_ = 0;
  std::int64_t block_columns_ = 0, block_rows_ = 0;
  double band_m_ = 0;  // a finest tile's edge band: two lattice units (the edge samples' margin is one)
  std::vector<std::uint64_t> digests_;
  std::vector<SampleBlock> blocks_;  // each row of finest tiles writes only its own
};

}  // namespace fvss::pipeline::truth
