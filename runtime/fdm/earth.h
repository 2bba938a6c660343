// The two Earths of the flight model.
//  - Flat (the seed's assumption a): a non-rotating local North-East-Down frame whose origin
//    is at mean sea level below the database origin; gravity is constant, g0 down.
//  - WGS-84: a rotating ellipsoid with J2 gravitation, as in NASA TM-2015-218675. The
//    integration frame is Earth-centred inertial (ECI), aligned with Earth-fixed (ECEF) at t = 0.
// Constants: NIMA TR8350.2 (WGS-84) and EGM96 C20 for J2, which NASA's check cases use.
#pragma once

#include <Eigen/Core>

namespace fvss::fdm {

enum class EarthModel { kFlat, kWgs84 };

namespace wgs84 {
inline constexpr double kSemiMajor = 6378137.0;                    // a, m
inline constexpr double kFlattening = 1.0 / 298.257223563;         // f
inline constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);  // e^2
inline constexpr double kGM = 3.986004418e14;                      // m^3/s^2
inline constexpr double kRotationRate = 7.292115e-5;               // omega_e, rad/s
inline constexpr double kJ2 = 1.08262998905e-3;                    // -sqrt(5) C20 (EGM96)
}  // namespace wgs84

inline constexpr double kStandardGravity = 9.80665;  // g0, m/s^2 (the flat Earth's gravity)

struct Geodetic {
  double latitude = 0;   // rad, geodetic
  double longitude = 0;  // rad, east positive
  double altitude = 0;   // m above the ellipsoid (taken as mean sea level)
};

// A position's geodetic coordinates with the sines and cosines of its latitude and longitude,
// which the NED frame is made of. The conversion below yields them as ratios of lengths, so the
// flight model's every evaluation builds its NED frame without calling sin or cos.
struct GeodeticTrig {
  Geodetic geodetic;
  double sin_latitude = 0, cos_latitude = 1;
  double sin_longitude = 0, cos_longitude = 1;
};

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g);
// Exact to rounding (Newton from Bowring's start, earth.cpp); on the polar axis the longitude is 0.
GeodeticTrig geodetic_trig_from_ecef(const Eigen::Vector3d& r_ecef);
inline Geodetic geodetic_from_ecef(const Eigen::Vector3d& r_ecef) { return geodetic_trig_from_ecef(r_ecef).geodetic; }

// C_ecef_ned: the columns are the North, East and Down unit vectors in ECEF.
Eigen::Matrix3d ecef_from_ned(double latitude, double longitude);
Eigen::Matrix3d ecef_from_ned(const GeodeticTrig& g);

// C_eci_ecef at time t (rotation of the Earth by omega_e t about z since t = 0).
Eigen::Matrix3d eci_from_ecef(double t);

// Gravitational acceleration (no centrifugal part) of the J2 field at r (ECEF or ECI: the
// field is symmetric about z).
Eigen::Vector3d gravitation_j2(const Eigen::Vector3d& r);

// Radii of curvature: meridian (north) and prime vertical (east), m.
double meridian_radius(double latitude);
// The rotation rate of the local NED frame carried along at v_ned (m/s) over the ellipsoid at
// this position: (v_E / (N + h), -v_N / (M + h), -v_E tan(lat) / (N + h)), rad/s, NED axes.
Eigen::Vector3d transport_rate_ned(const Geodetic& p, const Eigen::Vector3d& v_ned);
double prime_vertical_radius(double latitude);

// The local frame of the database on the round Earth: north/east metres from the origin along
// the meridian and parallel through it (equirectangular at the origin's radii of curvature),
// the same mapping both ways so positions round-trip exactly.
class LocalMap {
 public:
  explicit LocalMap(const Geodetic& origin);
  Geodetic geodetic_of(double north, double east, double altitude) const;
  Eigen::Vector2d north_east_of(const Geodetic& g) const;

 private:
  Geodetic origin_;
  double north_radius_, east_radius_;
};

}  // namespace fvss::fdm
