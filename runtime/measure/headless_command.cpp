#include "runtime/measure/headless_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "runtime/measure/headless_report.h"
#include "runtime/measure/headless_run.h"
#include "runtime/measure/route_file.h"
#include "runtime/measure/soak_report.h"

namespace fvss::measure {

Result<std::uint64_t> parse_budget(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  std::string unit(end);
  double scale = 1;
  if (unit == "K" || unit == "KiB") scale = 1024.0;
  else if (unit == "M" || unit == "MiB") scale = 1048576.0;
  else if (unit == "G" || unit == "GiB") scale = 1073741824.0;
  else if (!unit.empty()) return Error{"--budget: '" + text + "' is not a size (bytes, or with K, M or G)"};
  const double bytes = value * scale;
  if (end == text.c_str() || !std::isfinite(bytes) || bytes < 1048576.0 || bytes > 1e15)
    return Error{"--budget: '" + text + "' is not a size from 1M to 1e15 bytes"};
  return static_cast<std::uint64_t>(bytes);
}

namespace {

// One row a record: what the soak's figures are fitted on.
Status write_soak_csv(const std::vector<FrameRecord>& records, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "time_s,rss_bytes,rss_net_of_recorder_bytes,heap_in_use_bytes,pager_resident_bytes,open_files,late_tiles,"
         "loads_ready,latency_max_s\n";
  for (const FrameRecord& r : records)
    if (r.phase == 1)
      out << r.time_s << ',' << r.rss_bytes << ',' << (r.rss_bytes - std::min(r.rss_bytes, r.recorder_bytes)) << ','
          << r.heap_bytes << ',' << r.resident_bytes << ',' << r.open_files << ',' << r.late_tiles << ',' << r.loads_ready << ','
          << r.latency_max_s << '\n';
  out.close();
  if (!out) return Error{"cannot write " + path.string()};
  return Ok{};
}

Status judge_soak(const HeadlessResult& result, const HeadlessCli& cli) {
  const double warm_up = cli.warm_up_s >= 0 ? cli.warm_up_s : std::min(600.0, result.route_s / 10);
  const SoakReport soak = soak_report(result.flight->records(), result.flight->pager().stats().load_latency_s, warm_up);
  const std::string text = describe_soak(soak);
  std::printf("%s\n", text.c_str());
  if (!cli.report.empty()) {
    std::ofstream(std::filesystem::path(cli.report) / "soak.txt") << text << "\n";
    if (Status s = write_soak_csv(result.flight->records(), std::filesystem::path(cli.report) / "soak.csv"); !s) return s;
  }
  if (!soak.failures.empty()) return Error{"the soak failed: " + soak.failures.front()};
  return Ok{};
}

}  // namespace

Status run_headless_command(const flight::AppConfig& config, const HeadlessCli& cli) {
  if (cli.route.empty()) return Error{"--headless needs --route ROUTE.json"};
  auto route = load_route(config, cli.route);
  if (!route) return route.take_error();
  if (cli.duration_s > 0) route->duration_s = cli.duration_s;
  if (cli.soak && cli.deterministic) return Error{"--soak measures the real loader threads: not with --deterministic"};
  HeadlessOptions options;
  if (cli.pager == "predictive") options.policy = paging::PagerPolicy::kPredictive;
  else if (cli.pager == "reactive") options.policy = paging::PagerPolicy::kReactive;
  else if (!cli.pager.empty()) return Error{"--pager: '" + cli.pager + "' is not a pager (predictive, reactive)"};
  if (!cli.budget.empty()) {
    auto budget = parse_budget(cli.budget);
    if (!budget) return budget.take_error();
    options.budget_bytes = *budget;
  }
  options.deterministic = cli.deterministic;
  options.load_model.per_tile_s = cli.model_tile_ms / 1000;
  options.load_model.per_byte_s = 1.0 / (cli.model_mb_s * 1e6);
  options.speed = cli.speed;
  options.frame_step_s = cli.frame_step_s;
  if (cli.soak) options.record_every_s = 1;
  if (!cli.inject_faults.empty()) {
    auto faults = paging::parse_injected_faults(cli.inject_faults);
    if (!faults) return faults.take_error();
    options.injected_faults = std::move(*faults);
  }
  options.warn = [](const std::string& line) {
    const bool labelled = line.rfind("warning: ", 0) == 0;
    std::fprintf(stderr, "fvss-fly: %s%s\n", labelled ? "" : "warning: ", line.c_str());
  };
  auto result = run_headless(*route, options);
  if (!result) return result.take_error();
  if (!result->problem.empty()) std::fprintf(stderr, "fvss-fly: warning: %s\n", result->problem.c_str());
  if (!result->spin_up_complete)
    std::fprintf(stderr, "fvss-fly: warning: the first view was still incomplete after %.0f s\n", kSpinUpLimit_s);
  if (!result->end_complete)
    std::fprintf(stderr, "fvss-fly: warning: the last view was still incomplete %.0f s after the route\n", kEndSettleLimit_s);
  const nlohmann::ordered_json s = headless_summary(*result);
  if (!cli.report.empty())
    if (auto st = write_headless_report(*result, cli.report); !st) return st;
  const auto& p = s["paging"];
  std::printf("%s (%s, budget %.0f MiB%s): %.0f s flown, %.1f km, in %.1f s wall (%.0fx real time); late tiles %ld "
              "(%.3f s in total); latency p95 %.1f ms; peak resident %.1f MiB; %ld evictions; %ld tiles failed%s%s\n",
              s["route"].get<std::string>().c_str(), s["pager"].get<std::string>().c_str(),
              s["budget_bytes"].get<double>() / 1048576, cli.deterministic ? ", deterministic" : "",
              p["route_s"].get<double>(), p["distance_km"].get<double>(), s["machine"]["wall_s"].get<double>(),
              s["machine"]["faster_than_real_time"].get<double>(), p["late_tiles"].get<long>(),
              p["late_time_total_s"].get<double>(), p["latency_ms"]["p95"].get<double>(),
              p["peak_resident_bytes"].get<double>() / 1048576, p["evictions"].get<long>(), p["tiles_failed"].get<long>(),
              cli.report.empty() ? "" : "; report in ", cli.report.c_str());
  if (cli.soak) return judge_soak(*result, cli);
  return Ok{};
}

}  // namespace fvss::measure
