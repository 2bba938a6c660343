// The WGS-84 geometry the flight model integrates in: ECEF to geodetic (Newton's method on the
// latitude's tangent) is the inverse of geodetic to ECEF (the textbook forward formula, NIMA TR8350.2 eq.
// 4-14) to well under a millimetre and a nanoradian, from below sea level to 100 km up at every
// latitude, poles included; the check cases' own starts land where NASA's references begin.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "runtime/fdm/earth.h"

namespace fvss::fdm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Earth, GeodeticFromEcefInvertsEcefFromGeodeticEverywhere) {
  double worst_h = 0, worst_lat = 0, worst_lon = 0;
  for (double lat = -90; lat <= 90; lat += 2.5)
    for (double lon = -180; lon < 180; lon += 37.5)
      for (double h : {-430.0, 0.0, 3000.0, 12000.0, 100000.0, 400000.0}) {
        const Geodetic g{lat * kDeg, lon * kDeg, h};
        const Geodetic back = geodetic_from_ecef(ecef_from_geodetic(g));
        worst_h = std::max(worst_h, std::abs(back.altitude - h));
        worst_lat = std::max(worst_lat, std::abs(back.latitude - g.latitude));
        if (std::abs(lat) < 90) worst_lon = std::max(worst_lon, std::abs(std::remainder(back.longitude - g.longitude, 2 * std::numbers::pi)));
      }
  EXPECT_LT(worst_h, 1e-6) << "metres of altitude";  // rounding of 6.4e6 m coordinates is ~1e-9 m
  EXPECT_LT(worst_lat, 1e-12) << "radians of latitude";  // 6 micrometres on the ground
  EXPECT_LT(worst_lon, 1e-12) << "radians of longitude";
  std::printf("round trip: altitude %.2g m, latitude %.2g rad, longitude %.2g rad at worst\n", worst_h, worst_lat, worst_lon);
}

// The NED frame is built from the sines and cosines the conversion finds without trigonometry:
// they must be the sines and cosines of the angles it returns.
TEST(Earth, TheConversionsSinesAndCosinesAreThoseOfItsAngles) {
  double worst = 0;
  for (double lat = -90; lat <= 90; lat += 1.25)
    for (double lon = -180; lon < 180; lon += 22.5)
      for (double h : {-430.0, 0.0, 3000.0, 100000.0, 400000.0}) {
        const GeodeticTrig g = geodetic_trig_from_ecef(ecef_from_geodetic({lat * kDeg, lon * kDeg, h}));
        if (std::abs(lat) == 90) continue;  // no longitude on the axis
        worst = std::max({worst, std::abs(g.sin_latitude - std::sin(g.geodetic.latitude)),
                          std::abs(g.cos_latitude - std::cos(g.geodetic.latitude)),
                          std::abs(g.sin_longitude - std::sin(g.geodetic.longitude)),
                          std::abs(g.cos_longitude - std::cos(g.geodetic.longitude))});
        const Eigen::Matrix3d c = ecef_from_ned(g), ref = ecef_from_ned(g.geodetic.latitude, g.geodetic.longitude);
        ASSERT_LT((c - ref).cwiseAbs().maxCoeff(), 1e-14) << lat << " " << lon << " " << h;
      }
  EXPECT_LT(worst, 1e-14);
  // On the polar axis: latitude +-90 deg, longitude 0, and a proper frame.
  constexpr double b = wgs84::kSemiMajor * (1.0 - wgs84::kFlattening);
  for (const double z : {b + 1000.0, -b - 1000.0}) {
    const GeodeticTrig g = geodetic_trig_from_ecef({0.0, 0.0, z});
    EXPECT_NEAR(g.geodetic.latitude, std::copysign(std::numbers::pi / 2, z), 1e-15);
    EXPECT_NEAR(g.geodetic.altitude, 1000.0, 1e-8);
    EXPECT_NEAR(ecef_from_ned(g).determinant(), 1.0, 1e-15);
  }
}

TEST(Earth, TheCheckCaseStartIsWhereNasaPutsIt) {
  // Atmos_11's start (F-16 check case): 36.01916667 N, 75.67444444 W, 10,013 ft.
  const Geodetic g{36.01916667 * kDeg, -75.67444444 * kDeg, 10013 * 0.3048};
  const Eigen::Vector3d r = ecef_from_geodetic(g);
  const Geodetic back = geodetic_from_ecef(r);
  EXPECT_NEAR(back.latitude / kDeg, 36.01916667, 1e-11);
  EXPECT_NEAR(back.longitude / kDeg, -75.67444444, 1e-11);
  EXPECT_NEAR(back.altitude, 10013 * 0.3048, 1e-6);
}

}  // namespace
}  // namespace fvss::fdm
