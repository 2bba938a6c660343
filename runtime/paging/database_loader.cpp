#include "runtime/paging/database_loader.h"


namespace fvss::paging {

Result<LoadedTile> DatabaseTileLoader::load(const formats::TileKey& key) {
  LoadedTile loaded;
  auto tile = database_->read_tile(key, &loaded.bytes_read);
  if (!tile) return tile.take_error();
  loaded.tile = std::make_shared<const formats::Tile>(std::move(*tile));
  return loaded;
}

Result<PagedDatabase> open_paged_database(const std::filesystem::path& directory, const std::vector<InjectedFault>& faults) {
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
  std::shared_ptr<TileLoader> loader = std::make_shared<DatabaseTileLoader>(shared);
  if (!faults.empty()) loader = std::make_shared<FaultInjectingLoader>(std::move(loader), faults, directory);
  return PagedDatabase{shared->manifest(), std::move(*layout), std::move(loader), shared};
}

}  // namespace fvss::paging
