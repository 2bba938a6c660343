#include "pipeline/ingest/local_frame.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {
namespace {

double round_micro(double deg) { return std::round(deg * 1e6) / 1e6; }

bool parse_lat_lon(const std::string& spec, double* lat, double* lon) {
  char tail = 0;
  return std::sscanf(spec.c_str(), "%lf,%lf%c", lat, lon, &tail) == 2;
}

}  // namespace

formats::Frame local_tmerc_frame(double latitude_deg, double longitude_deg) {
  formats::Frame f;
  f.origin_latitude_deg = round_micro(latitude_deg);
  f.origin_longitude_deg = round_micro(longitude_deg);
  char proj[200];
  std::snprintf(proj, sizeof proj,
                "+proj=tmerc +lat_0=%.6f +lon_0=%.6f +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m",
                f.origin_latitude_deg, f.origin_longitude_deg);
  f.proj_definition = proj;
  return f;
}

OGRSpatialReference wgs84_srs() {
  OGRSpatialReference s;
  s.SetWellKnownGeogCS("WGS84");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

Result<OGRSpatialReference> srs_from_user(const std::string& spec, const std::string& what) {
  ensure_gdal_ready();
  OGRSpatialReference srs;
  if (spec.empty() || srs.SetFromUserInput(spec.c_str()) != OGRERR_NONE)
    return Error{what + " '" + spec + "' is not a coordinate system GDAL knows"};
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

Result<formats::Frame> frame_from_user(const std::string& spec) {
  double lat = 0, lon = 0;
  if (parse_lat_lon(spec, &lat, &lon)) {
    if (!(std::abs(lat) <= 89.0 && std::abs(lon) <= 360.0))
      return Error{"--frame '" + spec + "': the centre must be LAT,LON with |LAT| <= 89"};
    return local_tmerc_frame(lat, lon);
  }
  auto srs = srs_from_user(spec, "--frame");
  if (!srs) return srs.take_error();
  if (!srs->IsProjected() || std::abs(srs->GetLinearUnits() - 1.0) > 1e-12)
    return Error{"--frame '" + spec + "' must be a projected coordinate system in metres"};
  char* proj = nullptr;
  if (srs->exportToProj4(&proj) != OGRERR_NONE || !proj) {
    CPLFree(proj);
    return Error{"--frame '" + spec + "' cannot be written as a PROJ string"};
  }
  formats::Frame f;
  f.proj_definition = proj;
  CPLFree(proj);
  OGRSpatialReference wgs84 = wgs84_srs();
  std::unique_ptr<OGRCoordinateTransformation> to_geo(OGRCreateCoordinateTransformation(&srs.value(), &wgs84));
  double x = 0, y = 0;
  if (!to_geo || !to_geo->Transform(1, &x, &y))
    return Error{"--frame '" + spec + "': its origin (0, 0) has no geographic position"};
  f.origin_longitude_deg = x;
  f.origin_latitude_deg = y;
  return f;
}

Result<OGRSpatialReference> frame_srs(const formats::Frame& frame) {
  return srs_from_user(frame.proj_definition, "frame");
}

}  // namespace fvss::pipeline
