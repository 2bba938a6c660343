// fvss-fly CONFIG.json --headless --route ROUTE [--report DIR] [--pager predictive|reactive]
//   [--budget BYTES] [--deterministic] [--model-tile-ms MS] [--model-mb-s MBPS] [--speed X]
//   [--frame-step S] [--duration S] [--soak [--warm-up S]]: a measurement flight without a
// display (headless_run.h), one line of figures on stdout, the report in DIR
// (headless_report.h). With --soak, one record a second and the soak's verdict (soak_report.h)
// after it, in DIR as soak.txt and soak.csv too; a soak that fails is an error. Errors are one
// line, exit 1.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "formats/result.h"
#include "runtime/flight/app_config.h"

namespace fvss::measure {

struct HeadlessCli {
  std::string route;
  std::string report;
  std::string pager;   // empty: the config's
  std::string budget;  // empty: the config's; bytes, or with K, M, G (binary) suffix
  bool deterministic = false;
  double model_tile_ms = 2.0;
  double model_mb_s = 100.0;
  double speed = 1.0;
  double frame_step_s = 1.0 / 30;
  double duration_s = 0;  // 0: the route's
  bool soak = false;
  double warm_up_s = -1;  // < 0: 600 s, or a tenth of a shorter flight
  std::string inject_faults;  // runtime/paging/fault_injection.h
};

// "536870912", "512M", "1.5G", "64MiB": bytes; fails on anything else or below 1 MiB.
Result<std::uint64_t> parse_budget(const std::string& text);

// Runs and reports; the Status is the one error line (without the "fvss-fly: error: " prefix).
Status run_headless_command(const flight::AppConfig& config, const HeadlessCli& cli);

}  // namespace fvss::measure
