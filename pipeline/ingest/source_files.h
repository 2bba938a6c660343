// What the user named as inputs, as a list of files: a file stays itself, a directory gives
// every raster GDAL identifies below it (recursively), a glob pattern its matches. Directories
// and globs are sorted by path so the order (which breaks mosaic ties) never depends on the
// file system; a file named twice is kept once, at its first place.
#pragma once

#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::pipeline {

Result<std::vector<std::string>> expand_inputs(const std::vector<std::string>& inputs);

}  // namespace fvss::pipeline
