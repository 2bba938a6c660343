// fvss-db convert IN OUT: the paper's chain (.img -> USGS .dem -> DTED .ded) and any step of it,
// with what each target format demands:
// - GeoTIFF (.tif), HFA (.img), netCDF (.nc): the source's own grid and CRS (cropped to --bounds),
//   heights as Float32 metres, voids -32767.
// - USGS DEM (.dem): 16-bit whole metres on a geographic (NAD27, WGS72, WGS84, NAD83) or UTM grid
//   whose posts lie on multiples of the spacing (GDAL's writer snaps profiles to that lattice);
//   any other source is first resampled (bilinear) onto such a grid, in WGS 84 geographic
//   coordinates at the source's resolution.
// - DTED (.dt0, .dt1, .dt2, and .ded, the paper's name, level chosen from the source resolution:
//   the coarsest of 30", 3", 1" not coarser than the source): 1 x 1 degree WGS 84 cells of
//   121/1201/3601 posts (fewer columns beyond 50 degrees of latitude, per MIL-PRF-89020B),
//   resampled bilinearly; a region over several cells writes one file per cell, named
//   OUT-STEM_e123n41.EXT; cells without any data are not written.
// Voids stay voids (-32767): filling them is the build's job. Every file is written under a
// temporary name and renamed at the end.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/ingest/open_surface.h"

namespace fvss::pipeline {

// More DTED cells than this in one conversion is a mistake (the whole globe is 64,800).
inline constexpr int kMaxDtedCells = 1024;

struct ConvertOptions {
  std::string input, output;
  std::optional<RegionBounds> bounds;
  std::string source_crs;
  int dted_level = -1;  // -1: from the extension (.dt0/1/2) or the source resolution (.ded)
};

// The files written, in the order written.
Result<std::vector<std::string>> convert_dem(const ConvertOptions& options);

}  // namespace fvss::pipeline
