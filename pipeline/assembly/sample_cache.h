// The build's scratch copy of the finest sample grid: the surface is resampled once, in row
// strips on every worker, into a raw float file (DB/.fvss-build/samples.f32), and every tile
// of every level reads its samples from there. So the sources are read in windows exactly
// once, a sample has one value for every tile that covers it (shared borders start from the
// same numbers), and coarse tiles stream their samples from disk without holding them.
// Reads use pread(), never mmap(): touched pages of a mapping would count as the process's
// memory, the page cache does not.
// In a distributed build the file is on the output's shared filesystem: rank 0 creates it,
// every rank resamples the strips it is handed and writes them in place, and every rank reads
// it once all are written (each writer closes before, each reader opens after: NFS's
// close-to-open rule makes the others' writes visible).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/common/cluster.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"
#include "pipeline/plan/tile_coverage.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

struct HeightRange {
  double min_m = 0;
  double max_m = 0;
};

class SampleCache final : public SampleGrid {
 public:
  // Resamples `surface` on the plan's grid into a new file at `path` (replacing any), using the
  // pool's workers of every rank; `on_strips` reports progress in strips done. Notes on the way
  // which finest tiles a source covers: those with a covered post strictly inside them (a tile
  // touched only along its edge has no data area).
  static Result<SampleCache> create(const ElevationSurface& surface, const QuadtreePlan& plan,
                                    const std::string& path, Cluster& cluster, WorkerPool& pool,
                                    const std::function<void(std::int64_t strips_done)>& on_strips);
  static std::int64_t strip_count(const QuadtreePlan& plan);
  SampleCache(SampleCache&& other) noexcept;
  SampleCache& operator=(SampleCache&&) = delete;
  ~SampleCache() override;

  Status read(SampleBlock& block) const override;
  const HeightRange& height_range() const { return range_; }
  const std::shared_ptr<const TileCoverage>& coverage() const { return coverage_; }
  // Per finest tile, the digest of its samples (input_digests.h), row-major from the south.
  const std::vector<std::uint64_t>& tile_digests() const { return digests_; }

 private:
  SampleCache(int fd, std::int64_t columns, std::int64_t rows) : fd_(fd), columns_(columns), rows_(rows) {}
  int fd_ = -1;
  std::int64_t columns_ = 0;
  std::int64_t rows_ = 0;
  HeightRange range_;
  std::shared_ptr<const TileCoverage> coverage_;
  std::vector<std::uint64_t> digests_;
};

}  // namespace fvss::pipeline
