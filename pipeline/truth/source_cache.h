// The build's copy of the source samples (source_points.h) in the database frame, bucketed by
// finest tile: every sample is transformed once and then read by the tiles of every level that
// cover it, instead of each tile reading and transforming the source files again.
//
// On disk under the build state (DB/.fvss-build/points/), one file per row of finest tiles, so
// the rows are written in parallel and a tile reads only the rows it covers; removed with the
// build state. A sample is stored once, in the finest tile whose half-open square holds it
// (clamped into the grid); a tile's reader also looks one tile beyond each side, so a sample on
// a shared edge reaches both tiles.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/truth/source_points.h"

namespace fvss::pipeline::truth {

class SourceCache {
 public:
  // Reads and transforms every source sample of the plan's finest tile grid into `dir`.
  // `rows_done` is told how many rows of finest tiles are written, from any thread.
  static Result<std::unique_ptr<SourceCache>> create(const SourcePoints& points, const QuadtreePlan& plan,
                                                     const std::string& dir, WorkerPool& pool,
                                                     const std::function<void(std::int64_t)>& rows_done);

  // Calls `chunk` with the samples that lie in the tile's closed square (kEdgeSlackM) and in the
  // data box (beyond it a tile that hangs over the data's edge holds the posts' clamped edge,
  // not data), one row
  // of finest tiles at a time, in an order fixed by the plan. Thread-safe.
  using Chunk = std::function<Status(std::span<const SourcePoint>)>;
  // `margin_m` widens the square on every side (border samples of the neighbours' edges).
  Status for_each_in_tile(const formats::TileKey& key, const Chunk& chunk, double margin_m = 0) const;

 private:
  SourceCache(const QuadtreePlan& plan, std::string dir) : plan_(plan), dir_(std::move(dir)) {}
  std::string row_file(std::int64_t row) const;

  const QuadtreePlan& plan_;
  std::string dir_;
};

}  // namespace fvss::pipeline::truth
