// Headless paging measurement over a small database the test builds: the budget holds to within
// one tile, every tile the route needs loads, deterministic runs repeat exactly, a recorded
// trajectory is replayed where it was recorded, a corrupt or missing tile is counted and the
// run completes, and fvss-fly --headless writes a complete report or one clear error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "runtime/flight/app_config.h"
#include "runtime/measure/headless_report.h"
#include "runtime/measure/headless_run.h"
#include "runtime/paging/database_loader.h"
#include "tests/measure/test_databases.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;

std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

struct Hills {
  fs::path dir = scratch_dir("headless_" + test_name());
  fs::path database = build_hills_database(dir);
  fs::path route_file = write_hills_route(dir);

  measure::HeadlessRoute route(const std::string& paging = R"({"budget_MiB": 64})") const {
    const flight::AppConfig config = flight::load_app_config(write_test_config(dir, database, paging)).value();
    return measure::load_route(config, route_file).value();
  }
};

measure::HeadlessOptions deterministic(std::uint64_t budget_bytes) {
  measure::HeadlessOptions o;
  o.deterministic = true;
  o.budget_bytes = budget_bytes;
  o.frame_step_s = 0.1;
  o.warn = [](const std::string&) {};
  return o;
}

// The largest resident cost of any tile of the database, from the tiles themselves.
std::uint64_t largest_tile_bytes(const fs::path& database) {
  auto db = paging::open_paged_database(database).value();
  std::uint64_t largest = 0;
  for (const auto& entry : fs::recursive_directory_iterator(database / "tiles")) {
    if (entry.path().extension() != ".fvt") continue;
    const fs::path rel = entry.path().lexically_relative(database / "tiles");
    auto it = rel.begin();
    formats::TileKey key;
    key.level = std::stoi((it++)->string());
    key.x = static_cast<std::uint32_t>(std::stoul((it++)->string()));
    key.y = static_cast<std::uint32_t>(std::stoul(it->stem().string()));
    const auto loaded = db.loader->load(key);
    EXPECT_TRUE(loaded) << loaded.error();
    if (loaded) largest = std::max(largest, paging::tile_memory(*loaded->tile).total());
  }
  return largest;
}

TEST(Headless, BudgetIsNeverExceededByMoreThanOneTileAndEvictionsKeepItSo) {
  const Hills hills;
  const std::uint64_t largest = largest_tile_bytes(hills.database);
  // What the route holds with room to spare, then a third of it: the pager must evict.
  const auto roomy = measure::run_headless(hills.route(), deterministic(std::uint64_t{1} << 30)).value();
  const std::uint64_t needed = roomy.flight->pager().stats().peak_bytes;
  ASSERT_GT(needed, 4 * largest) << "the route should need several tiles";
  const std::uint64_t budget = needed / 3;
  const auto tight = measure::run_headless(hills.route(), deterministic(budget)).value();
  const auto& stats = tight.flight->pager().stats();
  EXPECT_GT(stats.evictions, 0u);
  EXPECT_LE(stats.peak_bytes, budget + largest);
  for (const measure::FrameRecord& r : tight.flight->records()) ASSERT_LE(r.resident_bytes, budget + largest) << r.time_s;
  EXPECT_TRUE(tight.end_complete);
}

TEST(Headless, EveryTileTheRouteNeedsLoadsUnderATightBudget) {
  const Hills hills;
  const auto probe = measure::run_headless(hills.route(), deterministic(std::uint64_t{1} << 30)).value();
  // Room for what one view needs (a third is less than some views need: the pager then holds
  // the budget and leaves the view coarse, as it should) but not for the whole route.
  const std::uint64_t budget = probe.flight->pager().stats().peak_bytes / 2;
  auto flight = measure::HeadlessFlight::create(hills.route(), deterministic(budget)).value();
  ASSERT_TRUE(flight->settle(measure::kSpinUpLimit_s, 0));
  flight->start_route();
  // Every 15 s of the route the aircraft is held: the view completes there, nothing it needs is
  // left unloaded (the tiles of a hold are what the route needs at that point).
  int holds = 0;
  for (double next_hold_s = 15; !flight->route_done();) {
    flight->frame(true, 1);
    if (flight->clock_s() - flight->route_start_s() < next_hold_s) continue;
    next_hold_s += 15;
    ++holds;
    const auto& st = flight->pager().stats();
    EXPECT_TRUE(flight->settle(60, 1)) << "held at t = " << flight->clock_s() << ": " << st.late_tiles << " late, "
                                       << st.in_flight << " loading, " << st.queued[0] << " queued, "
                                       << st.resident_bytes() << " of " << budget << " bytes";
    EXPECT_TRUE(flight->pager().view_complete());
  }
  EXPECT_GT(holds, 10);
  EXPECT_EQ(flight->pager().stats().requests_failed, 0u);
  EXPECT_GT(flight->pager().stats().evictions, 0u);
}

