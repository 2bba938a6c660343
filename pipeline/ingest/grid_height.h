// The bilinear surface through a HeightGrid's posts: the one height between posts that the
// textures (shading, slope tint) and the culture rules (slope, elevation) both read.
#pragma once

#include <algorithm>

#include "pipeline/ingest/elevation_surface.h"

namespace fvss::pipeline {

// Height (m) at a frame point; points beyond the grid are held at its edge.
inline double grid_height(const HeightGrid& grid, double x_m, double y_m) {
  const GridWindow& w = grid.window;
  const double u = std::clamp((x_m - w.min_x_m) / w.spacing_m, 0.0, w.columns - 1.0);
  const double v = std::clamp((y_m - w.min_y_m) / w.spacing_m, 0.0, w.rows - 1.0);
  const int i = std::min(static_cast<int>(u), w.columns - 2), j = std::min(static_cast<int>(v), w.rows - 2);
  const double fu = u - i, fv = v - j;
  const double south = grid.at(i, j) + fu * (grid.at(i + 1, j) - grid.at(i, j));
  const double north = grid.at(i, j + 1) + fu * (grid.at(i + 1, j + 1) - grid.at(i, j + 1));
  return south + fv * (north - south);
}

}  // namespace fvss::pipeline
