#include "runtime/fdm/earth.h"

#include <cmath>

namespace fvss::fdm {

using namespace wgs84;

double prime_vertical_radius(double lat) {
  const double s = std::sin(lat);
  return kSemiMajor / std::sqrt(1.0 - kEccentricity2 * s * s);
}

double meridian_radius(double lat) {
  const double s = std::sin(lat);
  const double d = 1.0 - kEccentricity2 * s * s;
  return kSemiMajor * (1.0 - kEccentricity2) / (d * std::sqrt(d));
}

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g) {
  const double n = prime_vertical_radius(g.latitude);
  const double cl = std::cos(g.latitude), sl = std::sin(g.latitude);
  return {(n + g.altitude) * cl * std::cos(g.longitude), (n + g.altitude) * cl * std::sin(g.longitude),
          (n * (1.0 - kEccentricity2) + g.altitude) * sl};
}

Geodetic geodetic_from_ecef(const Eigen::Vector3d& r) {
  Geodetic g;
  g.longitude = std::atan2(r.y(), r.x());
  const double p = std::hypot(r.x(), r.y());
  double lat = std::atan2(r.z(), p * (1.0 - kEccentricity2));
  for (int i = 0; i < 5; ++i) {
    const double s = std::sin(lat);
    const double n = prime_vertical_radius(lat);
    // This form of h stays well conditioned at the poles (no division by cos(lat)).
    const double h = p * std::cos(lat) + r.z() * s - kSemiMajor * std::sqrt(1.0 - kEccentricity2 * s * s);
    lat = std::atan2(r.z(), p * (1.0 - kEccentricity2 * n / (n + h)));
    g.altitude = h;
  }
  g.latitude = lat;
  const double s = std::sin(lat);
  g.altitude = p * std::cos(lat) + r.z() * s - kSemiMajor * std::sqrt(1.0 - kEccentricity2 * s * s);
  return g;
}

Eigen::Matrix3d ecef_from_ned(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d c;
  c << -sl * co, -so, -cl * co,
       -sl * so, co, -cl * so,
       cl, 0.0, -sl;
  return c;
}

Eigen::Matrix3d eci_from_ecef(double t) {
  const double a = kRotationRate * t;
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Eigen::Vector3d gravitation_j2(const Eigen::Vector3d& r) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  const double k = kGM / (r2 * rn);
  const double j = 1.5 * kJ2 * kSemiMajor * kSemiMajor / r2;
  const double z2 = r.z() * r.z() / r2;
  const double xy = 1.0 + j * (1.0 - 5.0 * z2);
  return {-k * r.x() * xy, -k * r.y() * xy, -k * r.z() * (1.0 + j * (3.0 - 5.0 * z2))};
}

LocalMap::LocalMap(const Geodetic& origin)
    : origin_(origin),
      north_radius_(meridian_radius(origin.latitude) + origin.altitude),
      east_radius_((prime_vertical_radius(origin.latitude) + origin.altitude) * std::cos(origin.latitude)) {}

Geodetic LocalMap::geodetic_of(double north, double east, double altitude) const {
  return {origin_.latitude + north / north_radius_,
          east_radius_ > 0 ? origin_.longitude + east / east_radius_ : origin_.longitude, altitude};
}

Eigen::Vector2d LocalMap::north_east_of(const Geodetic& g) const {
  return {(g.latitude - origin_.latitude) * north_radius_, (g.longitude - origin_.longitude) * east_radius_};
}

Eigen::Vector3d transport_rate_ned(const Geodetic& p, const Eigen::Vector3d& v_ned) {
  const double n = prime_vertical_radius(p.latitude) + p.altitude;
  const double m = meridian_radius(p.latitude) + p.altitude;
  return {v_ned.y() / n, -v_ned.x() / m, -v_ned.y() * std::tan(p.latitude) / n};
}

}  // namespace fvss::fdm
