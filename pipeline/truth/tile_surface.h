// A decoded tile's surface as a function of frame position: the triangles a client draws
// (skirts excluded), with every vertex where formats/vertex_attributes.h says it is. Used to
// measure the surface against samples that lie anywhere, not only on the tile's grid.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "formats/tile.h"

namespace fvss::pipeline::truth {

class TileSurface {
 public:
  explicit TileSurface(const formats::Tile& tile);

  // Height (m) of the surface at a frame point, or nullopt when no surface triangle holds it
  // (beyond the tile's square). A point on an edge takes the first triangle that holds it; the
  // triangles that share the edge agree there up to rounding.
  std::optional<double> height_at(double x_m, double y_m) const;

 private:
  struct Corner {
    double x = 0, y = 0, z = 0;  // tile-local metres
  };
  std::optional<double> in_triangle(std::uint32_t t, double x, double y) const;

  double origin_x_m_ = 0, origin_y_m_ = 0, size_m_ = 0;
  std::vector<Corner> corners_;          // 3 per surface triangle
  int buckets_ = 1;                      // buckets_ x buckets_ cells over the tile's square
  std::vector<std::uint32_t> start_;     // triangles of bucket b: ids_[start_[b] .. start_[b + 1])
  std::vector<std::uint32_t> ids_;
};

}  // namespace fvss::pipeline::truth
