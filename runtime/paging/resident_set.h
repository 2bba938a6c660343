// The tiles a pager holds, what each costs, and which one the budget gives up first.
// Invariant kept by the pager: the set is closed under parents (a tile is loaded only below a
// resident parent and only leaves are evicted), so a coarser tile is always there to fall back on.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "formats/tile_key.h"
#include "runtime/paging/request_queue.h"
#include "runtime/paging/selection.h"
#include "runtime/paging/tile_key_hash.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::paging {

// How much the frame's views use a tile: what protects it from eviction. A load may evict only
// tiles used less than the load itself is wanted.
enum class Use : int { kUnused = 0, kBackground = 1, kPredicted = 2, kNeededNow = 3 };
inline Use use_of(Urgency urgency) { return static_cast<Use>(3 - static_cast<int>(urgency)); }

struct Resident {
  LoadedTile loaded;
  std::vector<formats::TileKey> children;
  ReadyTile view;  // its children span refers to `children`
  bool ready = false;
  double requested_s = 0;
  Use use = Use::kUnused;
  double last_used_s = 0;
  std::uint64_t last_used_frame = 0;
};

class ResidentSet final : public TileLookup {
 public:
  const ReadyTile* ready(const formats::TileKey& key) const override;
  bool failed(const formats::TileKey& key) const override { return failed_.count(key) != 0; }

  Resident* find(const formats::TileKey& key);
  const Resident* find(const formats::TileKey& key) const;
  void insert(const formats::TileKey& key, Resident resident);
  void erase(const formats::TileKey& key);
  // Returns false when the key had already failed (it is reported once).
  bool mark_failed(const formats::TileKey& key) { return failed_.insert(key).second; }

  // No child of it is resident: evicting it keeps the set closed under parents.
  bool is_leaf(const formats::TileKey& key) const;
  // The leaf to give up first among those used less than `below`: unused before background
  // before predicted, then least recently used, then the finer; nullopt when there is none.
  std::optional<formats::TileKey> eviction_candidate(Use below) const;
  // Reactive expiry: the least recently used leaf unused since before frame `frame` and time `time_s`.
  std::optional<formats::TileKey> expired_candidate(std::uint64_t frame, double time_s) const;
  std::uint64_t bytes_used_below(Use below) const;

  void clear_uses();
  std::unordered_map<formats::TileKey, Resident, TileKeyHash>& all() { return tiles_; }
  const std::unordered_map<formats::TileKey, Resident, TileKeyHash>& all() const { return tiles_; }
  std::size_t size() const { return tiles_.size(); }
  std::uint64_t cpu_bytes() const { return cpu_bytes_; }
  std::uint64_t gpu_bytes() const { return gpu_bytes_; }
  std::uint64_t bytes() const { return cpu_bytes_ + gpu_bytes_; }

 private:
  std::unordered_map<formats::TileKey, Resident, TileKeyHash> tiles_;
  std::unordered_set<formats::TileKey, TileKeyHash> failed_;
  std::uint64_t cpu_bytes_ = 0, gpu_bytes_ = 0;
};

}  // namespace fvss::paging
