// Reads the vector features of pipeline/features/feature_set.h from a file OGR reads, into the
// database frame. Every feature is checked as it is read, so that the mesher later meets only
// sound input; a bad file is one line naming the file, the feature and what is wrong:
//  - no coordinate reference system (and no `crs` given), or one PROJ cannot use;
//  - an unknown or missing fvss_class, a geometry of the wrong kind for its class, an invalid
//    polygon (a self-intersecting ring, a hole outside its shell: OGR's validity test), a ring
//    of fewer than 3 points or of no area;
//  - properties that are not numbers where numbers are needed, or out of range (a runway profile
//    of fewer than two points, a width that is not positive, an elevation beyond -500..9000 m);
//  - no feature at all.
#pragma once

#include <optional>
#include <string>

#include "formats/manifest.h"
#include "formats/result.h"
#include "pipeline/features/feature_set.h"

namespace fvss::pipeline {

// `crs`: the file's CRS as the user typed it (any CRS GDAL understands), overriding the file's
// own; required when the file has none.
Result<FeatureSet> read_features(const std::string& path, const std::optional<std::string>& crs,
                                 const formats::Frame& frame);

}  // namespace fvss::pipeline
