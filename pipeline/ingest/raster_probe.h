// What a source elevation raster is, as GDAL sees it: size, georeferencing, units, no-data,
// and (on request) its exact elevation range. The first look the pipeline takes at an input.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

struct RasterProbe {
  std::string path;
  std::string driver;            // GDAL short name: "HFA", "USGSDEM", "netCDF", ...
  int width_px = 0;
  int height_px = 0;
  std::array<double, 6> geotransform{};  // GDAL order: x0, dx/dcol, dx/drow, y0, dy/dcol, dy/drow
  bool has_geotransform = false;
  std::string crs_wkt;           // empty when the file declares no CRS (ETOPO5)
  std::optional<double> nodata;  // band 1 no-data value, when declared
  std::string vertical_unit;     // band 1 unit type as declared ("m", "ft", "meters", or empty)
  std::string sample_type;       // GDAL data type name: "Int16", "Float32", ...
};

struct ElevationRange {
  double min = 0;
  double max = 0;
  long long valid_samples = 0;   // samples that are not no-data
};

Result<RasterProbe> probe_raster(const std::string& path);

// Exact minimum and maximum of band 1 over every valid sample, in the file's own units.
// Fails when every sample is no-data.
Result<ElevationRange> elevation_range(const std::string& path);

}  // namespace fvss::pipeline
