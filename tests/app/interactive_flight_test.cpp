// fvss-fly's interactive mode as a pilot uses it: the real frame loop in real time, in a window
// of the test's private Xvfb, with keyboard events sent to that window through the X server
// (xdotool, XTEST: the path a physical keyboard's presses take), while the frame log
// (--frames-csv) records every frame. A scripted session of 40 s cycles rolls left and right,
// pulls and pushes, moves the throttle, switches all four views, hides and shows the flight
// information, pauses, engages and releases the autopilot, then quits with Esc. The log must show
// each of those in the flight, and memory sampled throughout.
//
// Length: 45 s in `make test`; FVSS_INTERACTIVE_SECONDS sets it (`make fly-interactive` flies
// 600 s over the demo database, FVSS_INTERACTIVE_CONFIG and FVSS_INTERACTIVE_DATABASE, with
// the pager's budget FVSS_INTERACTIVE_BUDGET). A flight of 300 s or more is also judged as a
// soak is (runtime/measure/soak_report.h): its resident set's fitted growth after a warm-up of
// a fifth of the flight stays within 2 % of its mean or 4 MiB. The budget must be one the
// pager fills within the warm-up (make fly-interactive: 96 MiB, as make soak): at the demo's
// 512 MiB the resident set still grows with the tiles taken in over new ground (99 to 135 MiB
// of tiles from 2 to 5 minutes in, the resident set with them), which is the cache filling, not
// a leak. Frame times are printed, not asserted: they measure the machine (make bench-fly does).
// At 96 MiB the 10-minute flight passes it since the viewer returns its arenas' free pages
// (flight::release_free_heap_pages): -10.8 MiB fitted after the warm-up, where before it rose
// by steps to +29 MiB with the tiles flat.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/hills_database.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kCycleS = 40;

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// The hills database, level at 1200 m (300 m above its highest hill), hand-flown.
fs::path write_hills_config(const fs::path& dir) {
  const fs::path path = dir / "interactive.json";
  std::ofstream(path) << R"({"format": "fvss-app-1", "name": "interactive", "database": ")" << hills_database().string()
                      << R"(", "aircraft": {"vehicle": ")" << FVSS_SOURCE_DIR << R"(/data/aircraft/kitty_hawk_500.json"},
    "initial": {"north_m": -3000, "east_m": 0, "altitude_m": 1200, "heading_deg": 20, "airspeed_km_h": 250},
    "window": {"width_px": 640, "height_px": 360},
    "weather": {"visibility_m": 30000, "time": "2024-06-21T10:30:00+08:00"}})";
  return path;
}

// One step of the pilot's script: at `at_s` into the cycle, press `key` and hold it `hold_s`.
struct Step {
  double at_s;
  const char* key;
  double hold_s;
};

// A cycle of hand flying: rolls, pitch, throttle, every view, the HUD, pause, the autopilot.
const std::vector<Step>& script() {
  // Hand-flown from 0 to 12.5 s (rolls, pitch, throttle), then the autopilot recovers the
  // flight until 38 s while the views, the HUD and pause are tried: a long session does not
  // end in a spiral dive (one with only 10 s of autopilot a cycle crashed after 5 minutes).
  static const std::vector<Step> steps{
      {0.0, "2", 0},          {1.0, "Left", 1.0},  {5.0, "Right", 2.0}, {9.0, "Left", 1.0},  {10.5, "Down", 0.3},
      {11.2, "Up", 0.3},      {11.8, "Page_Up", 0.5}, {12.5, "a", 0},   {13.0, "1", 0},      {17.0, "h", 0},
      {18.0, "h", 0},         {19.0, "p", 0},      {21.0, "p", 0},      {23.0, "3", 0},      {26.0, "4", 0},
      {29.0, "1", 0},         {33.0, "Page_Down", 0.5}, {35.0, "c", 0}, {38.0, "a", 0},
  };
  return steps;
}

std::string xdotool(const std::vector<std::string>& args) {
  const auto r = run_process("/usr/bin/xdotool", args);
  EXPECT_EQ(r.exit_code, 0) << "xdotool " << args.front() << ": " << r.err;
  return r.out;
}

