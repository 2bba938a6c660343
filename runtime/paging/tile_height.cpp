#include "runtime/paging/tile_height.h"

#include <algorithm>
#include <cstdint>

namespace fvss::paging {

std::optional<double> tile_height_at(const formats::Tile& tile, double x_m, double y_m) {
  // Work in finest-sample units from the tile's corner, where vertices sit on integers.
  const double u = (x_m - tile.origin_x_m) / tile.sample_spacing_m;
  const double v = (y_m - tile.origin_y_m) / tile.sample_spacing_m;
  const auto& vertices = tile.mesh.vertices;
  const auto& indices = tile.mesh.indices;
  // A point on a shared edge is inside both triangles; the tolerance keeps it from falling through.
  constexpr double kEdgeTolerance = 1e-9;
  for (std::uint32_t t = 0; t + 2 < tile.mesh.surface_index_count; t += 3) {
    const formats::MeshVertex& a = vertices[indices[t]];
    const formats::MeshVertex& b = vertices[indices[t + 1]];
    const formats::MeshVertex& c = vertices[indices[t + 2]];
    const double ax = a.u, ay = a.v, bx = b.u, by = b.v, cx = c.u, cy = c.v;
    if (u < std::min({ax, bx, cx}) - kEdgeTolerance || u > std::max({ax, bx, cx}) + kEdgeTolerance ||
        v < std::min({ay, by, cy}) - kEdgeTolerance || v > std::max({ay, by, cy}) + kEdgeTolerance)
      continue;
    const double area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    if (area == 0) continue;
    const double wb = ((u - ax) * (cy - ay) - (cx - ax) * (v - ay)) / area;
    const double wc = ((bx - ax) * (v - ay) - (u - ax) * (by - ay)) / area;
    const double wa = 1 - wb - wc;
    if (wa < -kEdgeTolerance || wb < -kEdgeTolerance || wc < -kEdgeTolerance) continue;
    const double q = wa * a.height_q + wb * b.height_q + wc * c.height_q;
    return tile.mesh.height_offset_m + q * tile.mesh.height_step_m;
  }
  return std::nullopt;
}

}  // namespace fvss::paging
