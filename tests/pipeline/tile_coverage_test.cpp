// Which tiles exist when the sources cover only part of the data box: a coarse tile exists when
// any finest tile below it does, the manifest's runs give back the same tiles, and runs that
// leave the plan's grid are refused (a manifest edited by hand or damaged).
#include <gtest/gtest.h>

#include "formats/tile_key.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/plan/tile_coverage.h"

namespace fvss::pipeline {
namespace {

TEST(TileCoverage, ACoarseTileExistsWhenOneFinestTileBelowItDoes) {
  TileCoverage c(3, 6, 5);  // 8 x 8 tiles at level 3, of which the data box holds 6 x 5
  c.cover(5, 4);
  EXPECT_TRUE(c.covers({3, 5, 4}));
  EXPECT_FALSE(c.covers({3, 4, 4}));
  EXPECT_TRUE(c.covers({2, 2, 2}));
  EXPECT_FALSE(c.covers({2, 0, 0}));
  EXPECT_TRUE(c.covers({1, 1, 1}));
  EXPECT_FALSE(c.covers({1, 0, 1}));
  EXPECT_TRUE(c.covers({0, 0, 0}));
  EXPECT_FALSE(c.covers({3, 6, 4})) << "beyond the data box";
  EXPECT_FALSE(c.covers({4, 10, 8})) << "below the finest level";
  EXPECT_EQ(c.finest_count(), 1u);
}

TEST(TileCoverage, RunsJoinNeighboursAndRoundTrip) {
  TileCoverage c(2, 4, 3);
  for (std::uint32_t x : {0u, 1u, 3u}) c.cover(x, 0);
  c.cover(2, 2);
  const std::vector<formats::TileRun> expected{{0, 0, 2}, {0, 3, 4}, {2, 2, 3}};
  EXPECT_EQ(c.runs(), expected);
  auto back = TileCoverage::from_runs(2, 4, 3, expected);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->runs(), expected);
  EXPECT_EQ(back->finest_count(), 4u);
}

TEST(TileCoverage, RunsBeyondTheGridAreRefused) {
  EXPECT_FALSE(TileCoverage::from_runs(2, 4, 3, {{0, 2, 5}}).ok());
  EXPECT_FALSE(TileCoverage::from_runs(2, 4, 3, {{3, 0, 1}}).ok());
  const auto e = TileCoverage::from_runs(2, 4, 3, {{1, 3, 9}});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "tile run [1, 3, 9] leaves the finest level's 4 x 3 tiles");
}

TEST(TileCoverage, ThePlanListsOnlyCoveredTiles) {
  SurfaceInfo surface;
  surface.data_max_x_m = 4 * 256 * 10.0;
  surface.data_max_y_m = 4 * 256 * 10.0;
  surface.native_spacing_m = 10;
  auto plan = make_plan(surface, {10.0, 1.0});
  ASSERT_TRUE(plan.ok()) << plan.error();
  ASSERT_EQ(plan->finest_level, 2);
  EXPECT_EQ(plan->tiles_of_level(2).size(), 16u) << "no coverage yet: the whole data box";
  auto coverage = std::make_shared<TileCoverage>(2, plan->finest_tile_columns(), plan->finest_tile_rows());
  coverage->cover(0, 0);
  coverage->cover(3, 3);
  plan->coverage = coverage;
  const std::vector<formats::TileKey> finest{{2, 0, 0}, {2, 3, 3}};
  EXPECT_EQ(plan->tiles_of_level(2), finest);
  const std::vector<formats::TileKey> middle{{1, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(plan->tiles_of_level(1), middle);
  const std::vector<formats::TileKey> under_root{{1, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(plan->children_with_data({0, 0, 0}), under_root);
  EXPECT_FALSE(plan->has_data({2, 1, 0}));
}

}  // namespace
}  // namespace fvss::pipeline
