// A fixed set of worker threads that run the items 0..count-1 of a job, each exactly once, in
// any order. Outputs must not depend on the order (the build writes item i's result to slot
// i), which is what keeps builds deterministic however the threads interleave.
#pragma once

#include <functional>

#include "formats/result.h"

namespace fvss::pipeline {

// CPU seconds the calling thread has used: what a piece of work costs, unlike wall time, on a
// machine that other work shares.
double thread_cpu_seconds();

class WorkerPool {
 public:
  explicit WorkerPool(int threads);  // threads <= 0: one per core
  int thread_count() const { return threads_; }
  // Runs item(i) for i in [0, count). Stops handing out items after the first failure and
  // returns the failure of the lowest-numbered item that ran and failed, or Ok.
  Status run(std::int64_t count, const std::function<Status(std::int64_t)>& item);
  // The same for items handed out by `next` (called from every worker, thread-safe), until it
  // returns a negative number: how a distributed build feeds each rank's pool (cluster.h).
  Status run_pulled(const std::function<std::int64_t()>& next, const std::function<Status(std::int64_t)>& item);

 private:
  Status run_on(int threads, const std::function<std::int64_t()>& next, const std::function<Status(std::int64_t)>& item);
  int threads_;
};

}  // namespace fvss::pipeline
