// Culture from a vector file (any OGR format: GeoJSON, Shapefile, GeoPackage, KML, ...):
// points become trees (or buildings when they say so), polygons become buildings fitted to
// their footprint (the minimum-area rectangle of the outer ring: centre, heading, length,
// width), every layer of the file. Attributes, all optional: "kind" ("tree" / "building"),
// "height" (m) or "levels" / "building:levels" (3 m a storey), "type" ("house", "apartment",
// "tower", "warehouse", "broadleaf", "conifer"). Features are reprojected from the CRS the file
// declares (or the one given) into the database frame.
#pragma once

#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "pipeline/culture/culture_placement.h"
#include "pipeline/texture/imagery_source.h"

namespace fvss::pipeline {

// A feature in the frame, its ground height still to be found.
struct VectorFeature {
  CultureModelId model;
  double x_m, y_m;
  float heading_rad;
  std::array<float, 3> scale;
  double half_length_m, half_width_m;  // of the footprint (0 for a point)
};

struct VectorCulture {
  std::vector<VectorFeature> features;  // inside the database extent
  std::size_t outside = 0;              // features dropped outside it
};

// `crs_override` empty: the file's own CRS, which it must declare. Fails with one line when the
// file is not a vector OGR reads, declares no CRS (and none is given), holds coordinates its
// CRS cannot hold (longitudes beyond 180: a projected file mislabelled as WGS 84), or has no
// feature inside the database.
Result<VectorCulture> read_vector_culture(const std::string& path, const std::string& crs_override,
                                          const formats::Frame& frame, const FrameExtent& database);

// The features whose point lies in the tile, standing on `ground` (lowest under the footprint).
std::vector<PlacedInstance> vector_instances_in_tile(const VectorCulture& culture, const TileFootprint& tile,
                                                     const GroundHeight& ground);

}  // namespace fvss::pipeline
