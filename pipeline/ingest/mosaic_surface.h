// The ElevationSurface the build sees: the prepared sources in priority order (finest first),
// combined post by post by the mosaic rule of open_surface.h.
#pragma once

#include <memory>
#include <vector>

#include "pipeline/ingest/source_sampler.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

// Windows beyond this many posts are refused: 2^26 floats are 256 MiB, half the build's budget.
inline constexpr long long kMaxWindowPosts = 1LL << 26;

class MosaicSurface final : public ElevationSurface {
 public:
  MosaicSurface(SurfaceInfo info, std::vector<std::unique_ptr<SourceSampler>> by_priority)
      : info_(std::move(info)), sources_(std::move(by_priority)) {}
  const SurfaceInfo& info() const override { return info_; }
  Result<HeightGrid> sample(const GridWindow& window) const override;
  Result<HeightGrid> sample_covered(const GridWindow& window, std::vector<std::uint8_t>& covered) const override;

 private:
  Result<HeightGrid> combine(const GridWindow& window, std::vector<std::uint8_t>* covered) const;

  SurfaceInfo info_;
  std::vector<std::unique_ptr<SourceSampler>> sources_;
};

}  // namespace fvss::pipeline
