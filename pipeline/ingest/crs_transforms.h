// The coordinate transformations one build needs, each searched for once.
//
// Creating an OGR transformation makes PROJ search its database for the best operation between
// the two CRSs: 15-60 ms a pair on this machine (NAD27 sources, which have datum shift
// candidates, are the slow end), and a build used to do it a dozen times before any tile could
// start. A clone of a found transformation costs under a millisecond and is the very same
// operation, so every user gets a clone of the first one made for its pair; the reverse pair is
// that operation inverted (the same databases came out byte for byte either way: St Helens in
// NAD27, Olinda in UTM 25S, an SRTM tile, Luxembourg, the Shenyang crop).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include <ogr_spatialref.h>

#include "formats/result.h"

namespace fvss::pipeline {

class CrsTransforms {
 public:
  // A transformation owned by the caller (OGR transformations are not thread-safe: one per
  // thread). Not itself thread-safe: call it while planning, on one thread.
  Result<std::unique_ptr<OGRCoordinateTransformation>> between(const OGRSpatialReference& from,
                                                               const OGRSpatialReference& to);

 private:
  std::map<std::pair<std::string, std::string>, std::unique_ptr<OGRCoordinateTransformation>> found_;
};

// The key a CRS is known by here: its WKT plus the axis order its coordinates use; empty when
// the CRS has no WKT form (its transformations are then made afresh each time).
std::string crs_key(const OGRSpatialReference& srs);

}  // namespace fvss::pipeline
