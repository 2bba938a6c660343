#include "runtime/app/run_modes.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "runtime/app/frame_log.h"

namespace fvss::app {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Renders frames with the aircraft held until the view's terrain is complete and nothing it
// asked for is still loading; false when `limit_s` of wall time was not enough.
bool settle(FlightViewer& viewer, double limit_s) {
  const double until = now_s() + limit_s;
  int quiet_frames = 0;
  while (now_s() < until) {
    viewer.frame(0);
    const TerrainStatus t = viewer.terrain().status();
    quiet_frames = t.view_complete && t.tiles_loading == 0 ? quiet_frames + 1 : 0;
    if (quiet_frames >= 3) return true;
  }
  return false;
}

}  // namespace

Status run_interactive(FlightViewer& viewer, const std::optional<std::filesystem::path>& frames_csv) {
  std::unique_ptr<FrameLog> log;
  if (frames_csv) {
    auto created = FrameLog::create(*frames_csv);
    if (!created) return created.take_error();
    log = std::move(*created);
  }
  const double first = now_s();
  double last = first;
  while (!viewer.done()) {
    const double t = now_s();
    viewer.frame(t - last);
    last = t;
    if (log) log->record(viewer, (now_s() - t) * 1000);
  }
  if (!log) return Ok{};
  if (Status s = log->close(); !s) return s;
  std::printf("%s: %llu frames logged over %.0f s\n", frames_csv->string().c_str(),
              static_cast<unsigned long long>(log->rows()), now_s() - first);
  return Ok{};
}

std::filesystem::path screenshot_path(const std::filesystem::path& file, flight::ViewMode view, bool several) {
  if (!several) return file;
  std::filesystem::path p = file;
  p.replace_filename(file.stem().string() + "-" + flight::view_mode_name(view) + file.extension().string());
  return p;
}

Status run_scripted(FlightViewer& viewer, const ScriptedRun& run) {
  flight::Flight& flight = viewer.flight();
  const double end = flight.time() + run.after_s;
  while (flight.time() + 1e-9 < end && !flight.crashed() && !viewer.done())
    viewer.frame(std::min(run.frame_step_s, end - flight.time()));
  if (flight.crashed())
    std::fprintf(stderr, "fvss-fly: the aircraft crashed at t = %.1f s: %s\n", flight.time(),
                 flight.outputs().crash_detail.c_str());
  if (run.screenshot) {
    const std::vector<flight::ViewMode> views = run.views.empty() ? std::vector<flight::ViewMode>{viewer.view()} : run.views;
    for (flight::ViewMode view : views) {
      viewer.set_view(view);
      if (!settle(viewer, run.settle_limit_s))
        std::fprintf(stderr, "fvss-fly: warning: the %s view's terrain was still loading after %.0f s\n",
                     flight::view_mode_name(view), run.settle_limit_s);
      const auto path = screenshot_path(*run.screenshot, view, views.size() > 1);
      if (auto s = viewer.screenshot(path); !s) return s;
      std::printf("%s: %s view at t = %.1f s\n", path.string().c_str(), flight::view_mode_name(view), flight.time());
    }
  }
  if (run.csv) {
    if (!viewer.recorder()) return Error{"the flight was not recorded"};
    if (auto s = viewer.recorder()->write(*run.csv); !s) return s;
    std::printf("%s: %zu rows, %.1f s of flight\n", run.csv->string().c_str(), viewer.recorder()->rows(), flight.time());
  }
  return Ok{};
}

}  // namespace fvss::app
