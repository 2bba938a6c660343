// The environment's physics and its promises: the sun where astronomy puts it, fog that reaches
// the visibility's contrast threshold at the visibility, a sky whose horizon is the fog's colour,
// clouds covering the fraction asked for and tiling without a seam.
#include <gtest/gtest.h>

#include <osg/Geometry>

#include <cmath>

#include "runtime/flight/app_config.h"
#include "runtime/scene/cloud_layer.h"
#include "runtime/scene/haze.h"
#include "runtime/scene/sky_colors.h"
#include "runtime/scene/sky_dome.h"
#include "runtime/scene/solar_position.h"

namespace fvss::scene {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

double utc(const char* iso) { return *flight::parse_iso8601_utc_seconds(iso); }

// Meeus' low-accuracy solar position is good to 0.01 deg; 0.05 deg allows for the neglected
// difference between UT and TT and for the test's own minute grid.
constexpr double kAngleTolerance = 0.05 * kDeg;

TEST(SolarPosition, DeclinationAtTheEquinoxAndTheSolstice) {
  // 2024 March equinox 03:06 UTC, June solstice 20:51 UTC (US Naval Observatory, "Earth's
  // Seasons and Apsides"); the obliquity of the ecliptic in 2024 is 23.436 deg.
  EXPECT_NEAR(solar_position(utc("2024-03-20T03:06:00Z"), 41.8, 123.4).declination, 0, kAngleTolerance);
  EXPECT_NEAR(solar_position(utc("2024-06-20T20:51:00Z"), 41.8, 123.4).declination, 23.436 * kDeg, kAngleTolerance);
}

TEST(SolarPosition, NoonOverShenyangAtTheSolstice) {
  // Scan 2024-06-21 01:00-07:00 UTC by minutes for the highest sun.
  const double start = utc("2024-06-21T01:00:00Z");
  double best_t = start, best_el = -1;
  for (int minute = 0; minute < 360; ++minute) {
    const double t = start + 60.0 * minute;
    const double el = solar_position(t, 41.8, 123.4).elevation;
    if (el > best_el) best_el = el, best_t = t;
  }
  const SolarPosition noon = solar_position(best_t, 41.8, 123.4);
  // At local noon the sun stands 90 - latitude + declination high, due south.
  EXPECT_NEAR(noon.elevation, (90 - 41.8) * kDeg + noon.declination, kAngleTolerance);
  EXPECT_NEAR(noon.azimuth, 180 * kDeg, 0.5 * kDeg);  // one minute of time moves it ~0.3 deg
  // Noon comes 123.4 / 15 hours before 12:00 UTC, later by the equation of time (-1.7 min on
  // 21 June): 03:48 UTC, within the minute grid.
  EXPECT_NEAR((best_t - utc("2024-06-21T00:00:00Z")) / 60, 3 * 60 + 48, 1.5);
}

TEST(SolarPosition, MorningSunIsInTheEastAndNightIsBelowTheHorizon) {
  const SolarPosition morning = solar_position(utc("2024-06-21T06:00:00+08:00"), 41.8, 123.4);
  EXPECT_GT(morning.elevation, 0);
  EXPECT_GT(morning.azimuth, 45 * kDeg);
  EXPECT_LT(morning.azimuth, 90 * kDeg);  // summer sunrise is north of east
  EXPECT_LT(solar_position(utc("2024-06-21T00:00:00+08:00"), 41.8, 123.4).elevation, -20 * kDeg);
}

TEST(Fog, ReachesTheContrastThresholdAtTheVisibility) {
  for (double visibility : {500.0, 8000.0, 30000.0}) {
    const double d = fog_density_exp2(visibility);
    // OpenGL's exp2 fog factor is the fraction of the object's colour left: 5 % at the visibility.
    EXPECT_NEAR(std::exp(-std::pow(d * visibility, 2)), 0.05, 1e-12);
    EXPECT_GT(std::exp(-std::pow(d * visibility * 0.5, 2)), 0.45);  // half the visibility: clearly seen
  }
}

// The mean extinction between two heights by the midpoint rule on 20,000 steps: independent of
// the closed form under test.
double numeric_mean_extinction(const Haze& haze, double a_m, double b_m) {
  constexpr int kSteps = 20000;
  double sum = 0;
  for (int i = 0; i < kSteps; ++i) {
    const double h = a_m + (b_m - a_m) * (i + 0.5) / kSteps;
    sum += haze.beta_ground_per_m * std::exp(-(h - haze.ground_m) / haze.scale_height_m);
  }
  return sum / kSteps;
}

TEST(Haze, KoschmiedersContrastAtTheVisibilityAlongTheGround) {
  for (double visibility : {500.0, 8000.0, 30000.0}) {
    const Haze haze = Haze::from_visibility(visibility, 63);
    // 2 % of the contrast is left at the visibility, along the ground where it is observed.
    EXPECT_NEAR(std::exp(-haze.optical_depth(visibility, 63, 63)), 0.02, 1e-12);
    EXPECT_NEAR(haze.ground_visual_range_m(63), visibility, 1e-6 * visibility);
  }
}

TEST(Haze, ClosedFormMatchesTheIntegralAndThinsWithHeight) {
  const Haze haze = Haze::from_visibility(30000, 63);
  for (const auto& [a, b] : {std::pair{3000.0, 63.0}, {63.0, 3000.0}, {1500.0, 400.0}, {63.0, 63.5}, {5000.0, 4999.9}})
    // Relative 1e-7: the closed form's midpoint value for heights closer than a thousandth of a
    // scale height is within dz^2 / 24 < 4.2e-8 of the mean.
    EXPECT_NEAR(haze.mean_extinction_per_m(a, b), numeric_mean_extinction(haze, a, b), 1e-7 * haze.beta_ground_per_m)
        << a << " to " << b;
  // From 3000 m the line down to the ground crosses (1 - e^-2.45) / 2.45 = 0.373 of the haze
  // the same length along the ground does: the plain 10 km ahead keeps 61 % of its contrast
  // instead of 27 %, and the ground stays visible out to 80 km.
  const double down = haze.optical_depth(10000, 3000, 63), along = haze.optical_depth(10000, 63, 63);
  EXPECT_NEAR(down / along, (1 - std::exp(-2937.0 / 1200)) / (2937.0 / 1200), 1e-9);
  EXPECT_NEAR(std::exp(-down), 0.61, 0.01);
  EXPECT_NEAR(std::exp(-along), 0.27, 0.01);
  EXPECT_NEAR(haze.ground_visual_range_m(3000) / 1000, 80.4, 0.5);
}

TEST(SkyDome, HorizonRingHasExactlyTheFogColour) {
  const SkyColors colors = sky_colors(30 * kDeg, 20000);
  const osg::Vec3 sun(0.0f, 0.8f, 0.6f);
  osg::ref_ptr<osg::MatrixTransform> dome = make_sky_dome(colors, sun, 40000);
  auto* geometry = dome->getChild(0)->asGeometry();
  ASSERT_NE(geometry, nullptr);
  const auto* vertices = static_cast<const osg::Vec3Array*>(geometry->getVertexArray());
  const auto* rgba = static_cast<const osg::Vec4Array*>(geometry->getColorArray());
  int on_horizon = 0;
  for (std::size_t i = 0; i < vertices->size(); ++i) {
    if (std::abs((*vertices)[i].z()) > 1e-3f) continue;
    ++on_horizon;
    EXPECT_EQ((*rgba)[i], osg::Vec4(colors.horizon, 1.0f)) << i;
  }
  EXPECT_GT(on_horizon, 60);  // a whole ring
}

// Looking down through a hole in the terrain (the database's edge) shows hazy ground, not sky:
// below the horizon the dome darkens and loses its blue, more the steeper the view.
TEST(SkyDome, BelowTheHorizonItIsHazyGround) {
  const SkyColors colors = sky_colors(30 * kDeg, 20000);
  osg::ref_ptr<osg::MatrixTransform> dome = make_sky_dome(colors, osg::Vec3(0.0f, 0.8f, 0.6f), 40000);
  auto* geometry = dome->getChild(0)->asGeometry();
  ASSERT_NE(geometry, nullptr);
  const auto* vertices = static_cast<const osg::Vec3Array*>(geometry->getVertexArray());
  const auto* rgba = static_cast<const osg::Vec4Array*>(geometry->getColorArray());
  int below = 0, nadir = 0;
  for (std::size_t i = 0; i < vertices->size(); ++i) {
    const float down = -(*vertices)[i].z() / 40000;
    if (down < 0.05f) continue;
    ++below;
    const osg::Vec4& c = (*rgba)[i];
    EXPECT_LT(c.r(), colors.horizon.x());
    EXPECT_LT(c.b() / c.g(), colors.horizon.z() / colors.horizon.y()) << "less blue than the haze";
    if (down > 0.999f) {
      ++nadir;
      EXPECT_NEAR(c.g(), 0.25f * colors.horizon.y() + 0.75f * 0.55f * colors.horizon.y(), 1e-5f);
    }
  }
  EXPECT_GT(below, 4 * 60);  // whole rings down to the nadir
  EXPECT_GT(nadir, 0);
}

TEST(SkyColors, DayIsBrightAndBlueNightIsDark) {
  const SkyColors day = sky_colors(50 * kDeg, 40000), night = sky_colors(-30 * kDeg, 40000);
  EXPECT_GT(day.zenith.z(), day.zenith.x() + 0.2f);  // blue overhead
  EXPECT_GT(day.sun_diffuse.length(), 1.0f);
  EXPECT_EQ(night.sun_diffuse, osg::Vec3(0, 0, 0));
  EXPECT_LT(night.horizon.length(), 0.15f);
  // Haze whitens the horizon: less saturated at 5 km than at 60 km.
  const SkyColors hazy = sky_colors(50 * kDeg, 5000);
  auto saturation = [](const osg::Vec3& c) { return std::max({c.x(), c.y(), c.z()}) - std::min({c.x(), c.y(), c.z()}); };
  EXPECT_LT(saturation(hazy.horizon), saturation(sky_colors(50 * kDeg, 60000).horizon));
}

double covered_fraction(const osg::Image& image) {
  int covered = 0;
  for (int i = 0; i < image.s() * image.t(); ++i) covered += image.data()[i * 4 + 3] >= 128;
  return covered / double(image.s() * image.t());
}

TEST(CloudLayer, CoversTheFractionAskedFor) {
  for (double coverage : {0.1, 0.35, 0.8}) {
    const osg::ref_ptr<osg::Image> image = make_cloud_image(128, coverage, 7);
    // The threshold is the quantile of the noise; the soft edge moves the 50 % alpha contour a
    // little, so the covered fraction is within 0.08 of the coverage.
    EXPECT_NEAR(covered_fraction(*image), coverage, 0.08) << coverage;
  }
  EXPECT_EQ(covered_fraction(*make_cloud_image(64, 0.0, 7)), 0.0);
}

TEST(CloudLayer, TilesWithoutASeam) {
  const osg::ref_ptr<osg::Image> image = make_cloud_image(128, 0.5, 3);
  auto alpha = [&](int i, int j) { return double(image->data()[(j * image->s() + i) * 4 + 3]); };
  // The step across the wrap (last column to first) is no larger than steps inside the image.
  double wrap = 0, inside = 0;
  for (int j = 0; j < image->t(); ++j) {
    wrap += std::abs(alpha(image->s() - 1, j) - alpha(0, j));
    inside += std::abs(alpha(image->s() / 2, j) - alpha(image->s() / 2 - 1, j));
  }
  EXPECT_LT(wrap, 2.0 * inside + 1.0);
}

}  // namespace
}  // namespace fvss::scene
