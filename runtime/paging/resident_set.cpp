#include "runtime/paging/resident_set.h"

#include <cassert>
#include <tuple>

namespace fvss::paging {

const ReadyTile* ResidentSet::ready(const formats::TileKey& key) const {
  const Resident* resident = find(key);
  return resident && resident->ready ? &resident->view : nullptr;
}

Resident* ResidentSet::find(const formats::TileKey& key) {
  const auto it = tiles_.find(key);
  return it == tiles_.end() ? nullptr : &it->second;
}

const Resident* ResidentSet::find(const formats::TileKey& key) const {
  const auto it = tiles_.find(key);
  return it == tiles_.end() ? nullptr : &it->second;
}

void ResidentSet::insert(const formats::TileKey& key, Resident resident) {
  const auto [it, inserted] = tiles_.emplace(key, std::move(resident));
  assert(inserted);
  Resident& r = it->second;
  r.view.children = r.children;  // the span must refer to the copy in the map
  cpu_bytes_ += r.loaded.memory.cpu_bytes;
  gpu_bytes_ += r.loaded.memory.gpu_bytes;
}

void ResidentSet::erase(const formats::TileKey& key) {
  const auto it = tiles_.find(key);
  assert(it != tiles_.end());
  cpu_bytes_ -= it->second.loaded.memory.cpu_bytes;
  gpu_bytes_ -= it->second.loaded.memory.gpu_bytes;
  tiles_.erase(it);
}

bool ResidentSet::is_leaf(const formats::TileKey& key) const {
  const Resident* resident = find(key);
  if (!resident) return false;
  for (const formats::TileKey& child : resident->children)
    if (tiles_.count(child)) return false;
  return true;
}

std::optional<formats::TileKey> ResidentSet::eviction_candidate(Use below) const {
  std::optional<formats::TileKey> best;
  const Resident* best_tile = nullptr;
  const auto rank = [](const formats::TileKey& key, const Resident& r) {
    return std::tuple(static_cast<int>(r.use), r.last_used_s, -key.level, key);
  };
  for (const auto& [key, resident] : tiles_) {
    if (resident.use >= below || !is_leaf(key)) continue;
    if (!best_tile || rank(key, resident) < rank(*best, *best_tile)) {
      best = key;
      best_tile = &resident;
    }
  }
  return best;
}

std::optional<formats::TileKey> ResidentSet::expired_candidate(std::uint64_t frame, double time_s) const {
  std::optional<formats::TileKey> best;
  const Resident* best_tile = nullptr;
  for (const auto& [key, resident] : tiles_) {
    if (resident.use != Use::kUnused || resident.last_used_frame >= frame || resident.last_used_s >= time_s ||
        !is_leaf(key))
      continue;
    if (!best_tile || std::tuple(resident.last_used_s, -key.level, key) <
                          std::tuple(best_tile->last_used_s, -best->level, *best)) {
      best = key;
      best_tile = &resident;
    }
  }
  return best;
}

std::uint64_t ResidentSet::bytes_used_below(Use below) const {
  std::uint64_t bytes = 0;
  for (const auto& [key, resident] : tiles_)
    if (resident.use < below) bytes += resident.loaded.memory.total();
  return bytes;
}

void ResidentSet::clear_uses() {
  for (auto& [key, resident] : tiles_) resident.use = Use::kUnused;
}

}  // namespace fvss::paging
