#include "pipeline/check/surface_grid.h"

#include <algorithm>

namespace fvss::pipeline {

Status SurfaceSampleGrid::read(SampleBlock& block) const {
  auto clamp_c = [&](std::int64_t c) { return std::clamp<std::int64_t>(c, 0, plan_.grid_columns - 1); };
  auto clamp_r = [&](std::int64_t r) { return std::clamp<std::int64_t>(r, 0, plan_.grid_rows - 1); };
  const std::int64_t c0 = clamp_c(block.first_column), c1 = clamp_c(block.first_column + block.columns - 1);
  const std::int64_t r0 = clamp_r(block.first_row), r1 = clamp_r(block.first_row + block.rows - 1);
  const GridWindow window{plan_.origin_x_m + static_cast<double>(c0) * plan_.spacing_m,
                          plan_.origin_y_m + static_cast<double>(r0) * plan_.spacing_m, plan_.spacing_m,
                          static_cast<int>(c1 - c0 + 1), static_cast<int>(r1 - r0 + 1)};
  auto grid = surface_.sample(window);
  if (!grid) return grid.take_error();
  block.heights_m.resize(static_cast<std::size_t>(block.columns) * static_cast<std::size_t>(block.rows));
  for (int r = 0; r < block.rows; ++r) {
    const int gr = static_cast<int>(clamp_r(block.first_row + r) - r0);
    for (int c = 0; c < block.columns; ++c) {
      const int gc = static_cast<int>(clamp_c(block.first_column + c) - c0);
      block.heights_m[static_cast<std::size_t>(r) * static_cast<std::size_t>(block.columns) + static_cast<std::size_t>(c)] =
          grid->at(gc, gr);
    }
  }
  return Ok{};
}

}  // namespace fvss::pipeline
