// The interactive viewer's frame log (fvss-fly CONFIG --frames-csv FILE without
// --benchmark-frames): one CSV row per frame of the real frame loop, written as it goes, so a
// long hand-flown session shows afterwards how its frame times and memory behaved and what the
// pilot did. Columns:
//   wall_s, frame_ms                   since the log opened; the frame's own wall time
//   flight_time_s, paused, autopilot, crashed   the flight's clock and state
//   view                               0 chase, 1 cockpit, 2 tower, 3 free (flight::ViewMode)
//   altitude_m, airspeed_km_h, heading_deg, pitch_deg, bank_deg
//   elevator, aileron, rudder, throttle    the controls applied (pilot or autopilot)
//   rss_MiB, heap_MiB, heap_free_MiB, open_files   sampled once a second (reading /proc each
//                                      frame would cost more than the frame), repeated in
//                                      between; heap_free is what the arenas keep unused
//   tiles_resident, tiles_drawn, tiles_loading, resident_MiB   the pager's
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>

#include "formats/result.h"
#include "runtime/app/flight_viewer.h"

namespace fvss::app {

class FrameLog {
 public:
  static Result<std::unique_ptr<FrameLog>> create(const std::filesystem::path& path);
  ~FrameLog();
  FrameLog(const FrameLog&) = delete;
  FrameLog& operator=(const FrameLog&) = delete;

  // After each frame: its wall time and the state it left.
  void record(FlightViewer& viewer, double frame_ms);
  // Flushes and closes; the error names the file (a full disk shows here).
  Status close();
  std::uint64_t rows() const { return rows_; }

 private:
  struct Memory {
    double rss_mib = 0, heap_mib = 0, heap_free_mib = 0;
    int open_files = 0;
  };
  FrameLog(std::FILE* file, std::filesystem::path path);
  bool sample_memory(double wall_s);  // true when it sampled

  std::FILE* file_;
  std::filesystem::path path_;
  double start_s_ = 0, next_sample_s_ = 0;
  Memory memory_;
  std::uint64_t rows_ = 0;
  bool write_failed_ = false;
};

}  // namespace fvss::app
