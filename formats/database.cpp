#include "formats/database.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <system_error>

#include "formats/manifest_io.h"
#include "formats/path_safety.h"

namespace fvss::formats {

namespace {

std::string key_text(const TileKey& key) {
  return std::to_string(key.level) + "/" + std::to_string(key.x) + "/" + std::to_string(key.y);
}

// Reads at most `limit` bytes of a regular file; `name` is how errors call it. `prefix_only`
// stops after `limit` bytes instead of failing on a larger file.
Result<std::vector<std::uint8_t>> read_bytes(const std::filesystem::path& path, const std::string& name,
                                             std::uintmax_t limit, bool prefix_only = false) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return Error{name + ": no such file"};
  if (!std::filesystem::is_regular_file(status)) return Error{name + ": not a regular file"};
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return Error{name + ": cannot read its size (" + ec.message() + ")"};
  if (size > limit && !prefix_only)
    return Error{name + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(limit) +
                 " a database file may have"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{name + ": cannot open it"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::min(size, limit)));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
    return Error{name + ": read " + std::to_string(in.gcount()) + " of " + std::to_string(bytes.size()) + " bytes"};
  return bytes;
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
  auto bytes = read_bytes(manifest_path, (directory / "manifest.json").string(), kMaxManifestBytes);
  if (!bytes) return bytes.take_error();
  auto manifest = parse_manifest_json({reinterpret_cast<const char*>(bytes->data()), bytes->size()});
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
  return read_bytes(*path, std::string(reference), kMaxDatabaseFileBytes);
}

Result<Tile> Database::checked_tile(std::string_view reference, const TileKey* expected) const {
  auto bytes = read_file(reference);
  if (!bytes) return bytes.take_error();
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

Result<Tile> Database::read_tile(const TileKey& key) const {
  if (!key.is_valid()) return Error{"tile key " + key_text(key) + " is outside the quadtree"};
  return checked_tile(tile_path(key), &key);
}

Result<Tile> Database::read_tile(std::string_view reference) const {
  const auto key = parse_tile_path(reference);
  return checked_tile(reference, key ? &*key : nullptr);
}

Result<TileHeader> Database::peek_tile(std::string_view reference) const {
  auto path = resolve(reference);
  if (!path) return path.take_error();
  const std::string name(reference);
  auto start = read_bytes(*path, name, kTileFixedHeaderBytes, true);
  if (!start) return start.take_error();
  // The directory's size is at byte 12; read that much, then parse.
  std::uint32_t directory_size = kTileFixedHeaderBytes;
  if (start->size() >= 16)
    directory_size = (*start)[12] | (*start)[13] << 8 | (*start)[14] << 16 | std::uint32_t{(*start)[15]} << 24;
  const std::uintmax_t limit = std::clamp<std::uintmax_t>(directory_size, kTileFixedHeaderBytes, kMaxDatabaseFileBytes);
  auto directory = read_bytes(*path, name, limit, true);
  if (!directory) return directory.take_error();
  auto header = peek_tile_header(*directory);
  if (!header) return Error{name + ": " + header.error()};
  return header;
}

}  // namespace fvss::formats
