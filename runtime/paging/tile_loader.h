// How a tile becomes loaded: read + decode, checked, then whatever the renderer builds from it, on
// a worker thread. The pager's core knows nothing of OpenSceneGraph: the renderer's part travels as an
// opaque TilePayload that says when it is ready to draw (its GL objects compiled).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "formats/height_query.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_key.h"
#include "runtime/paging/tile_memory.h"

namespace fvss::paging {

class TilePayload {
 public:
  virtual ~TilePayload() = default;
  // Polled on the pager's thread; a tile is drawn only once its payload is ready.
  virtual bool ready() const = 0;
};

struct LoadedTile {
  // The decoded tile, from the loader. The pager keeps only its header once it has built the
  // ground field, the memory charge and the payload: the mesh lives on in the renderer's arrays.
  std::shared_ptr<const formats::Tile> tile;
  std::shared_ptr<const formats::TileHeader> header;  // set by the pager
  std::shared_ptr<TilePayload> payload;  // null: ready as soon as loaded (headless)
  std::shared_ptr<const formats::TileHeightField> ground;  // built by the pager, on the worker
  TileMemory memory;             // set by the pager (tile_memory.h)
  std::uint64_t bytes_read = 0;  // of the tile file; the deterministic load model charges for them
};

// What the renderer makes of a tile, on the worker, after the pager has checked it: the tile
// never reaches a scene node before it is known to be the tile of its key, placed as the
// layout says.
using PayloadBuilder = std::function<std::shared_ptr<TilePayload>(const formats::Tile&)>;

class TileLoader {
 public:
  virtual ~TileLoader() = default;
  // Called concurrently from worker threads. An error is one line naming what is wrong
  // ("tiles/3/1/2.fvt: no such file", "... section VERT checksum mismatch").
  virtual Result<LoadedTile> load(const formats::TileKey& key) = 0;
};

}  // namespace fvss::paging
