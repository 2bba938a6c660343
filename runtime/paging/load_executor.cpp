#include "runtime/paging/load_executor.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

namespace fvss::paging {
namespace {

class ThreadedExecutor final : public LoadExecutor {
 public:
  ThreadedExecutor(RequestQueue& queue, LoadJob job, int threads) : queue_(queue), job_(std::move(job)) {
    assert(threads >= 1);
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  }
  ~ThreadedExecutor() override {
    queue_.close();
    for (std::thread& worker : workers_) worker.join();
  }

  std::vector<LoadCompletion> collect(double) override {
    std::lock_guard lock(mutex_);
    return std::exchange(done_, {});
  }

 private:
  void work() {
    while (const std::optional<LoadRequest> request = queue_.pop_wait()) {
      const auto start = std::chrono::steady_clock::now();
      Result<LoadedTile> result = job_(request->key);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard lock(mutex_);
      done_.push_back({*request, std::move(result), seconds});
    }
  }

  RequestQueue& queue_;
  LoadJob job_;
  std::mutex mutex_;
  std::vector<LoadCompletion> done_;
  std::vector<std::thread> workers_;
};

class ModelledExecutor final : public LoadExecutor {
 public:
  ModelledExecutor(RequestQueue& queue, LoadJob job, LoadModel model, int lanes)
      : queue_(queue), job_(std::move(job)), model_(model), lanes_(static_cast<std::size_t>(lanes)) {
    assert(lanes >= 1);
  }

  // Replays the lanes' events in time order up to now_s: a lane finishing a load delivers it
  // and takes the next request; requests issued at the last update start no earlier than that.
  std::vector<LoadCompletion> collect(double now_s) override {
    std::vector<LoadCompletion> done;
    std::vector<bool> starved(lanes_.size(), false);
    for (;;) {
      Lane* lane = next_event(starved);
      if (!lane || lane->event_s() > now_s) break;
      if (lane->job) {
        lane->free_s = lane->job->done_s;
        done.push_back(std::move(lane->job->completion));
        lane->job.reset();
        continue;
      }
      std::optional<LoadRequest> request = queue_.try_pop();
      if (!request) {
        starved[static_cast<std::size_t>(lane - lanes_.data())] = true;
        continue;
      }
      start(*lane, *request);
    }
    for (Lane& lane : lanes_)
      if (!lane.job) lane.free_s = std::max(lane.free_s, now_s);
    return done;
  }

 private:
  struct Running {
    double done_s = 0;
    LoadCompletion completion;
  };
  struct Lane {
    double free_s = 0;
    std::optional<Running> job;
    double event_s() const { return job ? job->done_s : free_s; }
  };

  Lane* next_event(const std::vector<bool>& starved) {
    Lane* best = nullptr;
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
      Lane& lane = lanes_[i];
      if (!lane.job && starved[i]) continue;
      if (!best || lane.event_s() < best->event_s()) best = &lane;
    }
    return best;
  }

  void start(Lane& lane, const LoadRequest& request) {
    const double start_s = std::max(lane.free_s, request.issued_s);
    Result<LoadedTile> result = job_(request.key);
    const double bytes = result ? static_cast<double>(result->bytes_read) : 0.0;
    const double latency = model_.per_tile_s + bytes * model_.per_byte_s;
    lane.job = Running{start_s + latency, LoadCompletion{request, std::move(result), latency}};
  }

  RequestQueue& queue_;
  LoadJob job_;
  LoadModel model_;
  std::vector<Lane> lanes_;
};

}  // namespace

std::unique_ptr<LoadExecutor> make_threaded_executor(RequestQueue& queue, LoadJob job, int threads) {
  return std::make_unique<ThreadedExecutor>(queue, std::move(job), threads);
}

std::unique_ptr<LoadExecutor> make_modelled_executor(RequestQueue& queue, LoadJob job, LoadModel model, int lanes) {
  return std::make_unique<ModelledExecutor>(queue, std::move(job), model, lanes);
}

}  // namespace fvss::paging
