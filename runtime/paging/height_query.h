// Terrain height under a point from the finest resident tile that covers it: what the flight
// model's gear stands on. Thread-safe: the pager inserts and removes tiles on its thread while
// the flight model queries from its own; a query holds its tile alive while it samples it.
#pragma once

#include <memory>
#include <optional>
#include <shared_mutex>
#include <unordered_map>
#include <vector>

#include "formats/height_query.h"
#include "formats/tile_key.h"
#include "runtime/paging/quadtree_layout.h"
#include "runtime/paging/tile_key_hash.h"

namespace fvss::paging {

struct TerrainHeight {
  formats::GroundSample ground;  // height above mean sea level and normal, on the tile's mesh
  int level = 0;                 // of the tile that answered: finer is closer to the source
};

class TerrainHeightQuery {
 public:
  explicit TerrainHeightQuery(QuadtreeLayout layout);

  // nullopt where no resident tile covers (x, y) (outside the data, or before the root loads).
  std::optional<TerrainHeight> height_at(double x_m, double y_m) const;

  // The pager's side.
  void insert(const formats::TileKey& key, std::shared_ptr<const formats::TileHeightField> ground);
  void erase(const formats::TileKey& key);

 private:
  QuadtreeLayout layout_;
  mutable std::shared_mutex mutex_;
  std::unordered_map<formats::TileKey, std::shared_ptr<const formats::TileHeightField>, TileKeyHash> tiles_;
  std::vector<int> tiles_per_level_;
};

}  // namespace fvss::paging
