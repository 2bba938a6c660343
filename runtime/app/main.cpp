// fvss-fly: the runtime's command-line entry. Parses the command line and runs the viewer or
// a measurement; any failure is one line on stderr with a non-zero exit.
//   fvss-fly CONFIG.json [--frames-csv F.csv]             fly in a window (logging each frame)
//   fvss-fly CONFIG.json --screenshot F --after S         fly S simulated seconds, write F, exit
//   fvss-fly CONFIG.json --screenshot F --screenshot-views chase,cockpit [--csv FLIGHT.csv]
//   fvss-fly CONFIG.json --benchmark-frames N --report-json R.json [--frames-csv F.csv]
//   fvss-fly CONFIG.json --headless --route R.json --report DIR   measure paging (headless_command.h)
// --route R.json without --headless flies the route's start, autopilot and terrain following in
// the viewer (any of the modes above).
//   fvss-fly fdm ...                                     the flight model alone (fdm_command.h)
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "runtime/app/fdm_command.h"
#include "runtime/app/flight_viewer.h"
#include "runtime/app/run_modes.h"
#include "runtime/flight/app_config.h"
#include "runtime/flight/process_memory.h"
#include "runtime/measure/headless_command.h"
#include "runtime/measure/route_file.h"
#include "runtime/paging/fault_injection.h"

