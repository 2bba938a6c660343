// The database frame: a transverse Mercator on WGS-84 centred on the manifest frame's origin
// (scale 1 on the central meridian, no false easting or northing), x east and y north in
// metres, (0, 0) at the origin. The same frame as PROJ's "+proj=tmerc +lat_0=LAT +lon_0=LON
// +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m", without linking PROJ: the runtime places a
// latitude/longitude start position with it.
//
// Krueger's series to order n^6 as given by C. F. F. Karney, "Transverse Mercator with an
// accuracy of a few nanometers", J. Geodesy 85 (2011) 475-485, eqs. (7)-(11), (35), (36):
// errors below 5 nm within 3900 km of the central meridian, far under the millimetre that
// tests/formats/geo_frame_test.cpp checks against PROJ.
#pragma once

#include <array>

#include "formats/manifest.h"

namespace fvss::formats {

struct GeoPoint {
  double latitude_deg = 0;
  double longitude_deg = 0;
};

struct FramePoint {
  double x_m = 0;  // east
  double y_m = 0;  // north
};

class GeoFrame {
 public:
  GeoFrame(double origin_latitude_deg, double origin_longitude_deg);
  // With the frame's fitted rotation and scale (Frame::grid_rotation_deg, grid_scale): exact at
  // the origin; away from it a frame that is another projection differs by their second-order
  // terms, which its builder reports.
  explicit GeoFrame(const Frame& frame);

  // Precondition (asserted): |latitude| <= 90 and the point within 90 degrees of longitude of
  // the central meridian. Accuracy is as above within 3900 km of it; beyond, the series
  // degrades (a frame so large is not a local frame).
  FramePoint forward(const GeoPoint& point) const;
  GeoPoint inverse(const FramePoint& point) const;

  // Meridian convergence: the angle from true north clockwise to grid north (+y), radians.
  // Positive east of the central meridian in the northern hemisphere. A true heading becomes a
  // grid heading by subtracting it: heading_grid = heading_true - convergence.
  double convergence_rad(const GeoPoint& point) const;

  double origin_latitude_deg() const { return origin_latitude_deg_; }
  double origin_longitude_deg() const { return origin_longitude_deg_; }

 private:
  struct Conformal {
    double xi_prime = 0, eta_prime = 0;  // on the conformal sphere's transverse Mercator
    double tau_prime = 0, lambda = 0;    // tan of conformal latitude, longitude from the meridian
  };
  Conformal conformal(const GeoPoint& point) const;
  // xi, eta (dimensionless, before scaling by A) of a geographic point.
  std::array<double, 2> xi_eta(const GeoPoint& point) const;

  double origin_latitude_deg_ = 0;
  double origin_longitude_deg_ = 0;
  double northing_of_origin_m_ = 0;  // y of the origin before the shift that makes it 0
  double rotation_rad_ = 0, cos_rotation_ = 1, sin_rotation_ = 0, scale_ = 1;
};

}  // namespace fvss::formats
