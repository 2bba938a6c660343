// Level selection by screen-space error: which tiles to draw for one view, and which tiles the
// view is waiting for. A pure function of the layout, what is ready, and the view.
//
// A tile is refined when its geometric error, seen from the camera at the distance of its
// bounding box, spans more than max_pixel_error pixels, or (when max_texel_pixels is set) when
// one of its texels does more than max_texel_pixels: a flat plain needs little geometry but its
// texture blurs when a coarse level is drawn near the eye. It is drawn in place of its children
// until every child inside the view is ready, so the drawn set is always a cut through the
// quadtree that covers everything in view: never a hole, only a coarser tile for a while.
// Traversal descends only through ready tiles (their child references say which children exist).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "formats/tile_key.h"
#include "runtime/paging/geometry.h"
#include "runtime/paging/quadtree_layout.h"
#include "runtime/paging/view.h"

namespace fvss::paging {

struct SelectionOptions {
  double max_pixel_error = 2.0;  // refine while a tile's error projects to more pixels than this
  double max_texel_pixels = 0;   // and while a texel spans more pixels than this; 0: geometry only
};

// What selection needs of a ready (decoded and drawable) tile.
struct ReadyTile {
  float min_height_m = 0, max_height_m = 0;  // of its surface
  float error_m = 0;                         // its measured geometric error
  std::span<const formats::TileKey> children;
  // Its texel size: the level's post spacing, as the pipeline bakes one texel per post
  // (pipeline/texture/terrain_texture.h).
  float texel_m = 0;
};

class TileLookup {
 public:
  virtual const ReadyTile* ready(const formats::TileKey& key) const = 0;  // nullptr when not ready
  virtual bool failed(const formats::TileKey& key) const = 0;  // missing or corrupt: never ready

 protected:
  ~TileLookup() = default;
};

struct WantedTile {
  formats::TileKey key;
  double pixel_error = 0;  // of the tile it would replace: how much the view needs it
};

struct Selection {
  std::vector<formats::TileKey> drawn;     // a cut through the quadtree, in traversal order
  std::vector<WantedTile> wanted;          // in view, needed at the required error, not ready
  // Ready tiles in view that the view uses: those it went through or drew, and ready children
  // held for a refinement that waits on their siblings. The pager keeps them resident.
  std::vector<formats::TileKey> in_use;
};

// `camera` gives the distances and the pixel scale; `volume` the culling (the camera's own
// frustum, or a box around it for background prefetch).
Selection select_tiles(const QuadtreeLayout& layout, const TileLookup& tiles, const ViewCamera& camera,
                       const Frustum& volume, const SelectionOptions& options);

}  // namespace fvss::paging
