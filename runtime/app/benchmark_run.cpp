// fvss-fly CONFIG --benchmark-frames N --report-json FILE: from a cold start (nothing loaded),
// flies N frames in real time and reports the time from the process's start to the first frame
// with terrain and to the first complete view, and the frame-time distribution while flying
// (frames after the first complete view): median, p90, p99, max, and the frames over twice the
// median, split by whether the pager was busy in them. Beside each frame's wall time it records
// the process's CPU time in it (all threads: ours, the pager's and llvmpipe's rasterisers): on a
// shared machine wall time grows with the others' load, the CPU time much less.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "runtime/app/process_memory.h"
#include "runtime/app/run_modes.h"
#include "runtime/report/csv_table.h"

namespace fvss::app {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = p * (v.size() - 1);
  const auto i = static_cast<std::size_t>(at);
  return i + 1 < v.size() ? v[i] + (v[i + 1] - v[i]) * (at - i) : v.back();
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + t.tv_nsec * 1e-9;
}

struct FrameSample {
  double ms = 0;
  double cpu_ms = 0;
  bool paging = false;  // tiles were loading, queued or compiling, or the drawn set changed
};

}  // namespace

Status run_benchmark(FlightViewer& viewer, const BenchmarkRun& run) {
  std::vector<FrameSample> flying;
  double first_terrain_s = -1, first_terrain_cpu_s = -1, view_complete_s = -1;
  std::uint64_t peak_rss = 0;
  std::size_t peak_resident = 0, last_drawn = 0;
  double last = now_s();
  for (int i = 0; i < run.frames && !viewer.done(); ++i) {
    const double start = now_s(), cpu_start = process_cpu_s();
    viewer.frame(i == 0 ? 0 : start - last);
    last = start;
    const double ms = (now_s() - start) * 1000, cpu_ms = (process_cpu_s() - cpu_start) * 1000;
    const TerrainStatus t = viewer.terrain().status();
    if (first_terrain_s < 0 && t.tiles_drawn > 0) {
      first_terrain_s = process_age_s();
      first_terrain_cpu_s = process_cpu_s();
    }
    const bool was_complete = view_complete_s >= 0;
    if (!was_complete && t.view_complete) view_complete_s = process_age_s();
    if (was_complete)
      flying.push_back({ms, cpu_ms, t.tiles_loading > 0 || t.tiles_queued > 0 || t.tiles_drawn != last_drawn});
    last_drawn = t.tiles_drawn;
    peak_resident = std::max(peak_resident, t.tiles_resident);
    peak_rss = std::max(peak_rss, resident_set_bytes());
  }
  std::vector<double> all, cpu;
  for (const FrameSample& f : flying) {
    all.push_back(f.ms);
    cpu.push_back(f.cpu_ms);
  }
  const double median = percentile(all, 0.5);
  int over = 0, over_paging = 0, paging_frames = 0;
  for (const FrameSample& f : flying) {
    paging_frames += f.paging;
    if (f.ms > 2 * median) {
      ++over;
      over_paging += f.paging;
    }
  }
  nlohmann::ordered_json j;
  j["frames"] = viewer.frame_count();
  j["frames_flying"] = flying.size();
  j["start_to_first_terrain_frame_s"] = first_terrain_s;
  j["start_to_complete_view_s"] = view_complete_s;
  j["cpu_to_first_terrain_frame_s"] = first_terrain_cpu_s;
  j["frame_ms"] = {{"median", median}, {"p90", percentile(all, 0.9)}, {"p99", percentile(all, 0.99)},
                   {"max", all.empty() ? 0.0 : *std::max_element(all.begin(), all.end())}};
  j["frame_cpu_ms"] = {{"median", percentile(cpu, 0.5)}, {"p99", percentile(cpu, 0.99)}};
  j["frames_over_twice_median"] = over;
  j["frames_with_paging"] = paging_frames;
  j["frames_with_paging_over_twice_median"] = over_paging;
  j["flight_time_s"] = viewer.flight().time();
  j["tiles_resident_peak"] = peak_resident;
  j["tiles_failed"] = viewer.terrain().status().tiles_failed;
  j["rss_peak_mib"] = peak_rss / 1048576.0;
  if (auto s = report::write_file_atomically(run.report_json, j.dump(2) + "\n"); !s) return s;
  std::printf("start to first terrain frame %.3f s (CPU %.3f s), to complete view %.3f s; flying %zu frames: median %.1f ms, "
              "p99 %.1f ms, max %.1f ms (CPU per frame: median %.1f ms); %d over twice the median (%d while paging, of %d "
              "paging frames)\n",
              first_terrain_s, first_terrain_cpu_s, view_complete_s, flying.size(), median, percentile(all, 0.99),
              all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()), percentile(cpu, 0.5), over, over_paging,
              paging_frames);
  return Ok{};
}

}  // namespace fvss::app
