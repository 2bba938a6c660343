// GDAL's warper onto an exact target grid (bilinear, voids -32767, bounded working memory), the
// one resampling step conversions need.
#pragma once

#include <string>

#include "formats/result.h"
#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {

struct TargetGrid {
  std::string crs_wkt;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // pixel corners
  int columns = 0, rows = 0;
};

// Warps `source` onto `grid` as Int16 or Float32; `path` empty makes an in-memory dataset.
Result<DatasetPtr> warp_to_grid(GDALDataset& source, const TargetGrid& grid, bool int16, const std::string& path);

}  // namespace fvss::pipeline
