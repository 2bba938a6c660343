// Who runs the loads the request queue holds: worker threads in real time, or a model of them in
// simulated time. The model (a latency per tile plus a latency per byte read, on a fixed number
// of lanes) makes a run's paging decisions depend only on its inputs, never on the machine:
// the loads themselves still run, on the caller's thread, so the tiles are real.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "formats/result.h"
#include "runtime/paging/request_queue.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::paging {

using LoadJob = std::function<Result<LoadedTile>(const formats::TileKey&)>;

struct LoadCompletion {
  LoadRequest request;
  Result<LoadedTile> result;
  double load_time_s = 0;  // read + decode (+ build): measured on a worker, or modelled
};

class LoadExecutor {
 public:
  virtual ~LoadExecutor() = default;
  // Pager thread, once per update: the loads that finished by now_s (pager clock).
  virtual std::vector<LoadCompletion> collect(double now_s) = 0;
};

struct LoadModel {
  double per_tile_s = 0.002;   // open, seek, decode set-up
  double per_byte_s = 10e-9;   // 100 MB/s of read + decode
};

// `threads` workers take from `queue` until it is closed; the destructor closes and joins.
std::unique_ptr<LoadExecutor> make_threaded_executor(RequestQueue& queue, LoadJob job, int threads);
// `lanes` modelled workers; loads run inside collect(), in the order the model starts them.
std::unique_ptr<LoadExecutor> make_modelled_executor(RequestQueue& queue, LoadJob job, LoadModel model, int lanes);

}  // namespace fvss::paging
