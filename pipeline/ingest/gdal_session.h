// GDAL set up once per process the way the pipeline needs it: all drivers registered, no
// .aux.xml side files written next to (possibly read-only) sources, and GDAL's own messages
// captured so a failure becomes one line of ours instead of a stream on stderr.
#pragma once

#include <string>

namespace fvss::pipeline {

void ensure_gdal_ready();

// The last error GDAL raised on this thread since the previous call, or an empty string.
std::string take_gdal_error();

}  // namespace fvss::pipeline
