// Inputs of the pipeline benchmarks, generated in the bench scratch directory (never
// committed) on first use and reused after:
//  - St Helens (../shared/data/dem/usgsdem/SainteHelens.dem) with its voids filled
//    (GDALFillNodata, as gdal_fillnodata) and resampled to 4096 x 4096 posts
//    (as `gdalwarp -r cubic -ot Float32 -ts 4096 4096`);
//  - a synthetic N x N DEM (GeoTIFF, UTM zone 10N, 30 m posts) of the tests' rugged terrain.
#pragma once

#include <string>

#include "formats/result.h"

namespace fvss::bench {

std::string scratch_dir();
Result<std::string> saint_helens_source();
Result<std::string> saint_helens_4096();
Result<std::string> synthetic_dem(int posts);

}  // namespace fvss::bench
