// DTED output: the 1 x 1 degree cells of MIL-PRF-89020B a region covers, each resampled from a
// source VRT and written by GDAL's DTED writer (which accepts only a cell's exact grid).
#pragma once

#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/common/atomic_output.h"
#include "pipeline/ingest/dem_convert.h"
#include "pipeline/ingest/source_vrt.h"

namespace fvss::pipeline {

// Posts per side of a cell's latitude lines: 121, 1201, 3601 for levels 0, 1, 2.
int dted_rows(int level);
// Longitude posts of a cell whose southern edge is `south_deg` (fewer towards the poles).
int dted_columns(int level, int south_deg);

// DTED level for a .ded output: the coarsest whose spacing (30", 3", 1") is not coarser than
// the source's.
int dted_level_for(const SourceGeoref& source);

Result<std::vector<std::string>> write_dted_cells(SourceVrt& src, const ConvertOptions& options, int level,
                                                  AtomicOutputs& outputs);

}  // namespace fvss::pipeline
