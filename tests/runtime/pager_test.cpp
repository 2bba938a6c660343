// The pager over an analytic database: every tile the view needs loads and the view then draws
// exactly what selection asks for; the hard budget holds to within one tile on a long flight;
// a missing or corrupt tile is counted, reported once, never re-read, and its parent stays;
// deterministic runs repeat exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "runtime/paging/pager.h"
#include "runtime/paging/prediction.h"
#include "tests/runtime/support/paging_harness.h"

namespace {

using fvss::formats::TileKey;
using namespace fvss::paging;
using fvss::test::AnalyticDatabase;
using fvss::test::PagerRig;

const AnalyticDatabase& db() { return fvss::test::hills_database(); }

std::uint64_t largest_tile_bytes() {
  std::uint64_t most = 0;
  for (const auto& [key, tile] : db().tiles()) most = std::max(most, tile_memory(tile).total());
  return most;
}

// What a pager with everything loaded would draw.
std::vector<TileKey> ideal_selection(const ViewCamera& camera, const SelectionOptions& options = {}) {
  const fvss::test::AllResident all(db());
  const auto layout = QuadtreeLayout::from_manifest(db().manifest()).value();
  return select_tiles(layout, all, camera, view_frustum(camera), options).drawn;
}

// No drawn tile lies inside another: the drawn set is a cut, never a tile and its descendant.
void expect_cut(const std::vector<TileKey>& drawn) {
  const std::set<TileKey> keys(drawn.begin(), drawn.end());
  ASSERT_EQ(keys.size(), drawn.size()) << "a tile is drawn twice";
  for (TileKey key : drawn)
    while (key.level > 0) {
      key = key.parent();
      ASSERT_FALSE(keys.count(key)) << "a tile and its ancestor are both drawn";
    }
}

PagerOptions deterministic_options() {
  PagerOptions options;
  options.deterministic = LoadModel{};
  return options;
}

class PagerLoads : public ::testing::TestWithParam<bool> {};

TEST_P(PagerLoads, EveryTileTheViewNeedsLoadsAndTheViewIsTheIdealOne) {
  PagerOptions options;
  if (GetParam()) options.deterministic = LoadModel{};
  PagerRig rig = fvss::test::make_rig(db(), options);
  const ViewCamera camera = fvss::test::pilot_view(db(), 3000, 2500, 400, 0.8);
  ASSERT_TRUE(rig.settle(camera)) << "the view never completed";
  std::vector<TileKey> drawn = rig.pager->drawn(), ideal = ideal_selection(camera);
  std::sort(drawn.begin(), drawn.end());
  std::sort(ideal.begin(), ideal.end());
  EXPECT_EQ(drawn, ideal);
  const PagerStats& stats = rig.pager->stats();
  EXPECT_EQ(stats.requests_failed, 0u);
  EXPECT_EQ(stats.evictions, 0u) << "the default budget holds this view many times over";
  EXPECT_EQ(stats.requests_completed, stats.tiles_resident);
  EXPECT_EQ(stats.load_latency_s.size(), stats.tiles_resident);
  EXPECT_TRUE(std::all_of(stats.load_latency_s.begin(), stats.load_latency_s.end(), [](double s) { return s > 0; }));
  EXPECT_GT(stats.late_episodes, 0u) << "at start-up every tile is late";
  EXPECT_EQ(stats.late_tiles, 0u);
  EXPECT_EQ(stats.tiles_drawn, drawn.size());
  EXPECT_GT(stats.bytes_read, 0u);
  // Drawn tiles and their ancestors are all resident; the height query answers under the camera.
  for (const TileKey& key : drawn) EXPECT_NE(rig.pager->tile(key), nullptr);
  const auto h = rig.pager->heights()->height_at(camera.position_m.x, camera.position_m.y);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->ground.height_m, fvss::test::hills_m(camera.position_m.x, camera.position_m.y),
              db().manifest().levels[h->level].max_measured_error_m + 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ThreadedAndDeterministic, PagerLoads, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "Deterministic" : "Threaded"; });

TEST(Pager, HardBudgetHoldsWithinOneTileOnALongFlight) {
  // Room for a few views' worth of tiles, far less than the flight passes over.
  PagerOptions options = deterministic_options();
  options.budget_bytes = 6 << 20;
  PagerRig rig = fvss::test::make_rig(db(), options);
  const std::uint64_t one_tile = largest_tile_bytes();
  std::uint64_t peak = 0;
  // 250 km/h, 300 m above ground, diagonally across the database and back.
  const double speed = 250 / 3.6, dt = 1.0 / 30;
  for (double t = 0; t < 500; t += dt) {
    const double s = std::fmod(t * speed, 2 * 26000);
    const double along = s < 26000 ? s : 2 * 26000 - s;
    const double x = 1500 + along * 0.68, y = 1500 + along * 0.68;
    rig.step(fvss::test::pilot_view(db(), x, y, 300, s < 26000 ? M_PI / 4 : -3 * M_PI / 4), dt);
    const PagerStats& stats = rig.pager->stats();
    ASSERT_LE(stats.resident_bytes(), options.budget_bytes + one_tile) << "at t = " << t << " s";
    peak = std::max(peak, stats.resident_bytes());
    if (t > 5) {
      ASSERT_FALSE(rig.pager->drawn().empty());
    }
    expect_cut(rig.pager->drawn());
  }
  const PagerStats& stats = rig.pager->stats();
  EXPECT_GT(stats.evictions, 100u) << "the flight must press against the budget";
  EXPECT_GT(peak, options.budget_bytes * 9 / 10) << "the budget is used, not left idle";
  EXPECT_EQ(stats.peak_bytes, peak);
  // Stopped anywhere, the view then completes within the budget.
  const ViewCamera hold = fvss::test::pilot_view(db(), 9000, 12000, 300, 2.0);
  EXPECT_TRUE(rig.settle(hold));
  EXPECT_LE(rig.pager->stats().resident_bytes(), options.budget_bytes + one_tile);
}

