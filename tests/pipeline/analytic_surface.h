// Elevation surfaces defined by formulas, for tests that need exact knowledge of the terrain
// (and benchmarks that need any size): hills, ridges and fractal noise, sampled at any window.
#pragma once

#include <functional>
#include <string>

#include "pipeline/surface/elevation_surface.h"

namespace fvss::test {

class AnalyticSurface final : public pipeline::ElevationSurface {
 public:
  using HeightFn = std::function<double(double x_m, double y_m)>;
  // Data over [0, width_m] x [0, height_m] at `spacing_m`; beyond it the height is held at the
  // nearest data point, as the ElevationSurface contract says. The declared height range is
  // that of the native grid; builds must only sample that grid (or held values beyond it).
  AnalyticSurface(double width_m, double height_m, double spacing_m, HeightFn height);
  const pipeline::SurfaceInfo& info() const override { return info_; }
  Result<pipeline::HeightGrid> sample(const pipeline::GridWindow& window) const override;

 private:
  pipeline::SurfaceInfo info_;
  HeightFn height_;
};

// Smooth hills plus a sharp ridge plus deterministic value noise of `roughness_m` amplitude:
// rough enough that meshes need many vertices, smooth enough to compress.
AnalyticSurface::HeightFn rugged_terrain(double relief_m, double roughness_m, std::uint32_t seed);

}  // namespace fvss::test
