#include "runtime/paging/database_loader.h"

#include "formats/tile_codec.h"

namespace fvss::paging {

Result<LoadedTile> DatabaseTileLoader::load(const formats::TileKey& key) {
  const std::string path = formats::tile_path(key);
  auto bytes = database_->read_file(path);
  if (!bytes) return bytes.take_error();
  auto tile = formats::decode_tile(*bytes);
  if (!tile) return Error{path + ": " + tile.error()};
  const std::uint16_t posts = database_->manifest().posts_per_side;
  if (tile->posts_per_side != posts)
    return Error{path + ": " + std::to_string(tile->posts_per_side) + " posts per side, the manifest says " +
                 std::to_string(posts)};
  LoadedTile loaded;
  loaded.bytes_read = bytes->size();
  loaded.tile = std::make_shared<const formats::Tile>(std::move(*tile));
  return loaded;
}

Result<PagedDatabase> open_paged_database(const std::filesystem::path& directory) {
  auto database = formats::Database::open(directory);
  if (!database) return database.take_error();
  const formats::Manifest& manifest = database->manifest();
  const auto root = formats::parse_tile_path(manifest.root_tile);
  if (!root || *root != formats::TileKey{})
    return Error{directory.string() + ": the manifest's root tile '" + manifest.root_tile + "' is not " +
                 formats::tile_path({})};
  auto layout = QuadtreeLayout::from_manifest(manifest);
  if (!layout) return Error{(directory / "manifest.json").string() + ": " + layout.error()};
  auto shared = std::make_shared<const formats::Database>(std::move(*database));
  return PagedDatabase{shared->manifest(), std::move(*layout), std::make_shared<DatabaseTileLoader>(shared)};
}

}  // namespace fvss::paging
