#include "pipeline/common/worker_pool.h"

#include <time.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace fvss::pipeline {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

WorkerPool::WorkerPool(int threads)
    : threads_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))) {}

Status WorkerPool::run(std::int64_t count, const std::function<Status(std::int64_t)>& item) {
  std::atomic<std::int64_t> next{0};
  return run_on(static_cast<int>(std::min<std::int64_t>(threads_, std::max<std::int64_t>(count, 1))),
                [&]() -> std::int64_t {
                  const std::int64_t i = next.fetch_add(1);
                  return i < count ? i : -1;
                },
                item);
}

Status WorkerPool::run_pulled(const std::function<std::int64_t()>& next, const std::function<Status(std::int64_t)>& item) {
  return run_on(threads_, next, item);
}

Status WorkerPool::run_on(int threads, const std::function<std::int64_t()>& next,
                          const std::function<Status(std::int64_t)>& item) {
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::int64_t first_failed = std::numeric_limits<std::int64_t>::max();
  std::optional<Error> failure;
  auto work = [&] {
    for (;;) {
      if (failed.load()) return;
      const std::int64_t i = next();
      if (i < 0) return;
      Status status = item(i);
      if (status) continue;
      std::lock_guard lock(mutex);
      failed = true;
      if (i < first_failed) {
        first_failed = i;
        failure = status.take_error();
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (auto& w : workers) w.join();
  if (failure) return *failure;
  return Ok{};
}

}  // namespace fvss::pipeline
