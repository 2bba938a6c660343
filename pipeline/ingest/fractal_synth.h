// Synthetic fractal DEMs of any size, for tests and scale benchmarks (fvss-db synth): a 4 x 4
// grid of random heights refined by the same mean-preserving fractal subdivision as the detail
// synthesis (fractal_detail.h) until its cells are the output's pixels. Written in blocks of
// 256 rows x 4096 columns, so memory does not grow with the size (a USGS DEM is the exception:
// GDAL's writer holds the whole grid as 16-bit integers, hence its smaller size limit).
// Georeferenced in the UTM zone of the chosen centre (Shenyang by default), heights in metres.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

inline constexpr int kMaxSynthSize = 100000;       // 10^10 samples, 40 GB as GeoTIFF
inline constexpr int kMaxSynthUsgsDemSize = 11585;  // 2 bytes a sample in memory: 256 MiB

struct SynthOptions {
  std::string output;
  std::string format;        // GTiff, HFA or USGSDEM; empty: from the extension (.tif .img .dem)
  int size = 0;              // samples per side
  std::uint64_t seed = 1;
  double spacing_m = 30.0;
  double centre_lat_deg = 41.8, centre_lon_deg = 123.4;
};

// The GDAL driver for an output name (".tif" -> GTiff, ...) or the explicit format; fails on
// anything else.
Result<std::string> synth_format(const SynthOptions& options);

Status write_synthetic_dem(const SynthOptions& options, const std::function<void(double done)>& progress);

}  // namespace fvss::pipeline
