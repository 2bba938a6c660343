// Where each tile of a database lies, known from its manifest before any tile is read: the
// quadtree's squares, the error a level's tiles may have, the database's height range. It is
// also the check that a tile file is the one its path promises (key and placement), so a
// misplaced or hostile tile is rejected like a corrupt one.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_key.h"
#include "runtime/paging/geometry.h"

namespace fvss::paging {

struct Square {
  double min_x_m = 0, min_y_m = 0, size_m = 0;
};

class QuadtreeLayout {
 public:
  // Fails on a manifest no database can have (no levels, a non-positive or non-finite root
  // size, an empty height range upside down, too many levels).
  static Result<QuadtreeLayout> from_manifest(const formats::Manifest& manifest);

  int level_count() const { return static_cast<int>(level_error_m_.size()); }
  int finest_level() const { return level_count() - 1; }
  Square square(const formats::TileKey& key) const;
  // An upper estimate of the error of any tile of the level, used before the tile is read.
  double level_error_m(int level) const { return level_error_m_[level]; }
  double min_height_m() const { return min_height_m_; }
  double max_height_m() const { return max_height_m_; }
  // The box a tile not yet read must lie in: its square, and its parent's height range widened
  // by both tiles' errors (the true surface is within the parent's error of the parent's mesh,
  // the child's mesh within its own error of the true surface).
  Aabb unread_child_bounds(const formats::TileKey& child, float parent_min_m, float parent_max_m,
                           float parent_error_m) const;
  // The tile of `level` whose square holds (x, y), or nullopt outside the root square.
  std::optional<formats::TileKey> key_at(double x_m, double y_m, int level) const;

  // Ok when `tile` is the tile `requested` names: same key, placed on its square, at a level
  // the database has, with child references that are its own children.
  Status check_tile(const formats::TileKey& requested, const formats::TileHeader& tile) const;

 private:
  double root_x_m_ = 0, root_y_m_ = 0, root_size_m_ = 0;
  double min_height_m_ = 0, max_height_m_ = 0;
  std::vector<double> level_error_m_;
};

// The child keys a tile refers to, or an error naming the first reference that is not one of
// its children's paths.
Result<std::vector<formats::TileKey>> child_keys(const formats::TileHeader& tile);

}  // namespace fvss::paging
