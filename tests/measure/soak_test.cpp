// Soaks: the verdict's arithmetic on made-up records (a leak, a leaked file, loads getting
// slower each fail; a flat flight passes), and a short real soak (the version of `make soak`
// that runs in make test): the hills database crossed back and forth for 240 simulated
// seconds at 12 times real time, the real loader threads, a budget that forces eviction.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/measure/soak_report.h"
#include "tests/measure/test_databases.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;
using fvss::measure::FrameRecord;
using fvss::test::count_of;

// One record a second for `seconds`, 300 MiB resident, 12 files, a load a second of 20 ms.
struct Flight {
  std::vector<FrameRecord> records;
  std::vector<double> latencies;
  explicit Flight(int seconds) {
    for (int t = 0; t <= seconds; ++t) {
      FrameRecord r;
      r.phase = 1;
      r.time_s = t;
      r.rss_bytes = 300u << 20;
      r.resident_bytes = 100u << 20;
      r.open_files = 12 + t % 3;  // loaders in flight
      r.loads_before = latencies.size();
      r.loads_ready = 1;
      latencies.push_back(0.02);
      records.push_back(r);
    }
  }
  fvss::measure::SoakReport judge() const { return fvss::measure::soak_report(records, latencies, 600); }
};

TEST(SoakReport, AFlatFlightIsSound) {
  const Flight f(7200);
  const auto r = f.judge();
  EXPECT_TRUE(r.failures.empty()) << fvss::measure::describe_soak(r);
  EXPECT_NEAR(r.rss_slope_bytes_per_h, 0, 1);
  EXPECT_NEAR(r.first.latency_p99_s, 0.02, 1e-12);
  EXPECT_EQ(r.first.to_s - r.first.from_s, 1800);  // half-hour windows once the flight allows
}

TEST(SoakReport, ALeakOfAMegabyteAMinuteFails) {
  Flight f(7200);
  for (auto& r : f.records) r.rss_bytes += static_cast<std::uint64_t>(r.time_s / 60) << 20;
  const auto r = f.judge();
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.front().find("resident memory grew"), std::string::npos) << r.failures.front();
  EXPECT_NEAR(r.rss_slope_bytes_per_h / 1048576, 60, 0.5);
}

TEST(SoakReport, TheRecordersOwnGrowthIsNotALeak) {
  Flight f(7200);
  for (auto& r : f.records) {
    r.recorder_bytes = static_cast<std::uint64_t>(r.time_s) * 240;
    r.rss_bytes += r.recorder_bytes;
    r.heap_bytes = (20u << 20) + r.recorder_bytes;  // the records are on the heap too
  }
  const auto r = f.judge();
  EXPECT_TRUE(r.failures.empty());
  EXPECT_NEAR(r.heap_slope_bytes_per_h, 0, 1);
  EXPECT_NEAR(r.rss_slope_bytes_per_h, 0, 1);
}

TEST(SoakReport, ALeakedFileAMinuteFails) {
  Flight f(7200);
  for (auto& r : f.records) r.open_files += static_cast<int>(r.time_s / 60);
  const auto r = f.judge();
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.back().find("open files grew"), std::string::npos) << r.failures.back();
}

TEST(SoakReport, LoadsGettingSlowerFail) {
  Flight f(7200);
  for (std::size_t k = 0; k < f.latencies.size(); ++k) f.latencies[k] = 0.02 + 0.5 * k / 3600.0;  // 20 ms to 1 s
  const auto r = f.judge();
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.front().find("load latency grew"), std::string::npos) << r.failures.front();
}

