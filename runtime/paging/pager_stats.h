// What a pager reports each frame: residency now, and counters since the start (or the last
// reset). Bytes are the tile_memory.h estimates; times are on the pager's clock except
// load_time_s and the *_time_s of the update itself, which are wall clock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/paging/request_queue.h"

namespace fvss::paging {

struct PagerStats {
  // Now.
  std::size_t tiles_resident = 0;   // loaded, ready or still compiling
  std::size_t tiles_compiling = 0;  // loaded, waiting for their GL objects
  std::size_t tiles_drawn = 0;
  std::uint64_t cpu_bytes = 0;
  std::uint64_t gpu_bytes = 0;
  std::uint64_t budget_bytes = 0;
  std::size_t queued[kUrgencyCount] = {};  // by Urgency
  std::size_t in_flight = 0;
  // Tiles the current view needs at the required error that are not ready to draw.
  std::size_t late_tiles = 0;

  // Since the start or reset_statistics().
  std::uint64_t requests_issued = 0;
  std::uint64_t requests_completed = 0;    // loaded and admitted
  std::uint64_t requests_cancelled = 0;    // no longer wanted: removed from the queue, or delivered stale
  std::uint64_t requests_failed = 0;       // missing or corrupt tiles
  std::uint64_t dropped_over_budget = 0;   // loaded but no room under the budget
  std::uint64_t evictions = 0;
  std::uint64_t bytes_read = 0;
  std::uint64_t peak_bytes = 0;
  std::uint64_t late_episodes = 0;         // a tile late from one frame until it is drawn or not needed
  double late_time_total_s = 0;            // of the episodes that ended
  double late_time_max_s = 0;
  std::vector<double> load_latency_s;      // request to ready to draw, one per tile
  std::vector<double> load_time_s;         // read + decode + build on a worker, one per tile
  // The last update, wall clock.
  double selection_time_s = 0;
  double update_time_s = 0;

  std::uint64_t resident_bytes() const { return cpu_bytes + gpu_bytes; }
};

}  // namespace fvss::paging
