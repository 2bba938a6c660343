#include "runtime/scene/solar_position.h"

#include <cmath>
#include <numbers>

namespace fvss::scene {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

SolarPosition solar_position(double unix_time_s, double latitude_deg, double longitude_deg) {
  // Julian centuries from J2000.0; the difference between UT and TT (about a minute) moves the
  // sun by less than 0.01 deg and is ignored.
  const double jd = unix_time_s / 86400.0 + 2440587.5;
  const double d = jd - 2451545.0;
  const double t = d / 36525.0;
  const double l0 = 280.46646 + 36000.76983 * t + 0.0003032 * t * t;   // (25.2)
  const double m = (357.52911 + 35999.05029 * t - 0.0001537 * t * t) * kDeg;  // (25.3)
  const double c = (1.914602 - 0.004817 * t - 0.000014 * t * t) * std::sin(m) +
                   (0.019993 - 0.000101 * t) * std::sin(2 * m) + 0.000289 * std::sin(3 * m);
  const double omega = (125.04 - 1934.136 * t) * kDeg;
  const double lambda = (l0 + c - 0.00569 - 0.00478 * std::sin(omega)) * kDeg;  // apparent longitude
  const double epsilon0 = 23.0 + (26.0 + (21.448 - t * (46.815 + t * (0.00059 - t * 0.001813))) / 60.0) / 60.0;
  const double epsilon = (epsilon0 + 0.00256 * std::cos(omega)) * kDeg;  // (25.8), corrected
  const double declination = std::asin(std::sin(epsilon) * std::sin(lambda));
  const double right_ascension = std::atan2(std::cos(epsilon) * std::sin(lambda), std::cos(lambda));
  const double gmst_deg = 280.46061837 + 360.98564736629 * d + 0.000387933 * t * t - t * t * t / 38710000.0;  // (12.4)
  const double hour_angle = (gmst_deg + longitude_deg) * kDeg - right_ascension;
  const double phi = latitude_deg * kDeg;
  SolarPosition s;
  s.declination = declination;
  s.elevation = std::asin(std::sin(phi) * std::sin(declination) +
                          std::cos(phi) * std::cos(declination) * std::cos(hour_angle));
  // Meeus (13.5) counts azimuth from the south; this is the same measured from the north.
  s.azimuth = std::atan2(std::sin(hour_angle), std::cos(hour_angle) * std::sin(phi) -
                                                   std::tan(declination) * std::cos(phi)) + std::numbers::pi;
  s.azimuth = std::fmod(s.azimuth + 2 * std::numbers::pi, 2 * std::numbers::pi);
  return s;
}

}  // namespace fvss::scene
