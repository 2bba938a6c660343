#include "runtime/paging/height_query.h"

#include <mutex>


namespace fvss::paging {

TerrainHeightQuery::TerrainHeightQuery(QuadtreeLayout layout)
    : layout_(std::move(layout)), tiles_per_level_(static_cast<std::size_t>(layout_.level_count()), 0) {}

std::optional<TerrainHeight> TerrainHeightQuery::height_at(double x_m, double y_m) const {
  for (int level = layout_.finest_level(); level >= 0; --level) {
    std::shared_ptr<const formats::TileHeightField> field;
    {
      std::shared_lock lock(mutex_);
      if (tiles_per_level_[static_cast<std::size_t>(level)] == 0) continue;
      const auto key = layout_.key_at(x_m, y_m, level);
      if (!key) return std::nullopt;
      const auto it = tiles_.find(*key);
      if (it == tiles_.end()) continue;
      field = it->second;
    }
    if (const auto sample = field->sample(x_m, y_m)) return TerrainHeight{*sample, level};
  }
  return std::nullopt;
}

void TerrainHeightQuery::insert(const formats::TileKey& key, std::shared_ptr<const formats::TileHeightField> ground) {
  std::unique_lock lock(mutex_);
  if (tiles_.insert_or_assign(key, std::move(ground)).second) ++tiles_per_level_[static_cast<std::size_t>(key.level)];
}

void TerrainHeightQuery::erase(const formats::TileKey& key) {
  std::unique_lock lock(mutex_);
  if (tiles_.erase(key)) --tiles_per_level_[static_cast<std::size_t>(key.level)];
}

}  // namespace fvss::paging
