#include "pipeline/assembly/tile_inputs.h"

#include <algorithm>

#include "pipeline/mesh/row_scan.h"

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
// Cell (ci, cj) owns the samples ci p <= u < (ci + 1) p, cj p <= v < (cj + 1) p.
Status stream_cells(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row, TileInputs& in,
                    std::vector<mesh::Sample>& high, std::vector<mesh::Sample>& low) {
  const std::int32_t p = in.stride, cells = in.posts - 1, width = in.size + 1;
  const double inv_p = 1.0 / p;  // exact: p is a power of two
  in.west_m.resize(static_cast<std::size_t>(width));
  in.east_m.resize(static_cast<std::size_t>(width));
  in.cells.stride = p;
  in.cells.cells = cells;
  in.cells.above_m.assign(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells), 0.0);
  in.cells.below_m.assign(in.cells.above_m.size(), 0.0);
  high.assign(in.cells.above_m.size(), {-1, -1, 0});
  low.assign(in.cells.above_m.size(), {-1, -1, 0});
  const std::int32_t strip_rows = static_cast<std::int32_t>(std::max<std::int64_t>(1, kStripFloats / width));
  SampleBlock block{first_column, first_row, width, 0, {}};
  for (std::int32_t v0 = 0; v0 < width; v0 += strip_rows) {
    // The block's buffer is kept from strip to strip (not zeroed and refilled each time).
    block.first_row = first_row + v0;
    block.rows = std::min(strip_rows, width - v0);
    if (Status s = grid.read(block); !s) return s;
    for (std::int32_t r = 0; r < block.rows; ++r) {
      const std::int32_t v = v0 + r;
      const float* row = block.heights_m.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
      in.west_m[static_cast<std::size_t>(v)] = row[0];
      in.east_m[static_cast<std::size_t>(v)] = row[in.size];
      if (v == 0 || v == in.size) continue;
      const std::int32_t cj = v / p;
      const double fv = static_cast<double>(v - cj * p) * inv_p;
      for (std::int32_t ci = 0; ci < cells; ++ci) {
        const double z00 = in.post(ci, cj), z10 = in.post(ci + 1, cj);
        const double z01 = in.post(ci, cj + 1), z11 = in.post(ci + 1, cj + 1);
        const double zs = z00 + (z01 - z00) * fv, zn = z10 + (z11 - z10) * fv;
        const std::int32_t u0 = std::max(ci * p, 1), u1 = std::min(ci * p + p - 1, in.size - 1);
        const std::size_t k = static_cast<std::size_t>(cj) * static_cast<std::size_t>(cells) + static_cast<std::size_t>(ci);
        const mesh::RowExtremes e = mesh::extremes_in_row(row + u0, u1 - u0 + 1, u0 - ci * p, inv_p, zs, zn - zs,
                                                          in.cells.above_m[k], in.cells.below_m[k]);
        if (e.above_at >= 0) {
          in.cells.above_m[k] = e.above;
          high[k] = {static_cast<std::int32_t>(u0 + e.above_at), v, row[u0 + e.above_at]};
        }
        if (e.below_at >= 0) {
          in.cells.below_m[k] = e.below;
          low[k] = {static_cast<std::int32_t>(u0 + e.below_at), v, row[u0 + e.below_at]};
        }
      }
    }
  }
  return Ok{};
}

// One candidate per cell whose samples depart from its posts by more than the threshold: the
// larger of its two departures (both would double the candidates for a few percent fewer
// verification rounds).
void choose_cell_extremes(double threshold, const std::vector<mesh::Sample>& high, const std::vector<mesh::Sample>& low,
                          TileInputs& in) {
  for (std::size_t k = 0; k < in.cells.above_m.size(); ++k) {
    const double above = in.cells.above_m[k], below = in.cells.below_m[k];
    if (std::max(above, below) <= threshold) continue;
    if (high[k].u >= 0 && above >= below) in.cell_extremes.push_back(high[k]);
    else if (low[k].u >= 0) in.cell_extremes.push_back(low[k]);
  }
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
  std::vector<mesh::Sample> high, low;
  if (Status s = stream_cells(grid, first_column, first_row, in, high, low); !s) return s.take_error();
  choose_cell_extremes(candidate_threshold_m, high, low, in);
  return in;
}

}  // namespace fvss::pipeline