TEST(Pager, MissingAndCorruptTilesAreReportedOnceAndTheirParentStays) {
  const ViewCamera camera = fvss::test::pilot_view(db(), 3000, 2500, 400, 0.8);
  // Two tiles the ideal view draws at level >= 3: one absent, one corrupt.
  std::vector<TileKey> victims;
  for (const TileKey& key : ideal_selection(camera))
    if (key.level >= 3 && (victims.empty() || victims[0].parent() != key.parent())) victims.push_back(key);
  ASSERT_GE(victims.size(), 2u);
  victims.resize(2);
  PagerRig rig = fvss::test::make_rig(db(), deterministic_options(), [&](fvss::test::AnalyticLoader& loader) {
    loader.missing.insert(victims[0]);
    loader.corrupt.insert(victims[1]);
  });
  ASSERT_TRUE(rig.settle(camera));
  for (int i = 0; i < 200; ++i) rig.step(camera);
  EXPECT_EQ(rig.pager->stats().requests_failed, 2u);
  ASSERT_EQ(rig.warnings->size(), 2u) << "one line per bad tile, however many frames pass";
  for (int i = 0; i < 2; ++i) {
    const std::string path = fvss::formats::tile_path(victims[i]);
    EXPECT_EQ(rig.loader->loads(victims[i]), 1) << path << " is read once, never retried";
    const auto line = std::find_if(rig.warnings->begin(), rig.warnings->end(),
                                   [&](const std::string& w) { return w.find(path) != std::string::npos; });
    ASSERT_NE(line, rig.warnings->end()) << path << " is not reported";
    EXPECT_NE(line->find(i == 0 ? "no such file" : "bad magic"), std::string::npos) << *line;
    const auto& drawn = rig.pager->drawn();
    EXPECT_NE(std::find(drawn.begin(), drawn.end(), victims[i].parent()), drawn.end())
        << "the parent of " << path << " stays on screen";
  }
  expect_cut(rig.pager->drawn());
}

TEST(Pager, AMisplacedTileIsRejectedLikeACorruptOne) {
  // The loader answers tiles/3/2/1.fvt with the tile of 3/2/2: the pager must not draw it.
  struct Swapping final : TileLoader {
    explicit Swapping(const AnalyticDatabase& d) : inner(d) {}
    fvss::test::AnalyticLoader inner;
    fvss::Result<LoadedTile> load(const TileKey& key) override {
      return inner.load(key == TileKey{3, 2, 1} ? TileKey{3, 2, 2} : key);
    }
  };
  auto warnings = std::make_shared<std::vector<std::string>>();
  PagerOptions options = deterministic_options();
  options.warn = [warnings](const std::string& line) { warnings->push_back(line); };
  Pager pager(QuadtreeLayout::from_manifest(db().manifest()).value(), std::make_shared<Swapping>(db()), options);
  const ViewCamera camera = fvss::test::pilot_view(db(), 3000, 2500, 400, 0.8);
  for (int i = 0; i < 600; ++i) pager.update({i / 60.0, camera, {}});
  ASSERT_EQ(warnings->size(), 1u);
  EXPECT_NE(warnings->at(0).find("tiles/3/2/1.fvt: holds tile 3/2/2"), std::string::npos) << warnings->at(0);
  EXPECT_EQ(pager.tile({3, 2, 1}), nullptr);
}

TEST(Pager, DeterministicRunsRepeatExactly) {
  const auto run = [] {
    PagerOptions options = deterministic_options();
    options.budget_bytes = 8 << 20;
    PagerRig rig = fvss::test::make_rig(db(), options);
    std::vector<std::vector<TileKey>> drawn;
    std::vector<std::uint64_t> counters;
    for (int i = 0; i < 1800; ++i) {
      const double x = 1500 + i * 2.3;
      const auto camera = fvss::test::pilot_view(db(), x, 4000, 300, 0.1 + i * 0.0005);
      const auto ahead = predict_cameras(camera, {70, 0, 0}, 0.0, 10, 4);
      rig.step(camera, 1.0 / 60, ahead);
      drawn.push_back(rig.pager->drawn());
      const PagerStats& s = rig.pager->stats();
      for (std::uint64_t v : {s.requests_issued, s.requests_completed, s.requests_cancelled, s.evictions,
                              s.resident_bytes(), std::uint64_t(s.late_tiles), s.late_episodes})
        counters.push_back(v);
    }
    return std::pair(drawn, counters);
  };
  const auto first = run(), second = run();
  EXPECT_EQ(first.second, second.second);
  EXPECT_TRUE(first.first == second.first) << "the drawn sets differ between two identical runs";
}

}  // namespace