namespace {

struct FlyCli {
  std::string config;
  std::string database;
  std::string view;
  std::string screenshot;
  std::string screenshot_views;
  std::string csv;
  std::string report_json;
  std::string frames_csv;
  std::string joystick = "/dev/input/js0";
  bool joystick_given = false;
  double after_s = -1;
  double frame_step_s = 1.0 / 30;
  int benchmark_frames = 0;
  bool headless = false;
  fvss::measure::HeadlessCli measure;
};

int fail(const std::string& message) {
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::fprintf(stderr, "fvss-fly: error: %s\n", line.c_str());
  return 1;
}

fvss::Result<std::vector<fvss::flight::ViewMode>> parse_views(const std::string& list) {
  std::vector<fvss::flight::ViewMode> views;
  std::stringstream s(list);
  for (std::string name; std::getline(s, name, ',');) {
    const auto mode = fvss::flight::view_mode_from_name(name);
    if (!mode) return fvss::Error{"--screenshot-views: '" + name + "' is not a view (chase, cockpit, tower, free)"};
    views.push_back(*mode);
  }
  return views;
}

int run(const FlyCli& cli) {
  if (cli.config.empty()) return fail("a configuration file is required (see fvss-fly --help)");
  auto config = fvss::flight::load_app_config(cli.config);
  if (!config) return fail(config.error());
  if (!cli.database.empty()) config->database = cli.database;
  if (!cli.view.empty()) {
    const auto mode = fvss::flight::view_mode_from_name(cli.view);
    if (!mode) return fail("--view: '" + cli.view + "' is not a view (chase, cockpit, tower, free)");
    config->view.initial = *mode;
  }
  if (!cli.headless && !cli.measure.budget.empty()) {  // headless applies its own (headless_command.h)
    auto budget = fvss::measure::parse_budget(cli.measure.budget);
    if (!budget) return fail(budget.error());
    config->paging.budget_bytes = *budget;
  }
  if (cli.headless) {
    fvss::measure::HeadlessCli measure = cli.measure;
    measure.frame_step_s = cli.frame_step_s;
    if (auto s = fvss::measure::run_headless_command(*config, measure); !s) return fail(s.error());
    return 0;
  }
  std::optional<double> terrain_following_agl_m;
  if (!cli.measure.route.empty()) {
    auto route = fvss::measure::load_route(*config, cli.measure.route);
    if (!route) return fail(route.error());
    if (route->trajectory_csv) return fail(cli.measure.route + ": a recorded trajectory is replayed only with --headless");
    const fvss::flight::ViewMode view = config->view.initial;  // --view stays
    config = std::move(route->config);
    config->view.initial = view;
    terrain_following_agl_m = route->height_agl_m;
  }
  auto views = parse_views(cli.screenshot_views);
  if (!views) return fail(views.error());
  if (!views->empty() && cli.screenshot.empty()) return fail("--screenshot-views needs --screenshot FILE");
  const bool benchmark = cli.benchmark_frames > 0;
  if (benchmark && cli.report_json.empty()) return fail("--benchmark-frames needs --report-json FILE");
  const bool scripted = !cli.screenshot.empty() || cli.after_s >= 0;
  if (scripted && !cli.frames_csv.empty()) return fail("--frames-csv logs a benchmark's or an interactive flight's frames, not a scripted one's");

  fvss::app::ViewerOptions options;
  options.joystick_device = cli.joystick;
  options.joystick_asked_for = cli.joystick_given;
  options.record_csv = !cli.csv.empty();
  options.terrain_following_agl_m = terrain_following_agl_m;
  if (!cli.measure.inject_faults.empty()) {
    auto faults = fvss::paging::parse_injected_faults(cli.measure.inject_faults);
    if (!faults) return fail(faults.error());
    options.injected_faults = std::move(*faults);
  }
  // The pager's lines already begin with "warning: ".
  options.warn = [](const std::string& line) {
    const bool labelled = line.rfind("warning: ", 0) == 0;
    std::fprintf(stderr, "fvss-fly: %s%s\n", labelled ? "" : "warning: ", line.c_str());
  };
  auto viewer = fvss::app::FlightViewer::create(*config, options);
  if (!viewer) return fail(viewer.error());

  fvss::Status status = fvss::Ok{};
  if (benchmark) {
    fvss::app::BenchmarkRun run{cli.benchmark_frames, cli.report_json, std::nullopt};
    if (!cli.frames_csv.empty()) run.frames_csv = cli.frames_csv;
    status = fvss::app::run_benchmark(**viewer, run);
  } else if (scripted) {
    fvss::app::ScriptedRun run;
    run.after_s = std::max(cli.after_s, 0.0);
    run.frame_step_s = cli.frame_step_s;
    if (!cli.screenshot.empty()) run.screenshot = cli.screenshot;
    run.views = *views;
    if (!cli.csv.empty()) run.csv = cli.csv;
    status = fvss::app::run_scripted(**viewer, run);
  } else {
    std::optional<std::filesystem::path> frames_csv;
    if (!cli.frames_csv.empty()) frames_csv = cli.frames_csv;
    status = fvss::app::run_interactive(**viewer, frames_csv);
    if (status && !cli.csv.empty()) status = (*viewer)->recorder()->write(cli.csv);
  }
  if (!status) return fail(status.error());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fvss::flight::return_large_blocks_to_the_system();  // a flat resident set for hours (process_memory.h)
  CLI::App app{"fvss-fly: flies an aircraft over an FVSS terrain database", "fvss-fly"};
  app.set_version_flag("--version", std::string("fvss-fly ") + FVSS_VERSION);
  FlyCli cli;
  app.add_option("config", cli.config, "Application configuration (JSON, data/configs/README.md)");
  app.add_option("--database", cli.database, "Database directory (overrides the configuration's)");
  app.add_option("--view", cli.view, "Initial view: chase, cockpit, tower or free");
  app.add_option("--screenshot", cli.screenshot, "Fly, write this PNG, exit");
  app.add_option("--after", cli.after_s, "Simulated seconds to fly before the screenshot (default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--screenshot-views", cli.screenshot_views,
                 "Views to screenshot, comma-separated (chase,cockpit): FILE-<view>.png each");
  app.add_option("--csv", cli.csv, "Write the flight's CSV (one row per flight-model step)");
  app.add_option("--frame-step", cli.frame_step_s, "Simulated seconds per frame of a scripted run (default 1/30)")
      ->check(CLI::Range(0.001, 1.0));
  app.add_option("--benchmark-frames", cli.benchmark_frames, "Fly this many frames in real time and report")
      ->check(CLI::PositiveNumber);
  app.add_option("--report-json", cli.report_json, "Where --benchmark-frames writes its figures");
  app.add_option("--frames-csv", cli.frames_csv, "One row per frame: --benchmark-frames' times and paging; an interactive flight's times, state, controls and memory (frame_log.h)");
  app.add_option("--joystick", cli.joystick, "Joystick device (default /dev/input/js0, quietly absent; a named one that cannot be opened is a warning)");
  app.add_flag("--headless", cli.headless, "Measure paging on a scripted route, without a display");
  fvss::measure::HeadlessCli& m = cli.measure;
  app.add_option("--route", m.route, "A route to fly (data/routes/*.json): measured with --headless, else in the viewer");
  app.add_option("--report", m.report, "Headless: write CSV, JSON summary and PNG plots into this folder");
  app.add_option("--pager", m.pager, "Headless: predictive or reactive (default: the configuration's)");
  app.add_option("--budget", m.budget, "The pager's memory budget in bytes, or with K, M, G (default: the configuration's)");
  app.add_flag("--deterministic", m.deterministic, "Headless: loads complete in modelled time (identical run to run)");
  app.add_option("--model-tile-ms", m.model_tile_ms, "Deterministic load model: milliseconds per tile (default 2)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--model-mb-s", m.model_mb_s, "Deterministic load model: MB/s read and decoded (default 100)")
      ->check(CLI::PositiveNumber);
  app.add_option("--duration", m.duration_s, "Headless: simulated seconds to fly (overrides the route's)")
      ->check(CLI::Range(1.0, 7 * 86400.0));
  app.add_option("--inject-faults", m.inject_faults,
                 "Testing: faults in the tile reads, fail:L/X/Y, stall:L/X/Y:S, change:L/X/Y (rewrites the file!), comma-separated");
  app.add_flag("--soak", m.soak, "Headless: judge the flight as a soak (memory, latency, late tiles, files: soak_report.h)");
  app.add_option("--warm-up", m.warm_up_s, "--soak: seconds before the figures count (default 600, or a tenth of a shorter flight)")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--speed", m.speed, "Headless with threads: simulated seconds per wall second (default 1; 0 unpaced)")
      ->check(CLI::NonNegativeNumber);
  const fvss::app::FdmCommand fdm(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and --version
    // CLI11 checks requirements before unknown arguments; the unknown one is the real mistake.
    const auto unknown = app.remaining(true);
    std::string why = unknown.empty() ? e.what() : "unknown argument '" + unknown.front() + "'";
    std::replace(why.begin(), why.end(), '\n', ' ');
    std::fprintf(stderr, "fvss-fly: error: %s (see fvss-fly --help)\n", why.c_str());
    return 2;
  }
  if (fdm.selected()) return fdm.run();
  cli.joystick_given = app.count("--joystick") > 0;
  return run(cli);
}
