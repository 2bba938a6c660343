#include "runtime/measure/soak_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fvss::measure {
namespace {

// Least-squares slope of y over t, per second.
double slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  if (t.size() < 2) return 0;
  double mt = 0, my = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    mt += t[k] / n;
    my += y[k] / n;
  }
  double sty = 0, stt = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    sty += (t[k] - mt) * (y[k] - my);
    stt += (t[k] - mt) * (t[k] - mt);
  }
  return stt > 0 ? sty / stt : 0;
}

double p99(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

SoakWindow window(const std::vector<FrameRecord>& records, const std::vector<double>& latencies, double from_s,
                  double to_s) {
  SoakWindow w{from_s, to_s, 0, 0, 0, 1 << 30, -1};
  std::size_t first_load = latencies.size(), end_load = 0, n = 0;
  double late = 0;
  for (const FrameRecord& r : records) {
    if (r.phase != 1 || r.time_s < from_s || r.time_s > to_s) continue;
    first_load = std::min(first_load, r.loads_before);
    end_load = std::max(end_load, std::min(r.loads_before + r.loads_ready, latencies.size()));
    late += static_cast<double>(r.late_tiles);
    ++n;
    if (r.open_files >= 0) {
      w.open_files_min = std::min(w.open_files_min, r.open_files);
      w.open_files_max = std::max(w.open_files_max, r.open_files);
    }
  }
  if (end_load > first_load) {
    w.loads = end_load - first_load;
    w.latency_p99_s = p99(std::vector<double>(latencies.begin() + static_cast<std::ptrdiff_t>(first_load),
                                              latencies.begin() + static_cast<std::ptrdiff_t>(end_load)));
  }
  w.late_tiles_mean = n ? late / static_cast<double>(n) : 0;
  if (w.open_files_max < 0) w.open_files_min = w.open_files_max = -1;
  return w;
}

// The loads completed after the warm-up, each at its record's time: their least-squares trend
// over the flight, and the limit it is held to (the first window's median again, plus 50 ms).
void latency_trend(const std::vector<FrameRecord>& records, const std::vector<double>& latencies, double warm_up_s,
                   SoakReport& out) {
  std::vector<double> t, y, first;
  for (const FrameRecord& r : records) {
    if (r.phase != 1 || r.time_s < warm_up_s) continue;
    for (std::size_t k = r.loads_before; k < r.loads_before + r.loads_ready && k < latencies.size(); ++k) {
      t.push_back(r.time_s);
      y.push_back(latencies[k]);
      if (r.time_s <= out.first.to_s) first.push_back(latencies[k]);
    }
  }
  if (t.size() < 2 || first.empty()) return;
  std::nth_element(first.begin(), first.begin() + static_cast<std::ptrdiff_t>(first.size() / 2), first.end());
  out.latency_median_s = first[first.size() / 2];
  out.latency_growth_s = slope(t, y) * (t.back() - t.front());
  out.latency_growth_limit_s = out.latency_median_s + 0.05;
}

}  // namespace