// The viewer's window once it is mapped (its title is "fvss-fly: " and the config's name), or ""
// after `limit_s`. The test's Xvfb has no other fvss-fly window.
std::string find_window(BackgroundProcess& fly, double limit_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(limit_s);
  while (Clock::now() < until && fly.running()) {
    const auto r = run_process("/usr/bin/xdotool", {"search", "--onlyvisible", "--name", "^fvss-fly: "});
    std::istringstream ids(r.out);
    std::string id;
    if (r.exit_code == 0 && ids >> id) return id;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return "";
}

void sleep_until(Clock::time_point t) { std::this_thread::sleep_until(t); }

// Flies the script for `seconds` of wall time, then Esc.
void fly_script(Clock::time_point start, double seconds) {
  for (double cycle = 0; cycle + kCycleS <= seconds + 1e-9; cycle += kCycleS)
    for (const Step& s : script()) {
      sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cycle + s.at_s)));
      if (s.hold_s <= 0) {
        xdotool({"key", s.key});
        continue;
      }
      xdotool({"keydown", s.key});
      std::this_thread::sleep_for(std::chrono::duration<double>(s.hold_s));
      xdotool({"keyup", s.key});
    }
  sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  xdotool({"key", "Escape"});
}

struct Log {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << "no column " << name;
    std::vector<double> values;
    if (at == header.end()) return values;
    const auto i = static_cast<std::size_t>(at - header.begin());
    for (const auto& r : rows) values.push_back(r[i]);
    return values;
  }
};

Log read_log(const fs::path& path) {
  Log log;
  std::ifstream in(path);
  std::string line, cell;
  if (std::getline(in, line))
    for (std::istringstream cells(line); std::getline(cells, cell, ',');) log.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::istringstream cells(line); std::getline(cells, cell, ',');) row.push_back(std::atof(cell.c_str()));
    if (row.size() == log.header.size()) log.rows.push_back(std::move(row));
  }
  return log;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// Least-squares slope of y over x, per unit of x, for the points with x >= from.
double slope(const std::vector<double>& x, const std::vector<double>& y, double from) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < from) continue;
    n += 1, sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  }
  const double d = n * sxx - sx * sx;
  return n > 2 && d > 0 ? (n * sxy - sx * sy) / d : 0;
}

// Frame times and memory over [from, to) of wall time.
void print_window(const Log& log, double from, double to, const char* name) {
  const auto wall = log.column("wall_s"), ms = log.column("frame_ms"), rss = log.column("rss_MiB");
  std::vector<double> in_ms, in_rss;
  for (std::size_t i = 0; i < wall.size(); ++i)
    if (wall[i] >= from && wall[i] < to) in_ms.push_back(ms[i]), in_rss.push_back(rss[i]);
  std::printf("%s (%.0f-%.0f s): %zu frames, frame median %.1f ms, p99 %.1f ms, max %.1f ms; resident set %.1f-%.1f MiB\n",
              name, from, to, in_ms.size(), percentile(in_ms, 0.5), percentile(in_ms, 0.99),
              in_ms.empty() ? 0.0 : *std::max_element(in_ms.begin(), in_ms.end()),
              in_rss.empty() ? 0.0 : *std::min_element(in_rss.begin(), in_rss.end()),
              in_rss.empty() ? 0.0 : *std::max_element(in_rss.begin(), in_rss.end()));
}

