// A headless measurement flight: the pager of the viewer (runtime/paging) over the config's
// database, without OpenSceneGraph or a display, fed each frame with the camera at the
// aircraft's eye and the cameras along its predicted path; the aircraft flown or replayed in
// simulated time (aircraft_motion.h). In deterministic mode loads complete in modelled time and
// the run goes as fast as the machine can; otherwise loads run on worker threads and the
// simulated clock is paced to `speed` times the wall clock, so their latency means what it
// means in the viewer. Every frame of the route leaves a FrameRecord.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "formats/result.h"
#include "runtime/flight/process_memory.h"
#include "runtime/measure/aircraft_motion.h"
#include "runtime/measure/route_file.h"
#include "runtime/paging/database_loader.h"
#include "runtime/paging/pager.h"
#include "runtime/paging/tile_key_hash.h"

namespace fvss::measure {

struct HeadlessOptions {
  std::optional<paging::PagerPolicy> policy;  // default: the config's
  std::optional<std::uint64_t> budget_bytes;  // default: the config's
  bool deterministic = false;
  paging::LoadModel load_model;               // deterministic runs
  double frame_step_s = 1.0 / 30;             // simulated seconds per frame
  double speed = 1;                           // threaded runs: simulated seconds per wall second
  // Seconds of the pager's clock between FrameRecords; 0: every frame. A soak keeps one a second,
  // so its own records do not grow the memory it watches (30 a second for 2 h are 50 MB).
  double record_every_s = 0;
  std::vector<paging::InjectedFault> injected_faults;  // fvss-fly --inject-faults (fault_injection.h)
  std::function<void(const std::string&)> warn;  // one line per tile that cannot be loaded
};

struct FrameRecord {
  int phase = 0;  // 1 flying the route, 2 held at its end until the view is complete
  double time_s = 0, distance_m = 0;
  double east_m = 0, north_m = 0, altitude_m = 0;
  double height_agl_m = 0;  // above the resident terrain under the aircraft; NaN where none is resident
  std::size_t tiles_resident = 0, tiles_drawn = 0;
  int finest_drawn_level = 0;
  std::uint64_t resident_bytes = 0, cpu_bytes = 0, gpu_bytes = 0, rss_bytes = 0;
  std::size_t queued_now = 0, queued_predicted = 0, queued_background = 0, in_flight = 0;
  std::uint64_t issued = 0, completed = 0, cancelled = 0, failed = 0, evictions = 0;  // since the route began
  std::size_t late_tiles = 0;
  std::size_t loads_ready = 0;   // this frame
  double latency_max_s = 0;      // request to ready, the slowest of this frame's
  double selection_ms = 0, update_ms = 0;  // wall clock
  int open_files = -1;            // file descriptors open in the process
  std::uint64_t heap_bytes = 0;   // the C heap in use (process_memory.h), sampled with each record
  std::size_t loads_before = 0;   // loads completed since the route began, before this record's
  std::uint64_t recorder_bytes = 0;  // held by these records and the pager's list of latencies
};

class HeadlessFlight {
 public:
  static Result<std::unique_ptr<HeadlessFlight>> create(const HeadlessRoute& route, const HeadlessOptions& options);

  // One frame of frame_step_s on the pager's clock; `fly` false holds the aircraft where it is.
  // Frames of phase > 0 are recorded.
  void frame(bool fly, int phase);
  // Holds the aircraft until the view is complete and nothing it asked for is loading; false
  // when `limit_s` of the pager's clock was not enough.
  bool settle(double limit_s, int phase);
  // The route is flown: its duration reached, or the motion finished.
  bool route_done();
  // Statistics from now on (the route proper, after the spin-up).
  void start_route();

  const paging::Pager& pager() const { return *pager_; }
  const formats::Manifest& manifest() const { return manifest_; }
  const HeadlessRoute& route() const { return route_; }
  const HeadlessOptions& options() const { return options_; }
  const std::vector<FrameRecord>& records() const { return records_; }
  // Every tile drawn since start_route(): where the route was shown at which level.
  const std::unordered_set<formats::TileKey, paging::TileKeyHash>& drawn_ever() const { return drawn_ever_; }
  double clock_s() const { return clock_s_; }
  double route_start_s() const { return route_start_s_; }
  std::uint64_t peak_rss_bytes() const { return peak_rss_bytes_; }
  std::string problem() { return motion_->problem(); }
  // Tiles that failed to load during the spin-up (the pager's counters restart with the route).
  std::uint64_t failed_before_route() const { return failed_before_route_; }

 private:
  HeadlessFlight(HeadlessRoute route, HeadlessOptions options, paging::PagedDatabase database);
  paging::ViewCamera camera(const AircraftState& s) const;
  void record(const AircraftState& s, int phase);
  void pace() const;

  HeadlessRoute route_;
  HeadlessOptions options_;
  formats::Manifest manifest_;
  std::unique_ptr<paging::Pager> pager_;
  std::unique_ptr<AircraftMotion> motion_;
  std::vector<FrameRecord> records_;
  flight::FreePageReturn free_pages_;  // as the viewer: the same memory for the same flight
  std::unordered_set<formats::TileKey, paging::TileKeyHash> drawn_ever_;
  double clock_s_ = 0, route_start_s_ = 0, distance_m_ = 0, flown_s_ = 0;
  std::optional<paging::Vec3> last_position_;
  std::size_t latencies_seen_ = 0;
  double last_record_s_ = -1e300;
  std::uint64_t failed_before_route_ = 0;
  std::uint64_t peak_rss_bytes_ = 0;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace fvss::measure