SoakReport soak_report(const std::vector<FrameRecord>& records, const std::vector<double>& latencies_s, double warm_up_s) {
  SoakReport out;
  out.warm_up_s = warm_up_s;
  std::vector<double> t, rss, resident, heap;
  for (const FrameRecord& r : records) {
    if (r.phase != 1) continue;
    out.flown_s = std::max(out.flown_s, r.time_s);
    ++out.records;
    if (r.time_s < warm_up_s || r.rss_bytes == 0) continue;
    t.push_back(r.time_s);
    rss.push_back(static_cast<double>(r.rss_bytes) - static_cast<double>(r.recorder_bytes));
    resident.push_back(static_cast<double>(r.resident_bytes));
    heap.push_back(static_cast<double>(r.heap_bytes) - static_cast<double>(r.recorder_bytes));  // the records are heap too
  }
  if (out.flown_s < 3 * warm_up_s || t.size() < 10) {
    out.failures.push_back("the flight is too short for a soak: " + std::to_string(out.flown_s) + " s flown, " +
                           std::to_string(t.size()) + " records after a warm-up of " + std::to_string(warm_up_s) + " s");
    return out;
  }
  for (double v : rss) out.rss_mean_bytes += v / static_cast<double>(rss.size());
  out.rss_slope_bytes_per_h = slope(t, rss) * 3600;
  out.resident_slope_bytes_per_h = slope(t, resident) * 3600;
  out.heap_slope_bytes_per_h = slope(t, heap) * 3600;
  const double span_s = t.back() - t.front();
  out.rss_growth_bytes = out.rss_slope_bytes_per_h / 3600 * span_s;
  out.growth_limit_bytes = std::max(kMaxGrowthFraction * out.rss_mean_bytes, kMinGrowthLimitBytes);
  const double length = std::min(1800.0, (out.flown_s - warm_up_s) / 3);  // half an hour, or a third
  out.first = window(records, latencies_s, warm_up_s, warm_up_s + length);
  out.last = window(records, latencies_s, out.flown_s - length, out.flown_s);

  char line[256];
  if (out.rss_growth_bytes > out.growth_limit_bytes) {
    std::snprintf(line, sizeof line, "resident memory grew %.1f MiB over %.0f s after the warm-up (limit %.1f MiB)",
                  out.rss_growth_bytes / 1048576, span_s, out.growth_limit_bytes / 1048576);
    out.failures.push_back(line);
  }
  latency_trend(records, latencies_s, warm_up_s, out);
  if (out.latency_growth_s > out.latency_growth_limit_s) {
    std::snprintf(line, sizeof line, "load latency grew %.3f s over the flight after the warm-up, fitted (limit %.3f s)",
                  out.latency_growth_s, out.latency_growth_limit_s);
    out.failures.push_back(line);
  }
  if (out.last.late_tiles_mean > 2 * out.first.late_tiles_mean + 1) {
    std::snprintf(line, sizeof line, "late tiles rose from %.2f to %.2f a record", out.first.late_tiles_mean,
                  out.last.late_tiles_mean);
    out.failures.push_back(line);
  }
  if (out.first.open_files_max >= 0 && out.last.open_files_min > out.first.open_files_max) {
    std::snprintf(line, sizeof line, "open files grew: %d..%d in the first window, %d..%d in the last",
                  out.first.open_files_min, out.first.open_files_max, out.last.open_files_min, out.last.open_files_max);
    out.failures.push_back(line);
  }
  return out;
}

std::string describe_soak(const SoakReport& r) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "soak %s: %.0f s flown (%llu records, warm-up %.0f s); resident set %.1f MiB mean, slope %+.2f MiB/h "
                "(%+.2f MiB over the flight, limit %.1f MiB), the heap in use %+.2f MiB/h, the pager's tiles %+.2f MiB/h; "
                "load latency median %.3f s, fitted %+.3f s over the flight (limit %.3f s), p99 %.3f s "
                "first %.0f s (%llu loads), %.3f s last (%llu loads); late tiles %.2f then %.2f a record; open files "
                "%d..%d then %d..%d",
                r.failures.empty() ? "sound" : "FAILED", r.flown_s, static_cast<unsigned long long>(r.records),
                r.warm_up_s, r.rss_mean_bytes / 1048576, r.rss_slope_bytes_per_h / 1048576,
                r.rss_growth_bytes / 1048576, r.growth_limit_bytes / 1048576, r.heap_slope_bytes_per_h / 1048576,
                r.resident_slope_bytes_per_h / 1048576, r.latency_median_s, r.latency_growth_s, r.latency_growth_limit_s,
                r.first.latency_p99_s, r.first.to_s - r.first.from_s, static_cast<unsigned long long>(r.first.loads),
                r.last.latency_p99_s, static_cast<unsigned long long>(r.last.loads), r.first.late_tiles_mean,
                r.last.late_tiles_mean, r.first.open_files_min, r.first.open_files_max, r.last.open_files_min,
                r.last.open_files_max);
  std::string out = text;
  for (const std::string& f : r.failures) out += "\n  " + f;
  return out;
}

}  // namespace fvss::measure
