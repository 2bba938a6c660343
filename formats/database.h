// A database directory opened for reading: its manifest, and its files by key or by reference
// path. Immutable after open, so one Database serves any number of reader threads. Every path
// a file refers to passes check_reference_path (relative, no "..", staying inside the
// directory); symbolic links the user made inside the directory are followed.
//
// Errors name the file: "tiles/3/1/2.fvt: section VERT checksum mismatch",
// "not a database: /data/x has no manifest.json".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_codec.h"

namespace fvss::formats {

inline constexpr std::uintmax_t kMaxManifestBytes = 16u << 20;
inline constexpr std::uintmax_t kMaxDatabaseFileBytes = 256u << 20;

class Database {
 public:
  // Reads and checks manifest.json. A directory without one is "not a database".
  static Result<Database> open(const std::filesystem::path& directory);

  const Manifest& manifest() const { return manifest_; }
  const std::filesystem::path& directory() const { return directory_; }

  // Reads and decodes tiles/L/X/Y.fvt, and checks it is that tile of this database (key and
  // posts per side as the manifest says). `file_bytes`, when given, receives the file's size.
  Result<Tile> read_tile(const TileKey& key, std::uint64_t* file_bytes = nullptr) const;
  // Reads and decodes the tile a reference path names (a child path, the root tile).
  Result<Tile> read_tile(std::string_view reference) const;
  // The header only: reads the file's directory, not its sections.
  Result<TileDirectory> peek_tile(std::string_view reference) const;
  // The bytes of any file a reference path names (models, textures), at most
  // kMaxDatabaseFileBytes.
  Result<std::vector<std::uint8_t>> read_file(std::string_view reference) const;
  // Where a reference path points, or the error of check_reference_path.
  Result<std::filesystem::path> resolve(std::string_view reference) const;

 private:
  Database(std::filesystem::path directory, Manifest manifest)
      : directory_(std::move(directory)), manifest_(std::move(manifest)) {}

  Result<Tile> checked_tile(std::string_view reference, const TileKey* expected, std::uint64_t* file_bytes) const;

  std::filesystem::path directory_;
  Manifest manifest_;
};

}  // namespace fvss::formats
