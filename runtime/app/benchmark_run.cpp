// fvss-fly CONFIG --benchmark-frames N --report-json FILE [--frames-csv FILE]: from a cold start
// (nothing loaded), flies N frames in real time and reports the time from the process's start to
// the first frame with terrain and to the first complete view, and the frame-time distribution
// while flying (frames after the first complete view): median, p90, p99, max, and the frames
// over twice the median. Each frame records what paging did in it: tiles decoding on the
// workers, loads taken in, GL objects waiting for the incremental compile in its draw, a merge
// of the drawn set into the scene graph; the frames with any of it are the paging frames, and
// their own distribution is set against the overall median. Beside each frame's wall time it
// records the process's CPU time in it (all threads: ours, the pager's and llvmpipe's
// rasterisers): on a shared machine wall time grows with the others' load, the CPU time much less.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "formats/file_write.h"
#include "runtime/app/run_modes.h"
#include "runtime/flight/process_memory.h"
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
  double ms = 0, cpu_ms = 0;
  double flight_time_s = 0, height_agl_m = 0;
  bool flying = false;  // after the first complete view
  TerrainStatus terrain;
  bool paging() const {
    return terrain.tiles_decoding > 0 || terrain.tiles_compiling > 0 || terrain.tiles_admitted > 0 || terrain.merged;
  }
};

struct Distribution {
  std::size_t frames = 0;
  double median = 0, p90 = 0, p99 = 0, max = 0;
  int over = 0;  // over twice the reference median
};

Distribution distribution(const std::vector<double>& ms, double reference_median) {
  Distribution d;
  d.frames = ms.size();
  d.median = percentile(ms, 0.5);
  d.p90 = percentile(ms, 0.9);
  d.p99 = percentile(ms, 0.99);
  d.max = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
  d.over = static_cast<int>(std::count_if(ms.begin(), ms.end(), [&](double v) { return v > 2 * reference_median; }));
  return d;
}

nlohmann::ordered_json to_json(const Distribution& d) {
  return {{"frames", d.frames}, {"median", d.median}, {"p90", d.p90}, {"p99", d.p99}, {"max", d.max},
          {"over_twice_overall_median", d.over}};
}

// The frame times of the flying frames that `keep` selects.
template <class Keep>
std::vector<double> flying_ms(const std::vector<FrameSample>& frames, Keep keep) {
  std::vector<double> ms;
  for (const FrameSample& f : frames)
    if (f.flying && keep(f)) ms.push_back(f.ms);
  return ms;
}

Status write_frames_csv(const std::vector<FrameSample>& frames, const std::filesystem::path& path) {
  report::CsvTable t({"frame", "flying", "frame_ms", "frame_cpu_ms", "flight_time_s", "height_agl_m", "paging",
                      "tiles_decoding", "tiles_admitted", "tiles_compiling", "merged", "tiles_drawn", "tiles_resident",
                      "tiles_queued", "pager_update_ms"});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameSample& f = frames[i];
    const TerrainStatus& s = f.terrain;
    const double row[] = {double(i), double(f.flying), f.ms, f.cpu_ms, f.flight_time_s, f.height_agl_m,
                          double(f.paging()), double(s.tiles_decoding), double(s.tiles_admitted),
                          double(s.tiles_compiling), double(s.merged), double(s.tiles_drawn),
                          double(s.tiles_resident), double(s.tiles_queued), s.pager_update_ms};
    t.add_row(row);
  }
  return t.write(path);
}

}  // namespace

