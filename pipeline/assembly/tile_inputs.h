// What a tile's mesher starts from, read from the finest sample grid without ever holding the
// tile's full-resolution window (a level-0 tile of a 8193^2 input covers 67 M samples):
//  - its posts (every stride-th sample) with a one-post margin, for candidates and normals;
//  - its four border lines at full resolution, for the locked border polylines;
//  - for coarse tiles (stride > 1), per post cell how far its samples depart above and below
//    the bilinear surface of the cell's corner posts (what lets the verification skip cells
//    that cannot be over budget, tile_verifier.h), and the sample farthest from it when that
//    is farther than `candidate_threshold_m`: the likeliest place where the fine data escapes
//    a coarse mesh. One streaming pass of row strips (about 1 MiB). Cells that the posts
//    already describe that well add no candidate (the verification still sees every sample).
#pragma once

#include <cstdint>
#include <vector>

#include "formats/result.h"
#include "pipeline/mesh/greedy_mesher.h"
#include "pipeline/mesh/tile_verifier.h"
#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline {

struct TileInputs {
  std::int32_t size = 0;    // finest samples per side minus one
  std::int32_t stride = 1;  // finest samples per post
  std::int32_t posts = 0;   // posts per side (size / stride + 1)
  // (posts + 2)^2 samples, row-major from the south: post (i, j), i, j in -1..posts, at
  // index (j + 1) * (posts + 2) + (i + 1).
  std::vector<float> posts_with_margin_m;
  std::vector<float> south_m, north_m, west_m, east_m;  // size + 1 samples each, west to east / south to north
  std::vector<mesh::Sample> cell_extremes;
  mesh::CellDeviations cells;  // empty at stride 1

  float post(std::int32_t i, std::int32_t j) const {
    return posts_with_margin_m[static_cast<std::size_t>(j + 1) * static_cast<std::size_t>(posts + 2) +
                               static_cast<std::size_t>(i + 1)];
  }
  mesh::Candidates candidates() const;
};

Result<TileInputs> read_tile_inputs(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row,
                                    std::int32_t size, std::int32_t stride, double candidate_threshold_m);

}  // namespace fvss::pipeline
