// The pager's queue of tile loads, shared by the pager (which rewrites it every frame) and the
// workers (which take from it). Urgency first (needed now > predicted > background), then the
// score (higher first), then the key, so the order never depends on timing. A request the
// pager no longer wants is removed before a worker sees it: that is cancellation.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <unordered_map>

#include "formats/tile_key.h"
#include "runtime/paging/tile_key_hash.h"

namespace fvss::paging {

enum class Urgency : std::uint8_t { kNeededNow = 0, kPredicted = 1, kBackground = 2 };
inline constexpr int kUrgencyCount = 3;

struct WantedLoad {
  formats::TileKey key;
  Urgency urgency = Urgency::kNeededNow;
  double score = 0;  // higher is served first within an urgency
};

struct LoadRequest {
  formats::TileKey key;
  Urgency urgency = Urgency::kNeededNow;
  double score = 0;
  double issued_s = 0;  // pager clock when first requested
};

class RequestQueue {
 public:
  struct SyncCounts {
    std::size_t issued = 0;
    std::size_t cancelled = 0;
  };

  // Pager thread: afterwards the queue holds exactly the wanted tiles that are not in flight,
  // at their new urgency and score. `wanted` holds each key once.
  SyncCounts sync(std::span<const WantedLoad> wanted, double now_s);
  // Pager thread: at most `count` more requests of the urgency go to workers until the next
  // call; the rest wait in the queue (the budget has no room for them). A request taken counts
  // against its own urgency's limit and every less urgent one's. Unlimited at first.
  void set_dispatch_limit(Urgency urgency, std::size_t count);
  // Pager thread: the load of `key` has been delivered; it is no longer in flight.
  void finish(const formats::TileKey& key);

  // Workers: the most urgent dispatchable request, now in flight; pop_wait blocks until there
  // is one and returns nullopt once the queue is closed.
  std::optional<LoadRequest> pop_wait();
  std::optional<LoadRequest> try_pop();
  void close();

  std::size_t queued(Urgency urgency) const;
  std::size_t in_flight() const;
  bool holds(const formats::TileKey& key) const;  // queued or in flight

 private:
  struct Order {
    bool operator()(const LoadRequest& a, const LoadRequest& b) const;
  };
  std::optional<LoadRequest> pop_locked();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::set<LoadRequest, Order> queue_;
  std::unordered_map<formats::TileKey, std::set<LoadRequest, Order>::iterator, TileKeyHash> queued_;
  std::unordered_map<formats::TileKey, LoadRequest, TileKeyHash> in_flight_;
  std::size_t dispatch_limit_[kUrgencyCount] = {SIZE_MAX, SIZE_MAX, SIZE_MAX};
  bool closed_ = false;
};

}  // namespace fvss::paging
