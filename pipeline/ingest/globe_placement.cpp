#include "pipeline/ingest/globe_placement.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <numbers>

#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {

namespace {

constexpr double kSemiMajorM = 6378137.0;           // WGS-84 a (NIMA TR8350.2, table 3.1)
constexpr double kFlattening = 1.0 / 298.257223563;  // WGS-84 f
constexpr double kEccentricity2 = kFlattening * (2 - kFlattening);

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

Vec3d ecef_of_geodetic(double latitude_deg, double longitude_deg, double height_m) {
  const double lat = radians(latitude_deg), lon = radians(longitude_deg);
  const double n = kSemiMajorM / std::sqrt(1 - kEccentricity2 * std::sin(lat) * std::sin(lat));
  return {(n + height_m) * std::cos(lat) * std::cos(lon), (n + height_m) * std::cos(lat) * std::sin(lon),
          (n * (1 - kEccentricity2) + height_m) * std::sin(lat)};
}

Vec3d TangentFrame::to_local(const Vec3d& ecef) const {
  const Vec3d d{ecef[0] - origin_ecef[0], ecef[1] - origin_ecef[1], ecef[2] - origin_ecef[2]};
  return direction_to_local(d);
}

Vec3d TangentFrame::direction_to_local(const Vec3d& d) const {
  return {dot(axes[0], d), dot(axes[1], d), dot(axes[2], d)};
}

TangentFrame tangent_frame(double latitude_deg, double longitude_deg, double height_m) {
  const double lat = radians(latitude_deg), lon = radians(longitude_deg);
  TangentFrame t;
  t.origin_ecef = ecef_of_geodetic(latitude_deg, longitude_deg, height_m);
  t.axes[0] = {-std::sin(lon), std::cos(lon), 0};
  t.axes[1] = {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
  t.axes[2] = {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  return t;
}

GlobePlacement::GlobePlacement(std::unique_ptr<OGRCoordinateTransformation> horizontal,
                               std::unique_ptr<OGRCoordinateTransformation> vertical)
    : to_wgs84_(std::move(horizontal)), to_ellipsoidal_(std::move(vertical)) {}
GlobePlacement::GlobePlacement(GlobePlacement&&) noexcept = default;
GlobePlacement& GlobePlacement::operator=(GlobePlacement&&) noexcept = default;
GlobePlacement::~GlobePlacement() = default;

Result<GlobePlacement> GlobePlacement::create(const formats::Frame& frame) {
  auto srs = frame_srs(frame);
  if (!srs) return srs.take_error();
  const OGRSpatialReference wgs84 = wgs84_srs();
  std::unique_ptr<OGRCoordinateTransformation> horizontal(OGRCreateCoordinateTransformation(&*srs, &wgs84));
  if (!horizontal) return Error{"the database frame '" + frame.proj_definition + "' cannot be placed on WGS-84"};
  // WGS 84 + EGM96 height (EPSG:9707) to WGS 84 3-D (EPSG:4979). Without the grid PROJ would
  // fall back to a "ballpark" that leaves heights unchanged: refused, so it cannot pass unseen.
  OGRSpatialReference egm96, ellipsoidal;
  egm96.importFromEPSG(9707);
  ellipsoidal.importFromEPSG(4979);
  egm96.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  ellipsoidal.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRCoordinateTransformationOptions exact;
  exact.SetBallparkAllowed(false);
  std::unique_ptr<OGRCoordinateTransformation> vertical(OGRCreateCoordinateTransformation(&egm96, &ellipsoidal, exact));
  if (!vertical)
    return Error{"PROJ has no EGM96 geoid grid (egm96_15.gtx, Debian's proj-data) to turn heights above sea level into "
                 "heights above the ellipsoid"};
  return GlobePlacement(std::move(horizontal), std::move(vertical));
}

Status GlobePlacement::to_geodetic(std::vector<Vec3d>& points) const {
  const std::size_t n = points.size();
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = points[i][0], y[i] = points[i][1], z[i] = points[i][2];
  std::vector<int> ok(n, 0);
  // The height goes in too: a datum shift through geocentric coordinates (NAD27's Helmert) moves
  // a point 900 m up by 1-3 cm more than one at the ellipsoid; the height it returns is unused.
  std::vector<double> h = z;
  to_wgs84_->Transform(n, x.data(), y.data(), h.data(), ok.data());
  for (std::size_t i = 0; i < n; ++i)
    if (!ok[i]) return Error{"PROJ cannot place frame point (" + std::to_string(points[i][0]) + ", " +
                             std::to_string(points[i][1]) + ") on WGS-84"};
  std::vector<double> lon = x, lat = y;
  to_ellipsoidal_->Transform(n, lon.data(), lat.data(), z.data(), ok.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) return Error{"PROJ has no geoid height at longitude " + std::to_string(x[i]) + ", latitude " +
                             std::to_string(y[i])};
    points[i] = {x[i], y[i], z[i]};
  }
  return Ok{};
}

Status GlobePlacement::to_ecef(std::vector<Vec3d>& points) const {
  if (Status s = to_geodetic(points); !s) return s;
  for (Vec3d& p : points) p = ecef_of_geodetic(p[1], p[0], p[2]);
  return Ok{};
}

}  // namespace fvss::pipeline
