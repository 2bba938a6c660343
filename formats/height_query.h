// Height of a decoded tile's surface mesh at a point: the ground under the FDM's gear and the
// runtime's terrain-following cameras. Exact on the mesh: the triangle containing the point,
// interpolated barycentrically from its vertices' quantised heights, so the aircraft touches
// what is drawn. Skirts are never hit.
//
// Build a TileHeightField once per tile (an acceleration grid of about two triangles per
// cell), then query from any thread; it keeps no reference to the Tile.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "formats/tile.h"

namespace fvss::formats {

struct GroundSample {
  double height_m = 0;
  // Unit normal of the triangle under the point, up (z > 0), frame axes x east, y north, z up.
  std::array<double, 3> normal{0, 0, 1};
};

class TileHeightField {
 public:
  // Precondition: check_tile(tile) is Ok (every decoded tile is).
  explicit TileHeightField(const Tile& tile);

  // In the database frame. nullopt outside the tile's square (its edges and corners are
  // inside) and where no surface triangle covers the point (a mesh with a hole).
  std::optional<double> height_at(double x_m, double y_m) const;
  std::optional<GroundSample> sample(double x_m, double y_m) const;
  // In metres east and north of the tile's south-west corner.
  std::optional<GroundSample> sample_local(double east_m, double north_m) const;

  bool contains(double x_m, double y_m) const;
  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  struct Corner {
    double u = 0, v = 0;  // finest-grid samples from the south-west corner (integers)
    double height_m = 0;
  };
  struct Hit {
    std::uint32_t triangle = 0;
    double w[3]{};  // barycentric weights, summing to 1
  };

  std::optional<Hit> locate(double u, double v) const;
  void build_grid();
  std::array<int, 4> cell_box(std::uint32_t triangle) const;  // u0, v0, u1, v1 cells of its bounds

  double origin_x_m_ = 0, origin_y_m_ = 0, sample_spacing_m_ = 1;
  double extent_ = 0;  // tile side in finest samples
  std::vector<Corner> corners_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;  // non-degenerate surface triangles
  int cells_per_side_ = 1;
  double cells_per_sample_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR: triangles of cell c are cell_triangles_[start[c]..start[c+1])
  std::vector<std::uint32_t> cell_triangles_;
};

}  // namespace fvss::formats
