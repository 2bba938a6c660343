#include "runtime/measure/headless_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace fvss::measure {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(at);
  return i + 1 < v.size() ? v[i] + (v[i + 1] - v[i]) * (at - static_cast<double>(i)) : v.back();
}

// Rounded to a millionth of their unit: figures a person reads, free of the last bits of the sums.
double rounded(double x) { return std::round(x * 1e6) / 1e6; }

nlohmann::ordered_json distribution(const std::vector<double>& v, double scale) {
  nlohmann::ordered_json j;
  j["count"] = v.size();
  j["p50"] = rounded(percentile(v, 0.50) * scale);
  j["p95"] = rounded(percentile(v, 0.95) * scale);
  j["p99"] = rounded(percentile(v, 0.99) * scale);
  j["max"] = rounded(v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()) * scale);
  return j;
}

const char* policy_name(paging::PagerPolicy p) { return p == paging::PagerPolicy::kReactive ? "reactive" : "predictive"; }

}  // namespace

Result<HeadlessResult> run_headless(const HeadlessRoute& route, const HeadlessOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto flight = HeadlessFlight::create(route, options);
  if (!flight) return flight.take_error();
  HeadlessResult r;
  r.flight = std::move(*flight);
  HeadlessFlight& f = *r.flight;
  r.spin_up_complete = f.settle(kSpinUpLimit_s, 0);
  r.spin_up_s = f.clock_s();
  f.start_route();
  while (!f.route_done()) f.frame(true, 1);
  r.route_s = f.clock_s() - f.route_start_s();
  r.problem = f.problem();
  const double end_start = f.clock_s();
  r.end_complete = f.settle(kEndSettleLimit_s, 2);
  r.end_settle_s = f.clock_s() - end_start;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

nlohmann::ordered_json headless_summary(const HeadlessResult& result) {
  const HeadlessFlight& f = *result.flight;
  const paging::PagerStats& st = f.pager().stats();
  const std::vector<FrameRecord>& records = f.records();
  std::size_t late_frames = 0, peak_tiles = 0;
  double distance_m = 0;
  std::vector<double> selection_ms, update_ms;
  for (const FrameRecord& r : records) {
    if (r.phase != 1) continue;
    late_frames += r.late_tiles > 0;
    peak_tiles = std::max(peak_tiles, r.tiles_resident);
    distance_m = r.distance_m;
    selection_ms.push_back(r.selection_ms);
    update_ms.push_back(r.update_ms);
  }
  const paging::PagerOptions& po = f.pager().options();
  nlohmann::ordered_json j;
  j["route"] = f.route().name;
  j["route_file"] = f.route().source.filename().string();
  j["database"] = f.manifest().name;
  j["pager"] = policy_name(po.policy);
  j["budget_bytes"] = po.budget_bytes;
  j["deterministic"] = f.options().deterministic;
  if (f.options().deterministic)
    j["load_model"] = {{"per_tile_s", f.options().load_model.per_tile_s}, {"per_byte_s", f.options().load_model.per_byte_s},
                       {"lanes", po.workers}};
  j["frame_step_s"] = f.options().frame_step_s;
  j["prediction_s"] = f.route().config.paging.prediction_horizon_s;
  j["max_pixel_error"] = po.selection.max_pixel_error;
  j["max_texel_pixels"] = po.selection.max_texel_pixels;

  nlohmann::ordered_json p;
  p["spin_up_s"] = rounded(result.spin_up_s);
  p["spin_up_complete"] = result.spin_up_complete;
  p["route_s"] = rounded(result.route_s);
  p["distance_km"] = std::round(distance_m) / 1000;
  p["problem"] = result.problem;
  p["late_tiles"] = st.late_episodes;
  p["late_frames"] = late_frames;
  p["late_time_total_s"] = rounded(st.late_time_total_s);
  p["late_time_max_s"] = rounded(st.late_time_max_s);
  p["end_view_complete"] = result.end_complete;
  p["end_settle_s"] = rounded(result.end_settle_s);
  p["peak_resident_bytes"] = st.peak_bytes;
  p["peak_resident_tiles"] = peak_tiles;
  p["budget_exceeded_by_bytes"] = st.peak_bytes > po.budget_bytes ? st.peak_bytes - po.budget_bytes : 0;
  p["bytes_read"] = st.bytes_read;
  p["requests_issued"] = st.requests_issued;
  p["requests_completed"] = st.requests_completed;
  p["requests_cancelled"] = st.requests_cancelled;
  p["tiles_failed"] = f.failed_before_route() + st.requests_failed;  // spin-up included: each is a defect of the database
  p["dropped_over_budget"] = st.dropped_over_budget;
  p["evictions"] = st.evictions;
  p["latency_ms"] = distribution(st.load_latency_s, 1000);
  // Modelled in deterministic mode, measured on the workers otherwise.
  p["load_time_ms"] = distribution(st.load_time_s, 1000);
  if (!f.options().deterministic) p["load_time_ms"]["measured"] = true;
  j["paging"] = p;

  nlohmann::ordered_json m;
  m["peak_rss_bytes"] = f.peak_rss_bytes();
  m["wall_s"] = result.wall_s;
  m["faster_than_real_time"] = result.wall_s > 0 ? (result.spin_up_s + result.route_s + result.end_settle_s) / result.wall_s : 0;
  m["selection_ms"] = distribution(selection_ms, 1);
  m["update_ms"] = distribution(update_ms, 1);
  j["machine"] = m;
  return j;
}

}  // namespace fvss::measure
