// The finest sample grid of a plan, read straight from an elevation surface (no cache): what
// check re-measures against. Same clamping rule as the build's cache (sample_cache.h), so
// the two agree wherever the sources are unchanged.
#pragma once

#include "pipeline/ingest/elevation_surface.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/sample_grid.h"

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
