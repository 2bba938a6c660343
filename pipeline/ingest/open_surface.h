// Opens the elevation surface of a build from the user's inputs and options: sources listed
// (files, directories, globs), described (CRS, units, no-data, global-grid rule), placed in the
// database frame (automatic local transverse Mercator or the user's), cropped to the region,
// scanned once (statistics, void-fill pyramid), and mosaicked.
//
// Mosaic rule: at every post the source with the finest native spacing that has real data
// there wins (spacings within 2^(1/40), about 1.7%, count as equal, and then the order given
// wins); where no source has real data the finest source covering the post gives its void-filled
// value; beyond every source the nearest one's edge is held (so tile borders stay continuous),
// but no tile is built wholly beyond every source (pipeline/plan/tile_coverage.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

// The region of interest, in a CRS GDAL knows ("EPSG:4326": west, south, east, north in
// degrees) or, with crs "frame", in the database frame's metres (then the frame must be given).
struct RegionBounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  std::string crs = "EPSG:4326";
};

// "W,S,E,N" as typed on a command line.
Result<RegionBounds> parse_bounds(const std::string& text, const std::string& crs);

struct DetailOptions {
  bool enabled = false;
  double spacing_m = 30.0;    // detail is synthesised down to cells no larger than this
  std::uint64_t seed = 1;
  double roughness = 0.2;     // see fractal_detail.h
};

struct SurfaceOptions {
  std::vector<std::string> inputs;      // files, directories, glob patterns
  std::optional<RegionBounds> bounds;   // default: the sources' own extent
  std::string source_crs;               // for sources that declare no CRS (ETOPO5): "EPSG:4326"
  std::string frame;                    // empty: automatic; else "LAT,LON" or a projected CRS in metres
  DetailOptions detail;
};

Result<std::unique_ptr<ElevationSurface>> open_surface(const SurfaceOptions& options);

}  // namespace fvss::pipeline
