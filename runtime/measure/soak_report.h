// Whether a long headless flight stayed sound (fvss-fly --headless --soak, `make soak`): from
// its frame records, after a warm-up, memory must not grow, loads must not get slower, late
// tiles must not drift up and file handles must not leak. Each is a number with a limit, so a
// soak passes or fails on figures, not on a glance at a plot.
//
//  - Memory: the least-squares slope of the process's resident set over the flight after the
//    warm-up, net of the recorder's own records and latency list (recorder_bytes), times the
//    span measured: growth beyond kMaxGrowthFraction of the mean resident set (at least
//    kMinGrowthLimitBytes: allocator and page-cache noise) fails. The pager's own resident bytes
//    (tiles held against its budget) get the same fit, reported.
//  - Latency: the least-squares trend of every load's latency (request to ready) over the
//    flight after the warm-up, times its span: growth beyond the first window's median plus
//    50 ms (loads taking twice as long as they did) fails. The p99 of the first and the last
//    window (half an hour each when the flight after the warm-up is at least 1.5 h, else its
//    first and last third) is reported: with some 75 loads a window it is the slowest one or two, which one burst of
//    predicted requests queued behind each other decides (at 24x real time a load's 5 ms of
//    wall clock are 0.12 s of the flight's), so it is no verdict.
//  - Late tiles (the pager's count of tiles drawn coarser than wanted, per record): the last
//    window's mean above twice the first's plus one fails.
//  - Files: the open descriptors after the warm-up may vary by the loaders in flight, not grow:
//    a last-window minimum above the first window's maximum fails.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/measure/headless_flight.h"

namespace fvss::measure {

inline constexpr double kMaxGrowthFraction = 0.02;
inline constexpr double kMinGrowthLimitBytes = 4.0 * 1048576;

struct SoakWindow {
  double from_s = 0, to_s = 0;
  std::uint64_t loads = 0;
  double latency_p99_s = 0;
  double late_tiles_mean = 0;
  int open_files_min = 0, open_files_max = 0;
};

struct SoakReport {
  double flown_s = 0, warm_up_s = 0;
  std::uint64_t records = 0;
  double rss_mean_bytes = 0;
  // Fitted after the warm-up. The resident set's and the heap's are net of the recorder's own
  // records; `resident` is the pager's tiles.
  double rss_slope_bytes_per_h = 0, resident_slope_bytes_per_h = 0, heap_slope_bytes_per_h = 0;
  double rss_growth_bytes = 0, growth_limit_bytes = 0;  // slope x span after the warm-up
  // The first window's median load latency; the fitted growth of all after the warm-up.
  double latency_median_s = 0, latency_growth_s = 0, latency_growth_limit_s = 0;
  SoakWindow first, last;
  std::vector<std::string> failures;  // empty: sound
};

// `latencies_s`: the pager's load latencies since the route began (FrameRecord::loads_before
// indexes it). Needs records over at least three times the warm-up.
SoakReport soak_report(const std::vector<FrameRecord>& records, const std::vector<double>& latencies_s,
                       double warm_up_s);

// The figures in one paragraph, for stdout and the report.
std::string describe_soak(const SoakReport& report);

}  // namespace fvss::measure
