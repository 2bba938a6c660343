// GDAL set up once per process the way the pipeline needs it: all drivers registered, no
// .aux.xml side files written next to (possibly read-only) sources, a bounded block cache (the
// build must stay under 512 MiB whatever the input: GDAL's default cache is 5% of RAM), and
// GDAL's own messages captured so a failure becomes one line of ours instead of a stream on stderr.
#pragma once

#include <memory>
#include <string>

#include "formats/result.h"

class GDALDataset;

namespace fvss::pipeline {

// GDAL's block cache when the user has not set GDAL_CACHEMAX: enough for the working set of two
// workers' windows, small against the build's memory budget.
inline constexpr long long kGdalCacheBytes = 96ll << 20;

void ensure_gdal_ready();

// The last error GDAL raised on this thread since the previous call, or an empty string.
std::string take_gdal_error();

struct DatasetCloser {
  void operator()(GDALDataset* ds) const;
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Opens an elevation raster read-only: fails with one line when the file is missing, is not a
// raster GDAL reads, or has no band.
Result<DatasetPtr> open_raster(const std::string& path);

}  // namespace fvss::pipeline
