#include "pipeline/ingest/aligned_frame.h"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {
namespace {

// Pixels count as square when their sides agree to this ratio (a float geotransform's rounding).
constexpr double kSquarePixels = 1e-9;
// The rotation and scale are fitted over this distance from the origin.
constexpr double kFitDistanceM = 1000.0;

// Pixel-centre lattices count as one when their offsets are whole pixels to this fraction.
constexpr double kSameLattice = 1e-6;

std::optional<std::string> refusal_of(const SourceGeoref& g) {
  const auto& gt = g.geotransform;
  if (g.geographic) return g.path + " is on a geographic grid";
  if (gt[2] != 0 || gt[4] != 0) return g.path + " has a rotated geotransform";
  if (std::abs(std::abs(gt[1]) - std::abs(gt[5])) > kSquarePixels * std::abs(gt[1]))
    return g.path + " has pixels that are not square";
  return std::nullopt;
}

bool whole_pixels(double offset, double pixel) {
  const double k = offset / pixel;
  return std::abs(k - std::round(k)) <= kSameLattice;
}

// Several sources share one lattice when they are in one CRS with one pixel size and their
// origins are whole pixels apart (tiled products: USGS, national lidar, SRTM in UTM): their
// samples are then all points of the first one's lattice.
std::optional<std::string> lattice_refusal(const SourceGeoref& first, const SourceGeoref& g) {
  OGRSpatialReference a, b;
  if (a.importFromWkt(first.crs_wkt.c_str()) != OGRERR_NONE || b.importFromWkt(g.crs_wkt.c_str()) != OGRERR_NONE ||
      !a.IsSame(&b))
    return g.path + " is in another CRS than " + first.path;
  const auto &f = first.geotransform, &gt = g.geotransform;
  if (std::abs(gt[1] - f[1]) > kSquarePixels * std::abs(f[1]) || std::abs(gt[5] - f[5]) > kSquarePixels * std::abs(f[5]))
    return g.path + " has another pixel size than " + first.path;
  if (!whole_pixels(gt[0] - f[0], f[1]) || !whole_pixels(gt[3] - f[3], f[5]))
    return g.path + "'s pixels are not on " + first.path + "'s grid";
  return std::nullopt;
}

std::optional<std::string> refusal(const std::vector<SourceGeoref>& sources, const SurfaceOptions& options) {
  if (!options.frame.empty()) return "the frame was given with --frame";
  if (options.detail.enabled) return "--detail synthesises posts finer than the samples";
  if (sources.empty()) return "there is no source";
  for (const SourceGeoref& g : sources) {
    if (auto why = refusal_of(g)) return why;
    if (auto why = lattice_refusal(sources.front(), g)) return "several sources' grids do not coincide: " + *why;
  }
  return std::nullopt;
}

// The pixel centre of the sources' common lattice nearest the centre of their union.
void lattice_centre(const std::vector<SourceGeoref>& sources, double& x0, double& y0) {
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  for (const SourceGeoref& g : sources) {
    const auto& gt = g.geotransform;
    const double xa = gt[0], xb = gt[0] + g.width_px * gt[1], ya = gt[3], yb = gt[3] + g.height_px * gt[5];
    min_x = std::min({min_x, xa, xb});
    max_x = std::max({max_x, xa, xb});
    min_y = std::min({min_y, ya, yb});
    max_y = std::max({max_y, ya, yb});
  }
  const auto& gt = sources.front().geotransform;
  const double i = std::floor((0.5 * (min_x + max_x) - gt[0]) / gt[1]);
  const double j = std::floor((0.5 * (min_y + max_y) - gt[3]) / gt[5]);
  x0 = gt[0] + (i + 0.5) * gt[1];
  y0 = gt[3] + (j + 0.5) * gt[5];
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
  double x0 = 0, y0 = 0;
  lattice_centre(sources, x0, y0);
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
