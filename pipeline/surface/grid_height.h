// The bilinear surface through a HeightGrid's posts: the one height between posts that the
// textures (shading, slope tint) and the culture rules (slope, elevation) both read.
#pragma once

#include <algorithm>

#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

// Where a coordinate falls along one axis of the grid: the post below it and the fraction
// towards the next. Coordinates beyond the grid are held at its edge.
struct PostLerp {
  int post = 0;
  double fraction = 0;
};

inline PostLerp post_lerp(double coord_m, double min_m, double spacing_m, int posts) {
  const double u = std::clamp((coord_m - min_m) / spacing_m, 0.0, posts - 1.0);
  const int i = std::min(static_cast<int>(u), posts - 2);
  return {i, u - i};
}

// Height (m) at a point given by its two axes: a caller sampling a lattice computes each
// column's and row's PostLerp once.
inline double grid_height(const HeightGrid& grid, PostLerp column, PostLerp row) {
  const int i = column.post, j = row.post;
  const double fu = column.fraction, fv = row.fraction;
  const double south = grid.at(i, j) + fu * (grid.at(i + 1, j) - grid.at(i, j));
  const double north = grid.at(i, j + 1) + fu * (grid.at(i + 1, j + 1) - grid.at(i, j + 1));
  return south + fv * (north - south);
}

// Height (m) at a frame point.
inline double grid_height(const HeightGrid& grid, double x_m, double y_m) {
  const GridWindow& w = grid.window;
  return grid_height(grid, post_lerp(x_m, w.min_x_m, w.spacing_m, w.columns), post_lerp(y_m, w.min_y_m, w.spacing_m, w.rows));
}

}  // namespace fvss::pipeline
