// Rolling hills near Shenyang written as an ESRI ASCII grid (3 arc-second posts, EPSG:4326 by
// --source-crs): terrain that shades under the sun, has ground for a low route to hit and
// builds a small database in seconds. Shared by the viewer's and the measurement's tests.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace fvss::test {

// 450 +- 440 m: every hill below kHighestHill_m.
inline double hill_height_m(double lon_deg, double lat_deg) {
  const double x = (lon_deg - 123.4) * 83000, y = (lat_deg - 41.8) * 111000;
  return 450 + 260 * std::sin(x / 1700) * std::cos(y / 2300) + 120 * std::sin((x + y) / 900) +
         60 * std::cos((x - 2 * y) / 500);
}
constexpr double kHighestHill_m = 890;

struct HillsGrid {
  int columns = 0, rows = 0;
  double west_deg = 0, south_deg = 0;  // the grid's south-west corner
};

// Writes `grid` to dir/hills.asc (posts at cell centres) and returns its path.
inline std::filesystem::path write_hills_grid(const std::filesystem::path& dir, const HillsGrid& grid) {
  constexpr double kCell_deg = 1.0 / 1200;
  const std::filesystem::path path = dir / "hills.asc";
  std::ofstream out(path);
  out << "ncols " << grid.columns << "\nnrows " << grid.rows << "\nxllcorner " << grid.west_deg << "\nyllcorner "
      << grid.south_deg << "\ncellsize " << std::setprecision(12) << kCell_deg << "\nNODATA_value -9999\n"
      << std::fixed << std::setprecision(1);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.columns; ++c)
      out << (c ? " " : "")
          << hill_height_m(grid.west_deg + (c + 0.5) * kCell_deg, grid.south_deg + (grid.rows - 1 - r + 0.5) * kCell_deg);
    out << "\n";
  }
  return path;
}

}  // namespace fvss::test
