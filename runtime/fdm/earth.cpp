#include "runtime/fdm/earth.h"

#include <algorithm>
#include <cmath>

#include "runtime/fdm/fast_math.h"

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

namespace {

// Bowring's start (B. R. Bowring, "Transformation from spatial to geographical coordinates",
// Survey Review 23 (1976) 323-327): tan(lat) from the reduced latitude of the point's direction,
// tan(beta) = a z / (b p), in one step without trigonometry. Within about 1e-13 of the tangent
// at an aircraft's heights, so that Newton's first step already meets the stopping rule. Written
// with sin(beta)^3 and cos(beta)^3 scaled by n^3 (n = |(a z, b p)|): one root, one division.
double bowring_tangent(double p, double z) {
  constexpr double a = kSemiMajor, b = kSemiMajor * (1.0 - kFlattening);
  constexpr double e2 = kEccentricity2, ep2 = (a * a - b * b) / (b * b);
  const double sa = a * z, cb = b * p;
  const double n2 = sa * sa + cb * cb;
  const double n3 = n2 * std::sqrt(n2);
  return (z * n3 + ep2 * b * sa * sa * sa) / (p * n3 - e2 * a * cb * cb * cb);
}

}  // namespace

// Newton's method on the latitude's tangent (or cotangent, nearer the poles), with no
// trigonometry: eliminating the height from p = (N + h) cos(lat), z = (N (1 - e^2) + h) sin(lat)
// leaves, for u = tan(lat),
//   f(u) = p u - z - e^2 a u / sqrt(1 + (1 - e^2) u^2) = 0,
// and for c = cot(lat) the same divided by u, g(c) = p - z c - sgn(z) e^2 a c / sqrt(c^2 + 1 - e^2).
// The start is Bowring's (below), and each Newton step squares the error times about 3 e^2. The
// loop stops after a step of under 1e-9 of the tangent, since the error left is then below
// 3 e^2 1e-18: one step for an aircraft, more for an orbit (deterministic: the start depends on
// r alone). Per step one square root and one division, about half the serial chain of
// Heikkinen's closed form it replaced (which took 7 roots, 9 divisions and a cube root; the
// WGS-84 F-16 step spent a fifth of its time there). The latitude's sine and cosine follow from
// the tangent and the longitude's are (y, x) / p, so the NED frame needs no sin or cos either.
// tests/fdm/earth_test.cpp checks the round trip against ecef_from_geodetic and the sines and
// cosines against std::sin and std::cos.
GeodeticTrig geodetic_trig_from_ecef(const Eigen::Vector3d& r) {
  constexpr double a = kSemiMajor, e2 = kEccentricity2, b2 = 1.0 - e2;
  constexpr double kConverged = 1e-9;
  const double z = r.z();
  const double p2 = r.x() * r.x() + r.y() * r.y();
  const double p = std::sqrt(p2);
  GeodeticTrig out;
  if (p > 0) {
    out.sin_longitude = r.y() / p;
    out.cos_longitude = r.x() / p;
  }
  if (p >= std::abs(z)) {  // |lat| <= ~45 deg: u = tan(lat) is well conditioned
    // f and f' both multiplied by w sqrt(w): the step f / f' then takes one root and one division.
    double u = bowring_tangent(p, z);
    for (int i = 0; i < 8; ++i) {
      const double w = 1.0 + b2 * u * u;
      const double sw = w * std::sqrt(w);
      const double step = ((p * u - z) * sw - e2 * a * u * w) / (p * sw - e2 * a);
      u -= step;
      if (std::abs(step) <= kConverged * (1.0 + std::abs(u))) break;
    }
    const double hyp = std::sqrt(1.0 + u * u);
    const double root = std::sqrt(1.0 + b2 * u * u);
    out.cos_latitude = 1.0 / hyp;
    out.sin_latitude = u * out.cos_latitude;
    // h = p cos + z sin - a sqrt(1 - e^2 sin^2), and 1 - e^2 sin^2 = cos^2 (1 + (1 - e^2) tan^2).
    out.geodetic.altitude = (p + z * u - a * root) * out.cos_latitude;
  } else {  // nearer the poles: c = cot(lat), g(c) = p - z c - sgn(z) e^2 a c / sqrt(c^2 + 1 - e^2)
    const double ea = std::copysign(e2 * a, z);
    double c = 1.0 / bowring_tangent(p, z);
    for (int i = 0; i < 8; ++i) {
      const double w = c * c + b2;
      const double sw = w * std::sqrt(w);
      const double step = ((p - z * c) * sw - ea * c * w) / (-z * sw - ea * b2);
      c -= step;
      if (std::abs(step) <= kConverged * (1.0 + std::abs(c))) break;
    }
    const double hyp = std::sqrt(1.0 + c * c);
    const double root = std::sqrt(c * c + b2);
    out.sin_latitude = std::copysign(1.0 / hyp, z);
    out.cos_latitude = c * out.sin_latitude;
    // The same height with tan = 1 / cot: 1 - e^2 sin^2 = sin^2 (cot^2 + 1 - e^2).
    out.geodetic.altitude = p * out.cos_latitude + z * out.sin_latitude - a * root * std::abs(out.sin_latitude);
  }
  out.geodetic.latitude = fast_atan2(out.sin_latitude, out.cos_latitude);  // within 1e-15 rad (fast_math.h)
  out.geodetic.longitude = fast_atan2(r.y(), r.x());
  return out;
}

Eigen::Matrix3d ecef_from_ned(double lat, double lon) {
  GeodeticTrig g;
  g.sin_latitude = std::sin(lat);
  g.cos_latitude = std::cos(lat);
  g.sin_longitude = std::sin(lon);
  g.cos_longitude = std::cos(lon);
  return ecef_from_ned(g);
}

Eigen::Matrix3d ecef_from_ned(const GeodeticTrig& g) {
  const double sl = g.sin_latitude, cl = g.cos_latitude, so = g.sin_longitude, co = g.cos_longitude;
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
