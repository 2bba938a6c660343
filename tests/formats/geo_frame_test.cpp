// The runtime places a latitude/longitude start in the database frame with GeoFrame, while
// the pipeline builds that frame with PROJ: both must agree to the millimetre, or an aircraft
// started on a runway would sit beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "formats/geo_frame.h"

using fvss::formats::FramePoint;
using fvss::formats::GeoFrame;
using fvss::formats::GeoPoint;

namespace {

struct Reference {
  double origin_lat, origin_lon, lat, lon, x_m, y_m;
};

// Produced once with PROJ 9.1.1 (Debian 12 proj-bin), e.g. for the first origin:
//   echo "124.9 42.5" | cs2cs -f "%.6f" +proj=longlat +datum=WGS84 +to +proj=tmerc +lat_0=41.8
//        +lon_0=123.4 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m
// (input is longitude latitude; gdaltransform with the same PROJ strings gives the same
// values). PROJ's tmerc defaults to its exact (Poder/Engsager) algorithm, not the approx one.
constexpr Reference kProjReferences[] = {
    {41.8, 123.4, 41.8, 123.4, 0.000000, 0.000000},  // Shenyang, the demo region
    {41.8, 123.4, 42.5, 124.9, 123299.771947, 78843.865931},
    {41.8, 123.4, 40.0, 121.0, -204955.789800, -197133.477123},
    {41.8, 123.4, 45.0, 130.0, 520388.724265, 376762.591451},
    {41.8, 123.4, 41.8, 135.5, 1006429.693519, 71397.626416},  // 1000 km east
    {41.8, 123.4, 33.0, 118.0, -504953.316647, -963691.322073},
    {41.8, 123.4, 50.5, 112.0, -807777.329332, 1029423.417801},
    {41.8, 123.4, 41.8, 123.4000001, 0.008311, 0.000000},
    {-33.9, 18.4, -30.0, 25.0, 637518.456053, 414045.217423},  // southern hemisphere
    {-33.9, 18.4, -40.5, 10.0, -712446.870967, -766529.446915},
    {-33.9, 18.4, -20.0, 18.4, 0.000000, 1540203.039670},
    {0.0, 0.0, 1.0, 5.0, 557225.295610, 110999.540996},  // equator
    {0.0, 0.0, -3.0, -8.5, -948417.171538, -335428.417268},
    {0.0, 0.0, 70.0, 3.0, 114519.522555, 7771798.828307},
    {61.2, -149.9, 61.2, -150.0, -5376.693714, 4.111677},  // west longitudes
    {61.2, -149.9, 64.0, -140.0, 482933.756698, 349704.013143},
};

// cs2cs prints to the micrometre; the series is good to nanometres. 1 mm is the requirement
// (a placement error far below any DEM post spacing), so this tolerance leaves no room for a
// wrong coefficient (an error in alpha_2 alone moves points by metres).
constexpr double kToleranceM = 1e-3;

}  // namespace

TEST(GeoFrame, ForwardMatchesProj) {
  for (const Reference& r : kProjReferences) {
    const GeoFrame frame(r.origin_lat, r.origin_lon);
    const FramePoint p = frame.forward({r.lat, r.lon});
    EXPECT_NEAR(p.x_m, r.x_m, kToleranceM) << r.lat << ", " << r.lon;
    EXPECT_NEAR(p.y_m, r.y_m, kToleranceM) << r.lat << ", " << r.lon;
  }
}

TEST(GeoFrame, InverseMatchesProj) {
  // Angular tolerance equivalent to 1 mm: 1e-3 m / 6.4e6 m in radians, in degrees.
  const double tolerance_deg = kToleranceM / 6.4e6 * 180 / std::numbers::pi;
  for (const Reference& r : kProjReferences) {
    const GeoFrame frame(r.origin_lat, r.origin_lon);
    const GeoPoint g = frame.inverse({r.x_m, r.y_m});
    EXPECT_NEAR(g.latitude_deg, r.lat, tolerance_deg) << r.x_m << ", " << r.y_m;
    EXPECT_NEAR(g.longitude_deg, r.lon, tolerance_deg / std::cos(r.lat * std::numbers::pi / 180));
  }
}

TEST(GeoFrame, RoundTripIsBelowAMicrometreWithin1000Km) {
  const GeoFrame frame(41.8, 123.4);
  double worst_m = 0;
  for (double x = -1000e3; x <= 1000e3; x += 50e3)
    for (double y = -1000e3; y <= 1000e3; y += 50e3) {
      const FramePoint back = frame.forward(frame.inverse({x, y}));
      worst_m = std::max({worst_m, std::abs(back.x_m - x), std::abs(back.y_m - y)});
    }
  EXPECT_LT(worst_m, 1e-6);
}

TEST(GeoFrame, OriginIsZeroAndAxesPointEastAndNorth) {
  const GeoFrame frame(41.8, 123.4);
  const FramePoint origin = frame.forward({41.8, 123.4});
  EXPECT_NEAR(origin.x_m, 0, 1e-9);
  EXPECT_NEAR(origin.y_m, 0, 1e-9);
  EXPECT_GT(frame.forward({41.8, 123.41}).x_m, 0);
  EXPECT_GT(frame.forward({41.81, 123.4}).y_m, 0);
  // One degree of latitude here is about 111.07 km on WGS-84 (meridian arc).
  EXPECT_NEAR(frame.forward({42.3, 123.4}).y_m - frame.forward({41.3, 123.4}).y_m, 111070, 30);
}

TEST(GeoFrame, ConvergenceMatchesProjAndTheGrid) {
  // `echo "130.0 45.0" | proj -V +proj=tmerc +lat_0=41.8 +lon_0=123.4 +k=1 +x_0=0 +y_0=0
  //  +datum=WGS84 +units=m` prints "Convergence : 4d40'38.438" [ 4.67734395 ]".
  const GeoFrame frame(41.8, 123.4);
  EXPECT_NEAR(frame.convergence_rad({45.0, 130.0}) * 180 / std::numbers::pi, 4.67734395, 1e-7);
  // Independently: true north at a point, mapped to the grid, is rotated by -convergence.
  for (const GeoPoint p : {GeoPoint{45.0, 130.0}, GeoPoint{38.0, 118.5}, GeoPoint{-20.0, 125.0}}) {
    const FramePoint a = frame.forward(p), b = frame.forward({p.latitude_deg + 1e-5, p.longitude_deg});
    const double north_bearing_on_grid = std::atan2(b.x_m - a.x_m, b.y_m - a.y_m);
    EXPECT_NEAR(frame.convergence_rad(p), -north_bearing_on_grid, 1e-7) << p.latitude_deg << ", " << p.longitude_deg;
  }
}