Status run_benchmark(FlightViewer& viewer, const BenchmarkRun& run) {
  std::vector<FrameSample> frames;
  frames.reserve(static_cast<std::size_t>(run.frames));
  double first_terrain_s = -1, first_terrain_cpu_s = -1, view_complete_s = -1;
  std::uint64_t peak_rss = 0;
  std::size_t peak_resident = 0;
  double last = now_s();
  for (int i = 0; i < run.frames && !viewer.done(); ++i) {
    const double start = now_s(), cpu_start = process_cpu_s();
    viewer.frame(i == 0 ? 0 : start - last);
    last = start;
    FrameSample f;
    f.ms = (now_s() - start) * 1000;
    f.cpu_ms = (process_cpu_s() - cpu_start) * 1000;
    f.terrain = viewer.terrain().status();
    f.flight_time_s = viewer.flight().time();
    f.height_agl_m = viewer.flight().outputs().height_agl.value_or(std::nan(""));
    if (first_terrain_s < 0 && f.terrain.tiles_drawn > 0) {
      first_terrain_s = flight::process_age_s();
      first_terrain_cpu_s = process_cpu_s();
    }
    f.flying = view_complete_s >= 0;
    if (!f.flying && f.terrain.view_complete) view_complete_s = flight::process_age_s();
    peak_resident = std::max(peak_resident, f.terrain.tiles_resident);
    peak_rss = std::max(peak_rss, flight::resident_set_bytes());
    frames.push_back(f);
  }
  const std::vector<double> all = flying_ms(frames, [](const FrameSample&) { return true; });
  std::vector<double> cpu;
  for (const FrameSample& f : frames)
    if (f.flying) cpu.push_back(f.cpu_ms);
  const double median = percentile(all, 0.5);
  const Distribution overall = distribution(all, median);
  const Distribution paging = distribution(flying_ms(frames, [](const FrameSample& f) { return f.paging(); }), median);
  const Distribution quiet = distribution(flying_ms(frames, [](const FrameSample& f) { return !f.paging(); }), median);
  const auto count = [&](auto keep) { return flying_ms(frames, keep).size(); };

  nlohmann::ordered_json j;
  j["frames"] = viewer.frame_count();
  j["frames_flying"] = all.size();
  j["start_to_first_terrain_frame_s"] = first_terrain_s;
  j["start_to_complete_view_s"] = view_complete_s;
  j["cpu_to_first_terrain_frame_s"] = first_terrain_cpu_s;
  j["frame_ms"] = {{"median", median}, {"p90", overall.p90}, {"p99", overall.p99}, {"max", overall.max}};
  j["frame_cpu_ms"] = {{"median", percentile(cpu, 0.5)}, {"p99", percentile(cpu, 0.99)}};
  j["frames_over_twice_median"] = overall.over;
  j["frames_with_paging"] = paging.frames;
  j["frames_with_paging_over_twice_median"] = paging.over;
  j["paging_frame_ms"] = to_json(paging);
  j["quiet_frame_ms"] = to_json(quiet);
  j["paging_activity_frames"] = {
      {"decoding", count([](const FrameSample& f) { return f.terrain.tiles_decoding > 0; })},
      {"admitting", count([](const FrameSample& f) { return f.terrain.tiles_admitted > 0; })},
      {"compiling", count([](const FrameSample& f) { return f.terrain.tiles_compiling > 0; })},
      {"merging", count([](const FrameSample& f) { return f.terrain.merged; })}};
  j["flight_time_s"] = viewer.flight().time();
  j["crashed"] = viewer.flight().crashed();
  j["tiles_resident_peak"] = peak_resident;
  j["tiles_failed"] = viewer.terrain().status().tiles_failed;
  j["rss_peak_mib"] = peak_rss / 1048576.0;
  if (auto s = formats::write_file_atomically(run.report_json, j.dump(2) + "\n"); !s) return s;
  if (run.frames_csv)
    if (auto s = write_frames_csv(frames, *run.frames_csv); !s) return s;
  std::printf("start to first terrain frame %.3f s (CPU %.3f s), to complete view %.3f s; flying %zu frames: median %.1f ms, "
              "p99 %.1f ms, max %.1f ms (CPU per frame: median %.1f ms); %d over twice the median; paging in %zu frames: "
              "median %.1f ms, p99 %.1f ms, max %.1f ms, %d over twice the overall median\n",
              first_terrain_s, first_terrain_cpu_s, view_complete_s, all.size(), median, overall.p99, overall.max,
              percentile(cpu, 0.5), overall.over, paging.frames, paging.median, paging.p99, paging.max, paging.over);
  return Ok{};
}

}  // namespace fvss::app
