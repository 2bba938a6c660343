// Paging policies in deterministic mode: predictive prefetch along the predicted path leaves
// fewer and shorter late tiles than the reactive (camera-only) pager on the same flight; stale
// requests are cancelled when the view jumps; the reactive pager expires unused tiles beyond
// OpenSceneGraph's 300 while the predictive one keeps what its budget allows; the height query
// stays correct while another thread reads it during paging.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <thread>

#include "runtime/paging/pager.h"
#include "runtime/paging/prediction.h"
#include "tests/runtime/support/paging_harness.h"

namespace {

using fvss::formats::TileKey;
using namespace fvss::paging;
using fvss::test::AnalyticDatabase;
using fvss::test::PagerRig;

const AnalyticDatabase& db() { return fvss::test::hills_database(); }

// A slow disk: 40 ms a tile, so a camera-driven pager falls behind at 250 km/h.
PagerOptions slow_disk(PagerPolicy policy) {
  PagerOptions options;
  options.policy = policy;
  options.deterministic = LoadModel{0.040, 20e-9};
  return options;
}

struct FlightResult {
  PagerStats stats;
};

// Low and fast, straight east across the database after a settled start.
FlightResult fly_east(PagerPolicy policy) {
  PagerRig rig = fvss::test::make_rig(db(), slow_disk(policy));
  const double speed = 250 / 3.6, dt = 1.0 / 60, y = 7000;
  const auto camera_at = [&](double x) { return fvss::test::pilot_view(db(), x, y, 300, 0.0); };
  EXPECT_TRUE(rig.settle(camera_at(1000)));
  rig.pager->reset_statistics();
  for (double t = 0; t < 200; t += dt) {
    const ViewCamera camera = camera_at(1000 + speed * t);
    const auto ahead = predict_cameras(camera, {speed, 0, 0}, 0.0, 10.0, 5);
    rig.step(camera, dt, ahead);
  }
  return {rig.pager->stats()};
}

TEST(PagerPolicy, PredictivePrefetchIsLessLateThanReactive) {
  const FlightResult predictive = fly_east(PagerPolicy::kPredictive);
  const FlightResult reactive = fly_east(PagerPolicy::kReactive);
  EXPECT_GT(reactive.stats.late_episodes, 0u) << "the flight must be hard enough for a camera-driven pager";
  EXPECT_LT(predictive.stats.late_episodes, reactive.stats.late_episodes);
  EXPECT_LT(predictive.stats.late_time_total_s, reactive.stats.late_time_total_s / 2);
  EXPECT_GT(predictive.stats.requests_issued, reactive.stats.requests_issued) << "prefetch reads ahead";
}

TEST(PagerPolicy, AJumpCancelsTheRequestsOfTheOldView) {
  PagerRig rig = fvss::test::make_rig(db(), slow_disk(PagerPolicy::kReactive));
  const ViewCamera high = fvss::test::pilot_view(db(), 3000, 3000, 3000, 0.5);
  ASSERT_TRUE(rig.settle(high));
  // Down low, the view wants many finer tiles; the slow disk has loaded few of them yet.
  const ViewCamera low = fvss::test::pilot_view(db(), 3000, 3000, 100, 0.5, 0.5);
  for (int i = 0; i < 4; ++i) rig.step(low);
  const std::size_t queued_low = rig.pager->stats().queued[0];
  ASSERT_GE(queued_low, 4u);
  std::map<TileKey, int> loads_before;
  for (const auto& [key, tile] : db().tiles()) loads_before[key] = rig.loader->loads(key);
  const std::uint64_t cancelled_before = rig.pager->stats().requests_cancelled;
  // Far away, looking away from the old view.
  const ViewCamera there = fvss::test::pilot_view(db(), 17000, 17000, 300, 0.8);
  rig.step(there);
  // The two lanes may take a request each before the update's queue rewrite; the rest are cancelled.
  EXPECT_GE(rig.pager->stats().requests_cancelled - cancelled_before, queued_low - 2);
  ASSERT_TRUE(rig.settle(there));
  // Of the old view's tiles, only those already in flight at the jump were read after it.
  int read_after_jump = 0;
  for (const auto& [key, tile] : db().tiles())
    if (tile.origin_x_m < 8000 && tile.origin_y_m < 8000 && key.level >= 4)
      read_after_jump += rig.loader->loads(key) - loads_before[key];
  EXPECT_LE(read_after_jump, 2) << "more than the two lanes' loads in flight";
}

TEST(PagerPolicy, ReactiveExpiresUnusedTilesBeyondThreeHundredPredictiveKeepsThem) {
  const auto resident_after_tour = [](PagerPolicy policy) {
    PagerRig rig = fvss::test::make_rig(db(), slow_disk(policy));
    for (double x = 1000; x < 19000; x += 2000) {
      const ViewCamera camera = fvss::test::pilot_view(db(), x, 10000, 200, 0.3);
      EXPECT_TRUE(rig.settle(camera));
    }
    for (int i = 0; i < 30; ++i) rig.step(fvss::test::pilot_view(db(), 19000, 10000, 200, 0.3));
    return rig.pager->stats();
  };
  const PagerStats reactive = resident_after_tour(PagerPolicy::kReactive);
  const PagerStats predictive = resident_after_tour(PagerPolicy::kPredictive);
  EXPECT_LE(reactive.tiles_resident, kReactiveMaxResidentTiles);
  EXPECT_GT(reactive.evictions, 0u);
  EXPECT_GT(predictive.tiles_resident, kReactiveMaxResidentTiles) << "the budget has room: nothing expires";
  EXPECT_EQ(predictive.evictions, 0u);
}

TEST(PagerPolicy, HeightQueryIsRightWhileAnotherThreadReadsDuringPaging) {
  PagerOptions options = slow_disk(PagerPolicy::kPredictive);
  options.budget_bytes = 10 << 20;  // the view needs 7 MiB: evictions while the reader reads
  PagerRig rig = fvss::test::make_rig(db(), options);
  const auto heights = rig.pager->heights();
  std::atomic<bool> done{false};
  std::atomic<double> x_now{2000};
  std::atomic<int> answered{0}, wrong{0};
  std::thread reader([&] {
    while (!done) {
      // On the finest sample grid, where the source (and so the measured error) is defined.
      const double spacing = db().sample_spacing_m();
      const double x = std::round(x_now.load() / spacing) * spacing, y = 5000;
      if (const auto h = heights->height_at(x, y)) {
        ++answered;
        // Within the answering level's worst measured error of the source.
        if (std::abs(h->ground.height_m - fvss::test::hills_m(x, y)) > db().manifest().levels[h->level].max_measured_error_m + 1e-3)
          ++wrong;
      }
    }
  });
  for (double t = 0; t < 120; t += 1.0 / 60) {
    x_now = 2000 + 120 * t;
    rig.step(fvss::test::pilot_view(db(), x_now, 5000, 150, 0.0));
  }
  done = true;
  reader.join();
  EXPECT_GT(answered.load(), 1000);
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(rig.pager->stats().evictions, 0u);
  // Under a settled view the answer comes from the finest level.
  const ViewCamera camera = fvss::test::pilot_view(db(), 9000, 9000, 100, 0.0);
  ASSERT_TRUE(rig.settle(camera));
  const auto h = heights->height_at(9000, 9000);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->level, db().manifest().levels.size() - 1);
  EXPECT_FALSE(heights->height_at(-10, 9000).has_value()) << "outside the database";
}

}  // namespace
