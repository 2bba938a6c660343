// How one source raster sits on the Earth and what its numbers mean, after the rules that make
// real files usable:
// - CRS: the one the file declares; a file that declares none is refused unless the user names
//   one (--source-crs), which then applies to every such file (a declared CRS always wins).
// - Global grids (ETOPO5): a geographic raster whose columns cover 360 degrees to within half
//   a column has its column step snapped to exactly 360/columns, keeping the first column's
//   centre. ETOPO5 stores 0.0833341 instead of 1/12 degree, which would misplace Shenyang
//   (column 1440) by 0.0011 degree (about 100 m); after the rule the file agrees exactly with
//   the 1/12-degree crops made from it. Such a grid wraps in longitude (0..360 or -180..180).
// - Vertical: band scale and offset, then the declared unit, to metres (vertical_units.h).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "formats/result.h"

class GDALDataset;

namespace fvss::pipeline {

struct SourceGeoref {
  std::string path;
  std::string driver;
  int width_px = 0;
  int height_px = 0;
  std::array<double, 6> geotransform{};  // GDAL order, pixel corners, after the global-grid rule
  std::string crs_wkt;
  bool crs_assigned = false;        // true when --source-crs supplied it
  bool geographic = false;          // degrees of longitude/latitude (x = longitude)
  bool wraps_longitude = false;     // columns span 360 degrees
  double band_scale = 1.0, band_offset = 0.0;
  double metres_per_unit = 1.0;
  std::optional<double> nodata;
  std::size_t block_bytes = 0;      // one GDAL block of band 1 as float (whole raster for USGS DEM)
  std::string correction;           // what the global-grid rule changed, empty when nothing

  double to_metres(double raw) const { return (raw * band_scale + band_offset) * metres_per_unit; }
};

Result<SourceGeoref> describe_source(GDALDataset& ds, const std::string& path, const std::string& source_crs);

// The global-grid rule on its own (exposed for tests): returns the corrected geotransform of a
// geographic raster `columns` wide, and whether its longitudes wrap.
std::array<double, 6> snap_global_columns(const std::array<double, 6>& gt, int columns, bool* wraps);

}  // namespace fvss::pipeline
