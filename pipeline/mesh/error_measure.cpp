#include "pipeline/mesh/error_measure.h"

#include <algorithm>
#include <cmath>

#include "pipeline/mesh/plane.h"

namespace fvss::pipeline::mesh {
namespace {

constexpr std::int64_t kStripFloats = 1 << 18;  // 1 MiB of samples per strip

}  // namespace

Result<MeshError> measure_mesh_error(const SampleGrid& grid, const TileSamples& tile,
                                     const std::vector<TinPoint>& points,
                                     const std::vector<std::int32_t>& triangles) {
  const std::size_t count = triangles.size() / 3;
  const std::int64_t width = tile.size + 1;
  const std::int64_t strip_rows = std::max<std::int64_t>(1, kStripFloats / width);
  const std::int64_t strips = (width + strip_rows - 1) / strip_rows;
  // Triangles by the strips their rows meet, so each strip visits only its own triangles.
  std::vector<std::vector<std::uint32_t>> by_strip(static_cast<std::size_t>(strips));
  std::vector<Plane> planes(count);
  for (std::size_t t = 0; t < count; ++t) {
    const TinPoint &a = points[triangles[3 * t]], &b = points[triangles[3 * t + 1]], &c = points[triangles[3 * t + 2]];
    planes[t] = plane_in_samples(a, b, c, tile.unit);
    const std::int64_t s0 = std::min({a.v, b.v, c.v}) / tile.unit / strip_rows;
    const std::int64_t s1 = (std::max({a.v, b.v, c.v}) + tile.unit - 1) / tile.unit / strip_rows;
    for (std::int64_t s = s0; s <= std::min(s1, strips - 1); ++s) by_strip[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(t));
  }
  MeshError result;
  result.triangle_error_m.assign(count, -1.0);
  result.triangle_worst.assign(count, Sample{});
  SampleBlock block;
  for (std::int64_t s = 0; s < strips; ++s) {
    block.first_column = tile.first_column;
    block.first_row = tile.first_row + s * strip_rows;
    block.columns = static_cast<int>(width);
    block.rows = static_cast<int>(std::min(strip_rows, width - s * strip_rows));
    if (Status st = grid.read(block); !st) return st.take_error();
    const std::int64_t v_lo = s * strip_rows, v_hi = v_lo + block.rows - 1;
    for (std::uint32_t t : by_strip[static_cast<std::size_t>(s)]) {
      const TinPoint &a = points[triangles[3 * t]], &b = points[triangles[3 * t + 1]], &c = points[triangles[3 * t + 2]];
      const Plane& plane = planes[t];
      double& worst = result.triangle_error_m[t];
      Sample& at = result.triangle_worst[t];
      for_each_sample_row(a, b, c, v_lo, v_hi, tile.unit, [&](std::int64_t v, std::int64_t lo, std::int64_t hi) {
        const float* row = block.heights_m.data() + static_cast<std::size_t>(v - v_lo) * static_cast<std::size_t>(width);
        const double base = plane.row_base(v);
        for (std::int64_t u = lo; u <= hi; ++u) {
          const double e = std::abs(static_cast<double>(row[u]) - plane.at_row(base, u));
          if (e > worst) {
            worst = e;
            at = {static_cast<std::int32_t>(u), static_cast<std::int32_t>(v), row[u]};
          }
        }
      });
    }
  }
  for (double e : result.triangle_error_m) result.max_error_m = std::max(result.max_error_m, e);
  return result;
}

}  // namespace fvss::pipeline::mesh
