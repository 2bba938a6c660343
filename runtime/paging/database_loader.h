// Paging a database directory: its manifest gives the layout, its tile files are read, decoded
// and checked by formats::Database::read_tile on the pager's workers (the Database is immutable,
// so any number of them share it). A tile that is absent, truncated, corrupt or not the tile its
// path names is an error naming the file; the pager reports it once and keeps the parent on
// screen.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "formats/database.h"
#include "formats/result.h"
#include "runtime/paging/fault_injection.h"
#include "runtime/paging/quadtree_layout.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::paging {

class DatabaseTileLoader final : public TileLoader {
 public:
  explicit DatabaseTileLoader(std::shared_ptr<const formats::Database> database) : database_(std::move(database)) {}
  Result<LoadedTile> load(const formats::TileKey& key) override;

 private:
  std::shared_ptr<const formats::Database> database_;
};

// What a pager needs of a database: the manifest (frame, levels), its layout, a loader; and the
// database itself, for the other files its tiles refer to (culture models; null for test
// databases that live in memory).
struct PagedDatabase {
  formats::Manifest manifest;
  QuadtreeLayout layout;
  std::shared_ptr<TileLoader> loader;
  std::shared_ptr<const formats::Database> database;
};

// Fails with one line when the directory is not a database, its manifest is bad, or its root
// tile is not tiles/0/0/0.fvt (the quadtree the layout assumes). With `faults`, the loader reads
// through a FaultInjectingLoader (fault_injection.h).
Result<PagedDatabase> open_paged_database(const std::filesystem::path& directory,
                                          const std::vector<InjectedFault>& faults = {});

}  // namespace fvss::paging
