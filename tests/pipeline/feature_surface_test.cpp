// The surface a feature gives the terrain (pipeline/features/feature_surface.h): ZYTX's runway
// follows its surveyed profile from 52.1 m to 60.0 m and is level across its width; a level
// apron is level; the blend into the terrain is continuous at both edges of the band, with a
// hole in a lake left to the terrain.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/features/feature_surface.h"
#include "pipeline/ingest/feature_reader.h"
#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {
namespace {

Feature square(double x0, double y0, double size, FeatureClass kind) {
  Feature f;
  f.kind = kind;
  f.name = "square";
  f.polygon.push_back({{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}});
  return f;
}

TEST(FeatureSurface, TheRunwayFollowsItsProfileAndIsLevelAcross) {
  auto set = read_features(std::string(FVSS_SOURCE_DIR) + "/data/features/shenyang_zytx.geojson", std::nullopt,
                           local_tmerc_frame(41.8, 123.55));
  ASSERT_TRUE(set.ok()) << set.error();
  const Feature& runway = set->features[0];
  const FeatureSurface s(runway, 0.0, 100.0);
  const auto& t06 = runway.profile[0].at;
  const auto& t24 = runway.profile[1].at;
  const auto along = [&](double t, double across) {
    const double dx = t24.x_m - t06.x_m, dy = t24.y_m - t06.y_m, l = std::hypot(dx, dy);
    return formats::FramePoint{t06.x_m + t * dx - across * dy / l, t06.y_m + t * dy + across * dx / l};
  };
  EXPECT_NEAR(s.surface_m(along(0.001, 0), 500.0), 52.1 + 0.001 * 7.9, 1e-9) << "threshold 06, whatever the terrain";
  EXPECT_NEAR(s.surface_m(along(0.5, 0), 500.0), 0.5 * (52.1 + 60.0), 1e-9);
  EXPECT_NEAR(s.surface_m(along(0.999, 0), -5.0), 52.1 + 0.999 * 7.9, 1e-9);
  for (double t : {0.1, 0.37, 0.8}) {
    EXPECT_TRUE(s.contains(along(t, 22.0)));
    EXPECT_TRUE(s.contains(along(t, -22.0)));
    EXPECT_NEAR(s.surface_m(along(t, 22.0), 0.0), s.surface_m(along(t, -22.0), 1000.0), 1e-9) << "level across";
  }
  EXPECT_FALSE(s.contains(along(0.5, 30.0)));
  EXPECT_DOUBLE_EQ(s.surface_m(along(0.5, 22.5 + 101.0), 77.0), 77.0) << "beyond the band, the terrain";
}

TEST(FeatureSurface, TheBandBlendsContinuouslyAtBothEdges) {
  Feature apron = square(0, 0, 100, FeatureClass::kApron);
  apron.elevation_m = 50.0;
  const FeatureSurface s(apron, 0.0, 40.0);
  EXPECT_DOUBLE_EQ(s.surface_m({50, 50}, 80.0), 50.0);
  EXPECT_DOUBLE_EQ(s.surface_m({100, 50}, 80.0), 50.0) << "on the edge: the rule";
  EXPECT_NEAR(s.surface_m({100 + 1e-9, 50}, 80.0), 50.0, 1e-6) << "just outside: still the rule";
  EXPECT_NEAR(s.surface_m({120, 50}, 80.0), 65.0, 1e-12) << "mid-band: half way (smoothstep(0.5) = 0.5)";
  EXPECT_NEAR(s.surface_m({140 - 1e-9, 50}, 80.0), 80.0, 1e-6) << "the band's outer edge: the terrain";
  // Zero slope at both ends of the band: a finite difference there is small against the mean slope.
  const double mean_slope = 30.0 / 40.0;
  EXPECT_LT(std::abs(s.surface_m({100.01, 50}, 80.0) - 50.0) / 0.01, 0.01 * mean_slope);
  EXPECT_LT(std::abs(80.0 - s.surface_m({139.99, 50}, 80.0)) / 0.01, 0.01 * mean_slope);
  // Without elevation_m the caller's level.
  const FeatureSurface level(square(0, 0, 10, FeatureClass::kTaxiway), 61.5, 10.0);
  EXPECT_DOUBLE_EQ(level.surface_m({5, 5}, 0.0), 61.5);
}

TEST(FeatureSurface, AnIslandInALakeKeepsItsTerrain) {
  Feature lake = square(0, 0, 100, FeatureClass::kWater);
  lake.elevation_m = 12.0;
  lake.polygon.push_back({{40, 40}, {40, 60}, {60, 60}, {60, 40}});  // a clockwise hole
  const FeatureSurface s(lake, 0.0, 5.0);
  EXPECT_DOUBLE_EQ(s.surface_m({10, 10}, 30.0), 12.0);
  EXPECT_FALSE(s.contains({50, 50}));
  EXPECT_DOUBLE_EQ(s.surface_m({50, 50}, 30.0), 30.0) << "the island's middle, 10 m from the shore";
  EXPECT_DOUBLE_EQ(s.surface_m({40, 50}, 30.0), 12.0) << "its shore is the lake's edge";
}

}  // namespace
}  // namespace fvss::pipeline
