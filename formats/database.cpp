#include "formats/database.h"

#include <algorithm>
#include <string>
#include <system_error>

#include "formats/file_read.h"
#include "formats/manifest_io.h"
#include "formats/path_safety.h"

namespace fvss::formats {

namespace {

std::string key_text(const TileKey& key) {
  return std::to_string(key.level) + "/" + std::to_string(key.x) + "/" + std::to_string(key.y);
}

}  // namespace

Result<Database> Database::open(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::exists(directory, ec)) return Error{"not a database: " + directory.string() + " does not exist"};
  if (!std::filesystem::is_directory(directory, ec))
    return Error{"not a database: " + directory.string() + " is not a directory"};
  const auto manifest_path = directory / "manifest.json";
  if (!std::filesystem::exists(manifest_path, ec))
    return Error{"not a database: " + directory.string() + " has no manifest.json"};
  auto text = read_text_file(manifest_path, kMaxManifestBytes);
  if (!text) return text.take_error();
  auto manifest = parse_manifest_json(*text);
  if (!manifest) return Error{manifest_path.string() + ": " + manifest.error()};
  return Database(directory, std::move(*manifest));
}

Result<std::filesystem::path> Database::resolve(std::string_view reference) const {
  if (Status status = check_reference_path(reference); !status) return status.take_error();
  return directory_ / std::filesystem::path(reference);
}

Result<std::vector<std::uint8_t>> Database::read_file(std::string_view reference) const {
  auto path = resolve(reference);
  if (!path) return path.take_error();
  return formats::read_file(*path, kMaxDatabaseFileBytes, std::string(reference));
}

Result<Tile> Database::checked_tile(std::string_view reference, const TileKey* expected,
                                   std::uint64_t* file_bytes) const {
  auto bytes = read_file(reference);
  if (!bytes) return bytes.take_error();
  if (file_bytes) *file_bytes = bytes->size();
  auto tile = decode_tile(*bytes);
  const std::string name(reference);
  if (!tile) return Error{name + ": " + tile.error()};
  if (expected && tile->key != *expected)
    return Error{name + ": holds tile " + key_text(tile->key) + ", not " + key_text(*expected)};
  if (tile->posts_per_side != manifest_.posts_per_side)
    return Error{name + ": " + std::to_string(tile->posts_per_side) + " posts per side, the manifest says " +
                 std::to_string(manifest_.posts_per_side)};
  return tile;
}

Result<Tile> Database::read_tile(const TileKey& key, std::uint64_t* file_bytes) const {
  if (!key.is_valid()) return Error{"tile key " + key_text(key) + " is outside the quadtree"};
  return checked_tile(tile_path(key), &key, file_bytes);
}

Result<Tile> Database::read_tile(std::string_view reference) const {
  const auto key = parse_tile_path(reference);
  return checked_tile(reference, key ? &*key : nullptr, nullptr);
}

Result<TileDirectory> Database::peek_tile(std::string_view reference) const {
  auto path = resolve(reference);
  if (!path) return path.take_error();
  const std::string name(reference);
  auto start = read_file_prefix(*path, kTileFixedHeaderBytes, name);
  if (!start) return start.take_error();
  // The directory's size is at byte 12; read that much, then parse.
  std::uint32_t directory_size = kTileFixedHeaderBytes;
  if (start->size() >= 16)
    directory_size = (*start)[12] | (*start)[13] << 8 | (*start)[14] << 16 | std::uint32_t{(*start)[15]} << 24;
  const std::uintmax_t limit = std::clamp<std::uintmax_t>(directory_size, kTileFixedHeaderBytes, kMaxDatabaseFileBytes);
  auto directory = read_file_prefix(*path, limit, name);
  if (!directory) return directory.take_error();
  auto header = peek_tile_directory(*directory);
  if (!header) return Error{name + ": " + header.error()};
  return header;
}

}  // namespace fvss::formats
