// The finest sample grid of a plan, read straight from an elevation surface (no cache): what
// check re-measures against. Same clamping rule as the build's cache (sample_cache.h), so
// the two agree wherever the sources are unchanged.
#pragma once

#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

class SurfaceSampleGrid final : public SampleGrid {
 public:
  SurfaceSampleGrid(const ElevationSurface& surface, const QuadtreePlan& plan) : surface_(surface), plan_(plan) {}
  Status read(SampleBlock& block) const override;

 private:
  const ElevationSurface& surface_;
  const QuadtreePlan& plan_;
};

}  // namespace fvss::pipeline
