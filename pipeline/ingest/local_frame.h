// The database frame: by default a transverse Mercator on WGS-84 centred on the region (scale
// 1, no false origin: x east and y north in metres from the region's centre), the seed's
// flat-earth frame; or the one the user names.
#pragma once

#include <string>

#include "formats/manifest.h"
#include "formats/result.h"

class OGRSpatialReference;

namespace fvss::pipeline {

// The centre is rounded to 1e-6 degree (0.1 m) so the frame reads cleanly in the manifest;
// the PROJ string is "+proj=tmerc +lat_0=LAT +lon_0=LON +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m".
formats::Frame local_tmerc_frame(double latitude_deg, double longitude_deg);

// WGS-84 longitude/latitude in degrees, longitude first: where frames are placed on the Earth.
OGRSpatialReference wgs84_srs();

// A user's frame: "LAT,LON" (a local transverse Mercator there) or any projected CRS in metres
// that GDAL understands (PROJ string, EPSG:code, WKT). A CRS frame's origin is the geographic
// position of its point (0, 0).
Result<formats::Frame> frame_from_user(const std::string& spec);

// The frame as GDAL's spatial reference (x = easting, y = northing order).
Result<OGRSpatialReference> frame_srs(const formats::Frame& frame);

// A CRS as the user typed it, with longitude-first axis order for geographic ones.
Result<OGRSpatialReference> srs_from_user(const std::string& spec, const std::string& what);

}  // namespace fvss::pipeline