TEST(Interactive, AKeyboardFlightInAWindowIsFlownLoggedAndQuitWithEsc) {
  if (!fs::exists("/usr/bin/xdotool")) GTEST_FAIL() << "xdotool is missing: make deps installs it";
  const double seconds = std::max(kCycleS, env_or("FVSS_INTERACTIVE_SECONDS", 45.0));
  const fs::path dir = scratch_dir("interactive_flight");
  const std::string config = env_or("FVSS_INTERACTIVE_CONFIG", write_hills_config(dir).string());
  const fs::path log_path = dir / "frames.csv";
  std::vector<std::string> args{config, "--frames-csv", log_path.string()};
  const std::string database = env_or("FVSS_INTERACTIVE_DATABASE", std::string());
  if (!database.empty()) args.insert(args.end(), {"--database", database});
  const std::string budget = env_or("FVSS_INTERACTIVE_BUDGET", std::string());
  if (!budget.empty()) args.insert(args.end(), {"--budget", budget});

  BackgroundProcess fly(FVSS_FLY_EXE, args);
  ASSERT_TRUE(fly.started());
  const std::string window = find_window(fly, 60);
  if (window.empty()) {
    const auto r = fly.wait(5);
    FAIL() << "no fvss-fly window appeared: " << r.err;
  }
  // Keys sent before the frame loop runs may go before the window takes them: the first frame
  // is logged (and flushed) first, then the window gets the focus, then a second to settle.
  const auto until = Clock::now() + std::chrono::seconds(60);
  while (fly.running() && Clock::now() < until && !(fs::exists(log_path) && fs::file_size(log_path) > 300))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  xdotool({"windowfocus", "--sync", window});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  // A configuration whose autopilot starts engaged (the demo's) is released first: the script's
  // rolls are the pilot's.
  const Log started = read_log(log_path);
  if (!started.rows.empty() && started.column("autopilot").back() == 1) xdotool({"key", "a"});
  fly_script(Clock::now(), seconds);
  const auto r = fly.wait(30);
  ASSERT_EQ(r.exit_code, 0) << "Esc quits cleanly: " << r.err;
  EXPECT_EQ(r.err, "") << "no warning in a normal flight";
  EXPECT_NE(r.out.find("frames logged"), std::string::npos) << r.out;

  const Log log = read_log(log_path);
  ASSERT_GE(log.rows.size(), static_cast<std::size_t>(seconds)) << "at least a frame a second";
  const auto wall = log.column("wall_s"), view = log.column("view"), paused = log.column("paused");
  const auto autopilot = log.column("autopilot"), flight_time = log.column("flight_time_s");
  const auto aileron = log.column("aileron"), bank = log.column("bank_deg"), throttle = log.column("throttle");
  const auto rss = log.column("rss_MiB"), files = log.column("open_files"), altitude = log.column("altitude_m");
  EXPECT_GE(wall.back(), seconds - 2) << "logged to the end";

  // Every view was shown, pause froze the flight's clock, the autopilot went on and off.
  EXPECT_EQ(std::set<double>(view.begin(), view.end()), (std::set<double>{0, 1, 2, 3}));
  double frozen = 0;
  for (std::size_t i = 1; i < paused.size(); ++i)
    if (paused[i] == 1 && paused[i - 1] == 1) frozen += std::abs(flight_time[i] - flight_time[i - 1]);
  EXPECT_GT(std::count(paused.begin(), paused.end(), 1.0), 0) << "the pause key paused";
  EXPECT_EQ(frozen, 0) << "no flight time passes while paused";
  EXPECT_GT(std::count(autopilot.begin(), autopilot.end(), 1.0), 0) << "the autopilot key engaged it";
  EXPECT_GT(std::count(autopilot.begin(), autopilot.end(), 0.0), 0) << "... and released it";

  // The held keys moved the controls and the aircraft: rolls both ways, throttle both ways.
  EXPECT_LT(*std::min_element(aileron.begin(), aileron.end()), -0.2);
  EXPECT_GT(*std::max_element(aileron.begin(), aileron.end()), 0.2);
  EXPECT_GT(*std::max_element(bank.begin(), bank.end()), 5.0);
  EXPECT_LT(*std::min_element(bank.begin(), bank.end()), -5.0);
  EXPECT_GT(*std::max_element(throttle.begin(), throttle.end()) - *std::min_element(throttle.begin(), throttle.end()), 0.05);
  const auto crashed = log.column("crashed");
  EXPECT_EQ(*std::max_element(crashed.begin(), crashed.end()), 0) << "flown to the end, lowest at "
                                                                   << *std::min_element(altitude.begin(), altitude.end()) << " m";

  // Memory sampled throughout, frame times and memory per part of the flight.
  EXPECT_GT(*std::min_element(rss.begin(), rss.end()), 0);
  EXPECT_GT(*std::min_element(files.begin(), files.end()), 0);
  const double warm_up = seconds / 5;
  print_window(log, 0, warm_up, "warm-up");
  print_window(log, warm_up, seconds / 2, "first half after it");
  print_window(log, seconds / 2, seconds + 1, "second half");
  double mean = 0;
  for (double v : rss) mean += v / static_cast<double>(rss.size());
  const double growth = slope(wall, rss, warm_up) * (seconds - warm_up);
  std::printf("resident set: mean %.1f MiB, fitted growth after the warm-up %+.2f MiB (%+.1f MiB/h); open files %.0f-%.0f\n",
              mean, growth, growth / (seconds - warm_up) * 3600, *std::min_element(files.begin(), files.end()),
              *std::max_element(files.begin(), files.end()));
  if (seconds >= 300) {
    EXPECT_LE(growth, std::max(0.02 * mean, 4.0)) << "the resident set grows";
  }
}

}  // namespace
}  // namespace fvss::test
