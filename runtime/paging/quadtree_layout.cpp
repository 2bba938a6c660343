#include "runtime/paging/quadtree_layout.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fvss::paging {
namespace {

std::string key_text(const formats::TileKey& key) {
  return std::to_string(key.level) + "/" + std::to_string(key.x) + "/" + std::to_string(key.y);
}

}  // namespace

Result<QuadtreeLayout> QuadtreeLayout::from_manifest(const formats::Manifest& manifest) {
  if (manifest.levels.empty()) return Error{"the manifest lists no levels"};
  if (manifest.levels.size() > formats::kMaxTileLevel + 1)
    return Error{"the manifest lists " + std::to_string(manifest.levels.size()) + " levels (at most " +
                 std::to_string(formats::kMaxTileLevel + 1) + ")"};
  if (!std::isfinite(manifest.root_size_m) || manifest.root_size_m <= 0)
    return Error{"the manifest's root_size_m is not a positive number"};
  if (!std::isfinite(manifest.root_origin_x_m) || !std::isfinite(manifest.root_origin_y_m))
    return Error{"the manifest's root origin is not finite"};
  if (!std::isfinite(manifest.min_height_m) || !std::isfinite(manifest.max_height_m) ||
      manifest.min_height_m > manifest.max_height_m)
    return Error{"the manifest's height range is not a valid interval"};
  QuadtreeLayout layout;
  layout.root_x_m_ = manifest.root_origin_x_m;
  layout.root_y_m_ = manifest.root_origin_y_m;
  layout.root_size_m_ = manifest.root_size_m;
  layout.min_height_m_ = manifest.min_height_m;
  layout.max_height_m_ = manifest.max_height_m;
  for (const formats::LevelInfo& info : manifest.levels) {
    // The measured maximum when the build recorded one; the level's budget bounds it anyway.
    const double error = std::max(info.max_measured_error_m, info.error_budget_m);
    if (!std::isfinite(error) || error < 0) return Error{"level " + std::to_string(info.level) + " has no valid error"};
    layout.level_error_m_.push_back(error);
  }
  return layout;
}

Square QuadtreeLayout::square(const formats::TileKey& key) const {
  const double size = root_size_m_ / static_cast<double>(std::uint64_t{1} << key.level);
  return {root_x_m_ + key.x * size, root_y_m_ + key.y * size, size};
}

Aabb QuadtreeLayout::unread_child_bounds(const formats::TileKey& child, float parent_min_m,
                                         float parent_max_m, float parent_error_m) const {
  const Square s = square(child);
  const double margin = parent_error_m + level_error_m(std::min(child.level, finest_level()));
  return {{s.min_x_m, s.min_y_m, parent_min_m - margin}, {s.min_x_m + s.size_m, s.min_y_m + s.size_m, parent_max_m + margin}};
}

std::optional<formats::TileKey> QuadtreeLayout::key_at(double x_m, double y_m, int level) const {
  const double side = static_cast<double>(std::uint64_t{1} << level);
  const double fx = (x_m - root_x_m_) / root_size_m_ * side, fy = (y_m - root_y_m_) / root_size_m_ * side;
  if (!(fx >= 0 && fy >= 0 && fx <= side && fy <= side)) return std::nullopt;
  // The east and north edges belong to the last tile.
  const auto clamp = [side](double f) { return static_cast<std::uint32_t>(std::min(f, side - 1)); };
  return formats::TileKey{level, clamp(fx), clamp(fy)};
}

Status QuadtreeLayout::check_tile(const formats::TileKey& requested, const formats::TileHeader& tile) const {
  if (tile.key != requested) return Error{"holds tile " + key_text(tile.key) + ", not " + key_text(requested)};
  if (requested.level > finest_level())
    return Error{"is at level " + std::to_string(requested.level) + " but the database has " +
                 std::to_string(level_count()) + " levels"};
  const Square s = square(requested);
  // A millionth of the tile's side: far below a post, far above double rounding of the layout.
  const double tolerance = s.size_m * 1e-6;
  if (std::abs(tile.origin_x_m - s.min_x_m) > tolerance || std::abs(tile.origin_y_m - s.min_y_m) > tolerance ||
      std::abs(tile.size_m() - s.size_m) > tolerance)
    return Error{"is placed at (" + std::to_string(tile.origin_x_m) + ", " + std::to_string(tile.origin_y_m) +
                 ") size " + std::to_string(tile.size_m()) + " m, not on its square at (" +
                 std::to_string(s.min_x_m) + ", " + std::to_string(s.min_y_m) + ") size " +
                 std::to_string(s.size_m) + " m"};
  if (!std::isfinite(tile.measured_error_m) || tile.measured_error_m < 0 || !std::isfinite(tile.min_height_m) ||
      !std::isfinite(tile.max_height_m) || tile.min_height_m > tile.max_height_m)
    return Error{"has no valid error or height range"};
  const auto children = child_keys(tile);
  if (!children) return children.take_error();
  if (!children->empty() && requested.level == finest_level())
    return Error{"refers to children below the finest level"};
  return Ok{};
}

Result<std::vector<formats::TileKey>> child_keys(const formats::TileHeader& tile) {
  std::vector<formats::TileKey> keys;
  if (tile.child_paths.size() > 4) return Error{"refers to " + std::to_string(tile.child_paths.size()) + " children"};
  const auto own = tile.key.level < formats::kMaxTileLevel ? tile.key.children() : std::array<formats::TileKey, 4>{};
  for (const std::string& path : tile.child_paths) {
    const auto key = formats::parse_tile_path(path);
    if (!key || tile.key.level >= formats::kMaxTileLevel || std::find(own.begin(), own.end(), *key) == own.end())
      return Error{"refers to '" + path + "', which is not one of its children"};
    if (std::find(keys.begin(), keys.end(), *key) != keys.end()) return Error{"refers to '" + path + "' twice"};
    keys.push_back(*key);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace fvss::paging
