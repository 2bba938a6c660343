#include "pipeline/build/tile_inputs.h"

#include <algorithm>

namespace fvss::pipeline {
namespace {

constexpr std::int64_t kStripFloats = 1 << 18;  // 1 MiB of samples per streamed strip

Status read_post_rows(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row, TileInputs& in) {
  const std::int32_t p = in.stride, n = in.posts;
  in.posts_with_margin_m.resize(static_cast<std::size_t>(n + 2) * static_cast<std::size_t>(n + 2));
  SampleBlock row{first_column - p, 0, in.size + 2 * p + 1, 1, {}};
  for (std::int32_t j = -1; j <= n; ++j) {
    row.first_row = first_row + static_cast<std::int64_t>(j) * p;
    if (Status s = grid.read(row); !s) return s;
    float* out = in.posts_with_margin_m.data() + static_cast<std::size_t>(j + 1) * static_cast<std::size_t>(n + 2);
    for (std::int32_t i = -1; i <= n; ++i) out[i + 1] = row.heights_m[static_cast<std::size_t>((i + 1) * p)];
    if (j == 0) in.south_m.assign(row.heights_m.begin() + p, row.heights_m.end() - p);
    if (j == n - 1) in.north_m.assign(row.heights_m.begin() + p, row.heights_m.end() - p);
  }
  return Ok{};
}

// West and east columns, and per cell the samples farthest above and below the bilinear
// surface of the cell's corner posts (tile borders excluded: they are the polylines' business).
Status stream_cells(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row, double threshold,
                    TileInputs& in) {
  const std::int32_t p = in.stride, cells = in.posts - 1, width = in.size + 1;
  in.west_m.resize(static_cast<std::size_t>(width));
  in.east_m.resize(static_cast<std::size_t>(width));
  struct Extremes {
    float above = 0, below = 0;
    mesh::Sample high{-1, -1, 0}, low{-1, -1, 0};
  };
  std::vector<Extremes> ext(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  const std::int32_t strip_rows = static_cast<std::int32_t>(std::max<std::int64_t>(1, kStripFloats / width));
  SampleBlock block;
  for (std::int32_t v0 = 0; v0 < width; v0 += strip_rows) {
    block = {first_column, first_row + v0, width, std::min(strip_rows, width - v0), {}};
    if (Status s = grid.read(block); !s) return s;
    for (std::int32_t r = 0; r < block.rows; ++r) {
      const std::int32_t v = v0 + r;
      const float* row = block.heights_m.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
      in.west_m[static_cast<std::size_t>(v)] = row[0];
      in.east_m[static_cast<std::size_t>(v)] = row[in.size];
      if (v == 0 || v == in.size) continue;
      const std::int32_t cj = std::min(v / p, cells - 1);
      const float fv = static_cast<float>(v - cj * p) / static_cast<float>(p);
      for (std::int32_t ci = 0; ci < cells; ++ci) {
        const float z00 = in.post(ci, cj), z10 = in.post(ci + 1, cj);
        const float z01 = in.post(ci, cj + 1), z11 = in.post(ci + 1, cj + 1);
        const float zs = z00 + (z01 - z00) * fv, zn = z10 + (z11 - z10) * fv;
        Extremes& e = ext[static_cast<std::size_t>(cj) * static_cast<std::size_t>(cells) + static_cast<std::size_t>(ci)];
        const std::int32_t u_end = std::min((ci + 1) * p, in.size - 1);
        for (std::int32_t u = std::max(ci * p, 1); u <= u_end; ++u) {
          const float d = row[u] - (zs + (zn - zs) * (static_cast<float>(u - ci * p) / static_cast<float>(p)));
          if (d > e.above) e = {d, e.below, {u, v, row[u]}, e.low};
          if (d < e.below) e = {e.above, d, e.high, {u, v, row[u]}};
        }
      }
    }
  }
  // One candidate per cell, the larger of the two departures: both would double the
  // candidates for a few percent fewer measurement passes (measured: slower overall).
  for (const Extremes& e : ext) {
    if (std::max(e.above, -e.below) <= threshold) continue;
    if (e.high.u >= 0 && e.above >= -e.below) in.cell_extremes.push_back(e.high);
    else if (e.low.u >= 0) in.cell_extremes.push_back(e.low);
  }
  return Ok{};
}

}  // namespace

mesh::Candidates TileInputs::candidates() const {
  mesh::Candidates c{size, stride, {}};
  c.post_heights_m.reserve(static_cast<std::size_t>(posts) * static_cast<std::size_t>(posts));
  for (std::int32_t j = 0; j < posts; ++j)
    for (std::int32_t i = 0; i < posts; ++i) c.post_heights_m.push_back(post(i, j));
  return c;
}

Result<TileInputs> read_tile_inputs(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row,
                                    std::int32_t size, std::int32_t stride, double candidate_threshold_m) {
  TileInputs in;
  in.size = size;
  in.stride = stride;
  in.posts = size / stride + 1;
  if (Status s = read_post_rows(grid, first_column, first_row, in); !s) return s.take_error();
  if (stride == 1) {
    for (std::int32_t v = 0; v <= size; ++v) {
      in.west_m.push_back(in.post(0, v));
      in.east_m.push_back(in.post(size, v));
    }
    return in;
  }
  if (Status s = stream_cells(grid, first_column, first_row, candidate_threshold_m, in); !s) return s.take_error();
  return in;
}

}  // namespace fvss::pipeline