TEST(Headless, DeterministicRunsRepeatExactly) {
  const Hills hills;
  const auto budget = std::uint64_t{24} << 20;
  const auto a = measure::run_headless(hills.route(), deterministic(budget)).value();
  const auto b = measure::run_headless(hills.route(), deterministic(budget)).value();
  EXPECT_EQ(measure::headless_summary(a)["paging"].dump(), measure::headless_summary(b)["paging"].dump());
  ASSERT_EQ(a.flight->records().size(), b.flight->records().size());
  for (std::size_t i = 0; i < a.flight->records().size(); ++i) {
    const measure::FrameRecord &x = a.flight->records()[i], &y = b.flight->records()[i];
    ASSERT_EQ(x.east_m, y.east_m) << i;
    ASSERT_EQ(x.resident_bytes, y.resident_bytes) << i;
    ASSERT_EQ(x.late_tiles, y.late_tiles) << i;
    ASSERT_EQ(x.issued, y.issued) << i;
    ASSERT_EQ(x.cancelled, y.cancelled) << i;
    ASSERT_EQ(x.latency_max_s, y.latency_max_s) << i;
  }
  EXPECT_GT(a.flight->pager().stats().requests_completed, 20u);
}

TEST(Headless, RecordedTrajectoryIsReplayedWhereItWasRecorded) {
  const Hills hills;
  const fs::path csv = hills.dir / "track.csv";
  {
    std::ofstream out(csv);
    out << "time_s,east_m,north_m,altitude_m,yaw_deg,pitch_deg,roll_deg\n";
    for (int i = 0; i <= 60; ++i) out << i << "," << -5000 + 150 * i << "," << -2000 + 50 * i << ",1500,71.57,0,0\n";
  }
  const fs::path route_file = hills.dir / "replay.json";
  std::ofstream(route_file) << R"({"format": "fvss-route-1", "trajectory_csv": "track.csv"})";
  const flight::AppConfig config = flight::load_app_config(write_test_config(hills.dir, hills.database)).value();
  const auto result = measure::run_headless(measure::load_route(config, route_file).value(), deterministic(64 << 20)).value();
  EXPECT_NEAR(result.route_s, 60, 0.1);
  for (const measure::FrameRecord& r : result.flight->records()) {
    const double t = std::min(r.time_s, 60.0);
    // Linear between rows that are linear: exact but for rounding.
    ASSERT_NEAR(r.east_m, -5000 + 150 * t, 1e-6) << r.time_s;
    ASSERT_NEAR(r.north_m, -2000 + 50 * t, 1e-6) << r.time_s;
    ASSERT_EQ(r.altitude_m, 1500);
  }
  EXPECT_NEAR(result.flight->records().back().distance_m, 60 * std::hypot(150, 50), 1);
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(Headless, FvssFlyWritesTheWholeReport) {
  const Hills hills;
  const fs::path config = write_test_config(hills.dir, hills.database);
  const fs::path report = hills.dir / "report";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--headless", "--route", hills.route_file.string(),
                                            "--report", report.string(), "--deterministic", "--pager", "reactive",
                                            "--budget", "48M", "--frame-step", "0.1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("hills test route (reactive, budget 48 MiB, deterministic)"), std::string::npos) << r.out;
  for (const char* file : {"frames.csv", "tiles.csv", "memory.png", "latency.png", "late.png", "map.png"})
    EXPECT_GT(fs::file_size(report / file), 1000u) << file;
  const nlohmann::json s = read_json(report / "summary.json");
  EXPECT_EQ(s["pager"], "reactive");
  EXPECT_EQ(s["budget_bytes"], 48u << 20);
  const nlohmann::json& p = s["paging"];
  for (const char* key : {"late_tiles", "late_time_total_s", "peak_resident_bytes", "evictions", "bytes_read", "latency_ms"})
    EXPECT_TRUE(p.contains(key)) << key;
  for (const char* key : {"p50", "p95", "p99"}) EXPECT_GE(p["latency_ms"][key].get<double>(), 2.0) << key;  // the model's 2 ms a tile
  EXPECT_TRUE(s["machine"].contains("peak_rss_bytes"));
  EXPECT_GT(p["bytes_read"].get<double>(), 0);
  EXPECT_TRUE(p["end_view_complete"].get<bool>());
  std::ifstream latency(report / "latency.csv");
  int latency_lines = 0;
  for (std::string line; std::getline(latency, line);) ++latency_lines;
  EXPECT_EQ(latency_lines, 1 + p["latency_ms"]["count"].get<int>());
  // The CSV has a row per frame: 0.1 s frames over the route.
  std::ifstream frames(report / "frames.csv");
  int lines = 0;
  for (std::string line; std::getline(frames, line);) ++lines;
  EXPECT_GT(lines, p["route_s"].get<double>() / 0.1);
}

TEST(Headless, CorruptAndMissingTilesAreCountedAndTheRunCompletes) {
  const Hills hills;
  const fs::path db = hills.dir / "damaged";
  fs::copy(hills.database, db, fs::copy_options::recursive);
  // Two tiles of level 1 (every route over the database needs the level below the root).
  std::ofstream(db / "tiles/1/0/0.fvt", std::ios::binary | std::ios::trunc) << "not a tile";
  fs::remove(db / "tiles/1/1/1.fvt");
  const fs::path config = write_test_config(hills.dir, db);
  const fs::path report = hills.dir / "report";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--headless", "--route", hills.route_file.string(),
                                            "--report", report.string(), "--deterministic", "--frame-step", "0.1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tiles/1/0/0.fvt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tiles/1/1/1.fvt"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 2) << r.err;  // each once
  const nlohmann::json s = read_json(report / "summary.json");
  EXPECT_EQ(s["paging"]["tiles_failed"].get<int>(), 2);
  EXPECT_NE(r.out.find("2 tiles failed"), std::string::npos) << r.out;
  EXPECT_TRUE(s["paging"]["end_view_complete"].get<bool>());  // the coarser tile stays on screen
}