// What a 24x soak over the demo database showed: about 75 loads a half hour of about 0.1 s,
// and once in the last half hour four predicted requests queued behind each other, the slowest
// 0.37 s. The window's p99 is that one burst; the fitted trend is not moved by it.
TEST(SoakReport, OneBurstOfQueuedLoadsIsNoDrift) {
  Flight f(7200);
  f.latencies.clear();
  for (auto& r : f.records) {
    r.loads_before = f.latencies.size();
    r.loads_ready = static_cast<int>(r.time_s) % 24 == 0 ? 1 : 0;
    const bool burst = r.time_s == 6480;
    if (burst) r.loads_ready = 4;
    for (std::size_t k = 0; k < r.loads_ready; ++k) f.latencies.push_back(burst ? 0.1 + 0.09 * static_cast<double>(k) : 0.1);
  }
  const auto r = f.judge();
  EXPECT_TRUE(r.failures.empty()) << fvss::measure::describe_soak(r);
  EXPECT_GT(r.last.latency_p99_s, 2 * r.first.latency_p99_s + 0.05) << "the burst is what the last window's p99 shows";
}

TEST(SoakReport, LoadsSlowerByTheirOwnMedianInTheLastHourFail) {
  Flight f(7200);
  for (std::size_t k = 3600; k < f.latencies.size(); ++k) f.latencies[k] = 0.1;  // 20 ms, then 100 ms
  const auto r = f.judge();
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures.front().find("load latency grew"), std::string::npos) << r.failures.front();
}

TEST(SoakReport, ATooShortFlightIsNoSoak) {
  const Flight f(1000);
  const auto r = f.judge();
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures.front().find("too short for a soak"), std::string::npos);
}

struct Waypoint {
  int north_m, east_m;
};

// An autopilot route at 1200 m and 250 km/h from `start` through `waypoints`.
fs::path write_route(const fs::path& path, const std::string& name, Waypoint start, const std::vector<Waypoint>& waypoints) {
  std::ofstream out(path);
  out << R"({"format": "fvss-route-1", "name": ")" << name << R"(", "initial": {"north_m": )" << start.north_m
      << R"(, "east_m": )" << start.east_m << R"(, "altitude_m": 1200, "heading_deg": 45, "airspeed_km_h": 250},
    "autopilot": {"engaged": true, "route": [)";
  for (std::size_t k = 0; k < waypoints.size(); ++k)
    out << (k ? ", " : "") << R"({"north_m": )" << waypoints[k].north_m << R"(, "east_m": )" << waypoints[k].east_m
        << R"(, "altitude_m": 1200})";
  out << "]}}";
  return path;
}

// Back and forth across the hills database (about 14 km a leg).
fs::path write_crossings_route(const fs::path& dir) {
  std::vector<Waypoint> legs;
  for (int leg = 0; leg < 12; ++leg) legs.push_back({leg % 2 == 0 ? 5000 : -5000, leg % 4 < 2 ? 5000 : -5000});
  return write_route(dir / "crossings.json", "hills crossings", {-5000, -5000}, legs);
}

TEST(Soak, AShortSoakOverTheHillsIsSound) {
  const fs::path dir = fvss::test::scratch_dir("soak_short");
  const fs::path database = fvss::test::build_hills_database(dir);
  const fs::path config = fvss::test::write_test_config(dir, database, R"({"budget_MiB": 64})");
  const fs::path report = dir / "report";
  // Under AddressSanitizer (make sanitize) freed memory waits in a quarantine by design, so the
  // child's resident set would grow with what it frees: off for the child, whose memory is ours.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_options = std::string(asan && *asan ? std::string(asan) + ":" : "") + "quarantine_size_mb=0";
  setenv("ASAN_OPTIONS", asan_options.c_str(), 1);
  const auto r = fvss::test::run_process(
      FVSS_FLY_EXE, {config.string(), "--headless", "--route", write_crossings_route(dir).string(), "--duration", "240",
                     "--speed", "12", "--budget", "16M", "--soak", "--warm-up", "30", "--report", report.string()});
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // Under a sanitizer (make sanitize, make tsan) its allocator and shadow memory are not the
  // program's memory: the memory figure is reported there but held only in make test's build.
  if (r.exit_code != 0) {
    std::ifstream text(report / "soak.txt");
    std::string line, failures;
    std::getline(text, line);  // the figures
    while (std::getline(text, line)) failures += line + "\n";
    EXPECT_NE(failures.find("resident memory grew"), std::string::npos) << r.out << r.err;
    EXPECT_EQ(failures.find("\n"), failures.size() - 1) << "memory is the only failure held apart: " << failures;
  }
#else
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("soak sound: "), std::string::npos) << r.out;
#endif
  unsigned long evictions = 0;
  const auto at = r.out.find(" evictions");
  ASSERT_NE(at, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + r.out.rfind("; ", at) + 2, "%lu", &evictions), 1) << r.out;
  EXPECT_GT(evictions, 10u) << "the budget should force eviction all along";
  std::ifstream csv(report / "soak.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GE(rows, 240) << "a record a second";
}

}  // namespace

