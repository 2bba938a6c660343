#include "runtime/fdm/earth.h"

#include <algorithm>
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

// Heikkinen's closed form (M. Heikkinen, "Geschlossene Formeln zur Berechnung raeumlicher
// geodaetischer Koordinaten aus rechtwinkligen Koordinaten", Z. Vermessungswesen 107 (1982)
// 207-211, as written by J. Zhu, IEEE Trans. Aerospace and Electronic Systems 30 (1994) 957-961):
// exact, one cube root, two arc tangents and a sine and cosine where the fixed-point iteration
// it replaces took five arc tangents and ten sines and cosines (half the WGS-84 F-16's step
// time went to that geometry). tests/fdm/earth_test.cpp checks it round trip against
// ecef_from_geodetic.
Geodetic geodetic_from_ecef(const Eigen::Vector3d& r) {
  constexpr double a = kSemiMajor, b = kSemiMajor * (1.0 - kFlattening);
  constexpr double e2 = kEccentricity2, ep2 = (a * a - b * b) / (b * b);
  const double z = r.z();
  const double p = std::hypot(r.x(), r.y());
  const double f = 54.0 * b * b * z * z;
  const double g = p * p + (1.0 - e2) * z * z - e2 * (a * a - b * b);
  const double c = e2 * e2 * f * p * p / (g * g * g);
  const double s = std::cbrt(1.0 + c + std::sqrt(c * c + 2.0 * c));
  const double k = s + 1.0 + 1.0 / s;
  const double pp = f / (3.0 * k * k * g * g);
  const double q = std::sqrt(1.0 + 2.0 * e2 * e2 * pp);
  const double r0 = -(pp * e2 * p) / (1.0 + q) +
                    std::sqrt(std::max(0.5 * a * a * (1.0 + 1.0 / q) - pp * (1.0 - e2) * z * z / (q * (1.0 + q)) -
                                           0.5 * pp * p * p,
                                       0.0));
  const double d = p - e2 * r0;
  const double v = std::sqrt(d * d + (1.0 - e2) * z * z);
  const double z0 = b * b * z / (a * v);
  Geodetic out;
  out.latitude = std::atan2(z + ep2 * z0, p);
  // The height from the latitude by the form that stays well conditioned (Heikkinen's own,
  // U (1 - b^2 / (a V)), subtracts nearly equal numbers: the control-law trim, which
  // differentiates through it, then took 14 iterations instead of 8).
  const double sl = std::sin(out.latitude);
  out.altitude = p * std::cos(out.latitude) + z * sl - a * std::sqrt(1.0 - e2 * sl * sl);
  out.longitude = std::atan2(r.y(), r.x());
  return out;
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
