#include "pipeline/ingest/aligned_frame.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>

#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {
namespace {

// Pixels count as square when their sides agree to this ratio (a float geotransform's rounding).
constexpr double kSquarePixels = 1e-9;
// The rotation and scale are fitted over this distance from the origin.
constexpr double kFitDistanceM = 1000.0;

std::optional<std::string> refusal(const std::vector<SourceGeoref>& sources, const SurfaceOptions& options) {
  if (!options.frame.empty()) return "the frame was given with --frame";
  if (options.detail.enabled) return "--detail synthesises posts finer than the samples";
  if (sources.size() != 1) return "several sources' grids do not coincide";
  const SourceGeoref& g = sources.front();
  const auto& gt = g.geotransform;
  if (g.geographic) return g.path + " is on a geographic grid";
  if (gt[2] != 0 || gt[4] != 0) return g.path + " has a rotated geotransform";
  if (std::abs(std::abs(gt[1]) - std::abs(gt[5])) > kSquarePixels * std::abs(gt[1]))
    return g.path + " has pixels that are not square";
  return std::nullopt;
}

// The source's CRS with its false easting and northing moved so that (x0, y0) becomes (0, 0).
std::optional<OGRSpatialReference> shifted(const OGRSpatialReference& srs, double x0, double y0) {
  OGRSpatialReference out(srs);
  OGRErr err = OGRERR_NONE;
  const double fe = out.GetNormProjParm(SRS_PP_FALSE_EASTING, 0.0, &err);
  if (err != OGRERR_NONE) return std::nullopt;
  const double fn = out.GetNormProjParm(SRS_PP_FALSE_NORTHING, 0.0, &err);
  if (err != OGRERR_NONE) return std::nullopt;
  if (out.SetNormProjParm(SRS_PP_FALSE_EASTING, fe - x0) != OGRERR_NONE ||
      out.SetNormProjParm(SRS_PP_FALSE_NORTHING, fn - y0) != OGRERR_NONE)
    return std::nullopt;
  return out;
}

// The frame's origin on WGS-84, and the rotation and scale from the local transverse Mercator
// there to the frame.
Status fit_to_local_tmerc(const OGRSpatialReference& frame_srs, formats::Frame& f, CrsTransforms& transforms) {
  auto to_geo = transforms.between(frame_srs, wgs84_srs());
  if (!to_geo) return to_geo.take_error();
  double xs[3] = {0, kFitDistanceM, 0}, ys[3] = {0, 0, kFitDistanceM};
  if (!(*to_geo)->Transform(3, xs, ys)) return Error{"the frame's origin has no geographic position"};
  f.origin_longitude_deg = xs[0];
  f.origin_latitude_deg = ys[0];
  char proj[200];
  std::snprintf(proj, sizeof proj, "+proj=tmerc +lat_0=%.12f +lon_0=%.12f +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m",
                ys[0], xs[0]);
  auto tm = srs_from_user(proj, "local frame");
  if (!tm) return tm.take_error();
  auto to_tm = transforms.between(wgs84_srs(), *tm);
  if (!to_tm || !(*to_tm)->Transform(3, xs, ys)) return Error{"the frame cannot be related to a local frame"};
  // Average the east and north axes' images: tm = scale R(rotation) frame.
  const double east_angle = std::atan2(ys[1] - ys[0], xs[1] - xs[0]);
  const double north_angle = std::atan2(-(xs[2] - xs[0]), ys[2] - ys[0]);
  const double scale = 0.5 * (std::hypot(xs[1] - xs[0], ys[1] - ys[0]) + std::hypot(xs[2] - xs[0], ys[2] - ys[0])) / kFitDistanceM;
  f.grid_rotation_deg = 0.5 * (east_angle + north_angle) * 180.0 / M_PI;
  f.grid_scale = scale;
  return Ok{};
}

}  // namespace

std::optional<AlignedFrame> aligned_frame(const std::vector<SourceGeoref>& sources, const SurfaceOptions& options,
                                          CrsTransforms& transforms, std::string* why_not) {
  if (auto why = refusal(sources, options)) {
    *why_not = *why;
    return std::nullopt;
  }
  const SourceGeoref& g = sources.front();
  OGRSpatialReference srs;
  if (srs.importFromWkt(g.crs_wkt.c_str()) != OGRERR_NONE || std::abs(srs.GetLinearUnits() - 1.0) > 1e-12) {
    *why_not = g.path + "'s projection is not in metres";
    return std::nullopt;
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const auto& gt = g.geotransform;
  const double x0 = gt[0] + (std::floor(0.5 * g.width_px) + 0.5) * gt[1];
  const double y0 = gt[3] + (std::floor(0.5 * g.height_px) + 0.5) * gt[5];
  auto frame_srs = shifted(srs, x0, y0);
  char* proj = nullptr;
  if (!frame_srs || frame_srs->exportToProj4(&proj) != OGRERR_NONE || !proj) {
    CPLFree(proj);
    *why_not = g.path + "'s projection has no false easting and northing to shift";
    return std::nullopt;
  }
  AlignedFrame a;
  a.frame.proj_definition = proj;
  CPLFree(proj);
  a.spacing_m = std::abs(gt[1]);
  auto reread = srs_from_user(a.frame.proj_definition, "frame");
  if (!reread || !fit_to_local_tmerc(*reread, a.frame, transforms)) {
    *why_not = g.path + "'s projection cannot be placed on WGS-84";
    return std::nullopt;
  }
  return a;
}

}  // namespace fvss::pipeline
