#include "formats/tile_key.h"

#include <cassert>
#include <charconv>

namespace fvss::formats {

TileKey TileKey::parent() const {
  assert(level > 0);
  return {level - 1, x >> 1, y >> 1};
}

std::array<TileKey, 4> TileKey::children() const {
  assert(level < kMaxTileLevel);
  const int l = level + 1;
  const std::uint32_t cx = x << 1, cy = y << 1;
  return {TileKey{l, cx, cy}, TileKey{l, cx + 1, cy}, TileKey{l, cx, cy + 1}, TileKey{l, cx + 1, cy + 1}};
}

bool TileKey::is_valid() const {
  if (level < 0 || level > kMaxTileLevel) return false;
  const std::uint64_t side = std::uint64_t{1} << level;
  return x < side && y < side;
}

std::string tile_path(const TileKey& key) {
  return "tiles/" + std::to_string(key.level) + "/" + std::to_string(key.x) + "/" +
         std::to_string(key.y) + ".fvt";
}

namespace {

// Parses one decimal field ending at `stop`; advances `text` past the separator.
bool take_number(std::string_view& text, char stop, std::uint64_t& out) {
  const auto end = text.find(stop);
  if (end == std::string_view::npos || end == 0 || end > 10) return false;
  const auto field = text.substr(0, end);
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
  if (ec != std::errc{} || ptr != field.data() + field.size()) return false;
  if (field.size() > 1 && field[0] == '0') return false;  // one spelling per key
  text.remove_prefix(end + 1);
  return true;
}

}  // namespace

std::optional<TileKey> parse_tile_path(std::string_view path) {
  constexpr std::string_view prefix = "tiles/", suffix = ".fvt";
  if (!path.starts_with(prefix) || !path.ends_with(suffix)) return std::nullopt;
  path.remove_prefix(prefix.size());
  path.remove_suffix(suffix.size());
  std::string text(path);
  text += '.';
  std::string_view rest = text;
  std::uint64_t level = 0, x = 0, y = 0;
  if (!take_number(rest, '/', level) || !take_number(rest, '/', x) || !take_number(rest, '.', y) ||
      !rest.empty())
    return std::nullopt;
  if (level > kMaxTileLevel) return std::nullopt;
  const TileKey key{static_cast<int>(level), static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)};
  if (x > UINT32_MAX || y > UINT32_MAX || !key.is_valid()) return std::nullopt;
  return key;
}

}  // namespace fvss::formats