TEST(Headless, BadInvocationsAreOneClearError) {
  const Hills hills;
  const fs::path config = write_test_config(hills.dir, hills.database);
  const fs::path bad_route = hills.dir / "bad.json";
  std::ofstream(bad_route) << R"({"format": "fvss-route-1", "duration_s": "long"})";
  const fs::path stale = hills.dir / "stale-report";
  fs::create_directories(stale);
  std::ofstream(stale / "summary.json") << "{}";
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{config.string(), "--headless"}, "--headless needs --route"},
      {{config.string(), "--route", bad_route.string()}, "bad.json: duration_s"},  // in the viewer
      {{config.string(), "--headless", "--route", bad_route.string(), "--report", stale.string()}, "bad.json: duration_s"},
      {{config.string(), "--headless", "--route", (hills.dir / "absent.json").string()}, "absent.json"},
      {{config.string(), "--headless", "--route", hills.route_file.string(), "--pager", "lazy"}, "--pager: 'lazy'"},
      {{config.string(), "--headless", "--route", hills.route_file.string(), "--budget", "lots"}, "--budget: 'lots'"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = run_process(FVSS_FLY_EXE, args);
    EXPECT_EQ(r.exit_code, 1) << args.back();
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("fvss-fly: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  // A failed run leaves no summary that would pass for a new one: the bad route failed before
  // the report, and the stale summary is still the user's own.
  EXPECT_EQ(read_json(stale / "summary.json").dump(), "{}");
}

}  // namespace
}  // namespace fvss::test
