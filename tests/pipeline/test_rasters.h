// Small rasters made with GDAL inside a test, for the cases no real file shows on its own:
// a DEM in feet, exact overlaps, voids where we want them, no-data everywhere.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fvss::test {

struct RasterSpec {
  std::string driver = "GTiff";
  int width = 64, height = 64;
  std::array<double, 6> geotransform{500000.0, 30.0, 0.0, 4600000.0, 0.0, -30.0};
  std::string crs = "EPSG:32651";  // WGS 84 / UTM 51N (Shenyang's zone); empty: none declared
  std::string unit;                // band unit type ("ft", "m", ...)
  std::optional<double> nodata;
  bool int16 = false;
};

// Writes a raster whose sample (col, row) is value(col, row) (row 0 the first, northern row).
void write_raster(const std::string& path, const RasterSpec& spec, const std::function<double(int, int)>& value);

// Band 1 of a raster as GDAL reads it (no unit conversion), row-major from `row0`.
std::vector<float> read_samples(const std::string& path, int col0, int row0, int width, int height);

// A fresh DEM made by GDAL's own tools (gdal_translate/gdalwarp options as on their command
// line), so tests can produce DTED, SRTM-style or feet files from real data.
void gdal_translate(const std::string& in, const std::string& out, const std::vector<std::string>& args);

}  // namespace fvss::test
