#include "runtime/app/frame_log.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <utility>

#include "runtime/flight/process_memory.h"

namespace fvss::app {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;
constexpr double kDeg = 180.0 / M_PI;
constexpr double kMemoryPeriodS = 1.0;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Result<std::unique_ptr<FrameLog>> FrameLog::create(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return Error{"cannot write " + path.string() + ": " + std::strerror(errno)};
  std::unique_ptr<FrameLog> log(new FrameLog(f, path));
  std::fprintf(f,
               "wall_s,frame_ms,flight_time_s,paused,autopilot,crashed,view,altitude_m,airspeed_km_h,heading_deg,pitch_deg,"
               "bank_deg,elevator,aileron,rudder,throttle,rss_MiB,heap_MiB,heap_free_MiB,open_files,tiles_resident,tiles_drawn,"
               "tiles_loading,resident_MiB\n");
  return log;
}

FrameLog::FrameLog(std::FILE* file, std::filesystem::path path)
    : file_(file), path_(std::move(path)), start_s_(now_s()), next_sample_s_(0) {}

FrameLog::~FrameLog() {
  if (file_) std::fclose(file_);
}

bool FrameLog::sample_memory(double wall_s) {
  if (wall_s < next_sample_s_) return false;
  next_sample_s_ = wall_s + kMemoryPeriodS;
  memory_ = {static_cast<double>(flight::resident_set_bytes()) / kMiB,
             static_cast<double>(flight::heap_in_use_bytes()) / kMiB, static_cast<double>(flight::heap_free_bytes()) / kMiB,
             flight::open_file_count()};
  return true;
}

void FrameLog::record(FlightViewer& viewer, double frame_ms) {
  const double wall_s = now_s() - start_s_;
  const bool sampled = sample_memory(wall_s);
  flight::Flight& flight = viewer.flight();
  const fdm::Outputs& o = flight.outputs();
  const TerrainStatus t = viewer.terrain().status();
  const int written = std::fprintf(
      file_, "%.3f,%.2f,%.3f,%d,%d,%d,%d,%.1f,%.1f,%.1f,%.2f,%.2f,%.4f,%.4f,%.4f,%.3f,%.2f,%.2f,%.2f,%d,%zu,%zu,%zu,%.2f\n",
      wall_s, frame_ms, flight.time(), flight.paused() ? 1 : 0, flight.autopilot_engaged() ? 1 : 0, flight.crashed() ? 1 : 0,
      static_cast<int>(viewer.view()), o.altitude, o.airspeed * 3.6, o.euler.yaw * kDeg, o.euler.pitch * kDeg,
      o.euler.roll * kDeg, o.controls.elevator, o.controls.aileron, o.controls.rudder, o.controls.throttle,
      memory_.rss_mib, memory_.heap_mib, memory_.heap_free_mib, memory_.open_files, t.tiles_resident, t.tiles_drawn, t.tiles_loading,
      static_cast<double>(t.resident_bytes) / kMiB);
  write_failed_ = write_failed_ || written < 0;
  ++rows_;
  if (sampled) std::fflush(file_);  // once a second: a killed session leaves its log
}

Status FrameLog::close() {
  std::FILE* f = std::exchange(file_, nullptr);
  const bool failed = std::fclose(f) != 0 || write_failed_;
  if (failed) return Error{"cannot write " + path_.string() + ": " + std::strerror(errno)};
  return Ok{};
}

}  // namespace fvss::app
