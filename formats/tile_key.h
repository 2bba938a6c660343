// Quadtree tile addressing of a database: level 0 is the single root tile, level L has
// 2^L x 2^L tiles; x grows east, y grows north. A key names one tile file.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fvss::formats {

inline constexpr int kMaxTileLevel = 24;  // 2^24 tiles a side: far finer than any DEM we take

struct TileKey {
  int level = 0;
  std::uint32_t x = 0;
  std::uint32_t y = 0;

  auto operator<=>(const TileKey&) const = default;

  // Precondition: level > 0.
  TileKey parent() const;
  // Children in the order (x0,y0), (x1,y0), (x0,y1), (x1,y1): south-west, south-east,
  // north-west, north-east. Precondition: level < kMaxTileLevel.
  std::array<TileKey, 4> children() const;
  bool is_valid() const;
};

// Relative path of a tile inside a database directory: "tiles/L/X/Y.fvt".
std::string tile_path(const TileKey& key);
// Inverse of tile_path; nullopt when the text is not a well-formed path of a valid key.
std::optional<TileKey> parse_tile_path(std::string_view path);

}  // namespace fvss::formats
