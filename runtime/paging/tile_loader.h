// How a tile becomes loaded: read + decode (+ whatever the renderer builds from it), on a worker
// thread. The pager's core knows nothing of OpenSceneGraph: the renderer's part travels as an
// opaque TilePayload that says when it is ready to draw (its GL objects compiled).
#pragma once

#include <cstdint>
#include <memory>

#include "formats/result.h"
#include "formats/height_query.h"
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
  // The decoded tile. Once the pager has it, only its header and child references remain: the
  // mesh lives on in the renderer's arrays (payload) and the ground field.
  std::shared_ptr<const formats::Tile> tile;
  std::shared_ptr<TilePayload> payload;  // null: ready as soon as loaded (headless)
  std::shared_ptr<const formats::TileHeightField> ground;  // built by the pager, on the worker
  TileMemory memory;             // set by the pager (tile_memory.h)
  std::uint64_t bytes_read = 0;  // of the tile file; the deterministic load model charges for them
};

class TileLoader {
 public:
  virtual ~TileLoader() = default;
  // Called concurrently from worker threads. An error is one line naming what is wrong
  // ("tiles/3/1/2.fvt: no such file", "... section VERT checksum mismatch").
  virtual Result<LoadedTile> load(const formats::TileKey& key) = 0;
};

}  // namespace fvss::paging
