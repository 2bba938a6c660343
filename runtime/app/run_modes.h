// How fvss-fly runs a flight: interactively (real time, until the window closes, optionally
// logging every frame), scripted
// (flies a given simulated time at a fixed frame step, then writes screenshots of the chosen
// views once their terrain has loaded, and the flight's CSV), or as a benchmark (real time for
// a number of frames from a cold start, then a JSON report of start-up and frame times).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "formats/result.h"
#include "runtime/app/flight_viewer.h"

namespace fvss::app {

// `frames_csv`: the frame log (frame_log.h), one row per frame.
Status run_interactive(FlightViewer& viewer, const std::optional<std::filesystem::path>& frames_csv = std::nullopt);

struct ScriptedRun {
  double after_s = 0;                          // simulated seconds flown before the screenshots
  double frame_step_s = 1.0 / 30;              // simulated time per rendered frame
  std::optional<std::filesystem::path> screenshot;
  std::vector<flight::ViewMode> views;                 // several: FILE-<view>.png each; empty: the config's view
  std::optional<std::filesystem::path> csv;
  double settle_limit_s = 60;                  // wall time allowed for a view's terrain to load
};

// The file a view's screenshot goes to: `file` itself for a single view, else "file-<view>.ext".
std::filesystem::path screenshot_path(const std::filesystem::path& file, flight::ViewMode view, bool several);

Status run_scripted(FlightViewer& viewer, const ScriptedRun& run);

struct BenchmarkRun {
  int frames = 600;
  std::filesystem::path report_json;
  std::optional<std::filesystem::path> frames_csv;  // one row per frame: its times and paging
};

Status run_benchmark(FlightViewer& viewer, const BenchmarkRun& run);

}  // namespace fvss::app
