#include "runtime/paging/request_queue.h"

#include <limits>
#include <tuple>
#include <unordered_set>

namespace fvss::paging {

bool RequestQueue::Order::operator()(const LoadRequest& a, const LoadRequest& b) const {
  return std::tuple(a.urgency, -a.score, a.key) < std::tuple(b.urgency, -b.score, b.key);
}

RequestQueue::SyncCounts RequestQueue::sync(std::span<const WantedLoad> wanted, double now_s) {
  SyncCounts counts;
  std::unordered_set<formats::TileKey, TileKeyHash> keep;
  keep.reserve(wanted.size());
  for (const WantedLoad& w : wanted) keep.insert(w.key);
  {
    std::lock_guard lock(mutex_);
    for (auto it = queued_.begin(); it != queued_.end();) {
      if (keep.count(it->first)) {
        ++it;
        continue;
      }
      queue_.erase(it->second);
      it = queued_.erase(it);
      ++counts.cancelled;
    }
    for (const WantedLoad& w : wanted) {
      if (in_flight_.count(w.key)) continue;
      const auto found = queued_.find(w.key);
      LoadRequest request{w.key, w.urgency, w.score, now_s};
      if (found != queued_.end()) {
        if (found->second->urgency == w.urgency && found->second->score == w.score) continue;
        request.issued_s = found->second->issued_s;
        queue_.erase(found->second);
        found->second = queue_.insert(request).first;
      } else {
        queued_.emplace(w.key, queue_.insert(request).first);
        ++counts.issued;
      }
    }
  }
  wake_.notify_all();
  return counts;
}

void RequestQueue::set_dispatch_limit(Urgency urgency, std::size_t count) {
  {
    std::lock_guard lock(mutex_);
    dispatch_limit_[static_cast<int>(urgency)] = count;
  }
  if (count > 0) wake_.notify_all();
}

void RequestQueue::finish(const formats::TileKey& key) {
  std::lock_guard lock(mutex_);
  in_flight_.erase(key);
}

std::optional<LoadRequest> RequestQueue::pop_locked() {
  for (int u = 0; u < kUrgencyCount; ++u) {
    if (dispatch_limit_[u] == 0) continue;
    // The first request of this urgency: the highest score sorts first.
    const LoadRequest probe{formats::TileKey{}, static_cast<Urgency>(u), std::numeric_limits<double>::infinity(), 0};
    const auto it = queue_.lower_bound(probe);
    if (it == queue_.end() || it->urgency != probe.urgency) continue;
    const LoadRequest request = *it;
    queued_.erase(request.key);
    queue_.erase(it);
    in_flight_.emplace(request.key, request);
    // The load takes room that every less urgent load would otherwise have had.
    for (int v = u; v < kUrgencyCount; ++v)
      if (dispatch_limit_[v] != SIZE_MAX && dispatch_limit_[v] > 0) --dispatch_limit_[v];
    return request;
  }
  return std::nullopt;
}

std::optional<LoadRequest> RequestQueue::pop_wait() {
  std::unique_lock lock(mutex_);
  std::optional<LoadRequest> request;
  wake_.wait(lock, [&] { return closed_ || (request = pop_locked()).has_value(); });
  if (closed_) return std::nullopt;
  return request;
}

std::optional<LoadRequest> RequestQueue::try_pop() {
  std::lock_guard lock(mutex_);
  if (closed_) return std::nullopt;
  return pop_locked();
}

void RequestQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  wake_.notify_all();
}

std::size_t RequestQueue::queued(Urgency urgency) const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const LoadRequest& r : queue_) n += r.urgency == urgency;
  return n;
}

std::size_t RequestQueue::in_flight() const {
  std::lock_guard lock(mutex_);
  return in_flight_.size();
}

bool RequestQueue::holds(const formats::TileKey& key) const {
  std::lock_guard lock(mutex_);
  return queued_.count(key) || in_flight_.count(key);
}

}  // namespace fvss::paging