// Faults injected into the headless loader's reads (runtime/paging/fault_injection.h) on a
// route over the same ground again and again, with a budget that makes tiles load again: a read that always fails,
// a first read that stalls 6 s (over the pager's 5 s for a slow read), and tiles rewritten on disk after their first read. The flight
// goes on to its end, each fault that shows is reported once naming its tile (the stall with
// its duration), the budget holds.
// Back and forth along the hills database's diagonal, legs of 8.5 km: the same ground again
// every two minutes, so tiles evicted behind the aircraft are read again.
fs::path write_diagonal_route(const fs::path& dir) {
  std::vector<Waypoint> legs;
  for (int leg = 0; leg < 10; ++leg) legs.push_back(leg % 2 == 0 ? Waypoint{3000, 3000} : Waypoint{-3000, -3000});
  return write_route(dir / "diagonal.json", "hills diagonal", {-3000, -3000}, legs);
}

TEST(InjectedFaults, TheFlightGoesOnAndEachFaultIsReportedOnce) {
  const fs::path dir = fvss::test::scratch_dir("injected_faults");
  const fs::path database = fvss::test::build_hills_database(dir);
  const fs::path config = fvss::test::write_test_config(dir, database, R"({"budget_MiB": 64})");
  const std::vector<std::string> changed{"2/1/1", "2/2/2", "3/2/2", "3/3/3", "3/4/4", "3/5/5", "3/3/4", "3/4/3"};
  std::string faults = "fail:1/0/0,stall:1/1/1:6";
  for (const auto& t : changed) faults += ",change:" + t;
  const auto r = fvss::test::run_process(
      FVSS_FLY_EXE, {config.string(), "--headless", "--route", write_diagonal_route(dir).string(), "--duration", "180",
                     "--speed", "6", "--budget", "6M", "--inject-faults", faults});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("180 s flown"), std::string::npos) << r.out;
  EXPECT_EQ(count_of(r.err, "tiles/1/0/0.fvt: read failed (injected I/O error)"), 1u) << r.err;
  // A stalled read is late, not failed: reported once, when it lands, with how long it took.
  EXPECT_EQ(count_of(r.err, "tiles/1/1/1.fvt"), 1u) << r.err;
  EXPECT_EQ(count_of(r.err, "tiles/1/1/1.fvt: reading it took 6."), 1u) << r.err;
  std::size_t reported = 0;
  for (const auto& t : changed) {
    const std::size_t n = count_of(r.err, "tiles/" + t + ".fvt");
    EXPECT_LE(n, 1u) << t << ": " << r.err;
    reported += n;
  }
  EXPECT_GE(reported, 1u) << "some rewritten tile should have been read again: " << r.err;
  // The budget (6 MiB) held to within one tile: the peak the summary gives.
  double peak = 0;
  const auto at = r.out.find("peak resident ");
  ASSERT_NE(at, std::string::npos) << r.out;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "peak resident %lf MiB", &peak), 1);
  EXPECT_LT(peak, 6.0 + 2.0) << r.out;
}
