#include "runtime/paging/selection.h"

#include <algorithm>

namespace fvss::paging {
namespace {

// Below a metre the small-angle projection has no meaning; the camera is inside the tile anyway.
constexpr double kMinDistanceM = 1.0;

class Traversal {
 public:
  Traversal(const QuadtreeLayout& layout, const TileLookup& tiles, const ViewCamera& camera,
            const Frustum& volume, const SelectionOptions& options, Selection& out)
      : layout_(layout), tiles_(tiles), camera_(camera), volume_(volume), options_(options), out_(out),
        pixels_per_slope_(camera.pixels_per_unit_slope()) {}

  void run() {
    const formats::TileKey root{};
    if (tiles_.failed(root)) return;
    const ReadyTile* tile = tiles_.ready(root);
    if (!tile) {
      out_.wanted.push_back({root, 0.0});
      return;
    }
    if (volume_.intersects(bounds(root, *tile))) visit(root, *tile);
  }

 private:
  Aabb bounds(const formats::TileKey& key, const ReadyTile& tile) const {
    const Square s = layout_.square(key);
    return {{s.min_x_m, s.min_y_m, tile.min_height_m}, {s.min_x_m + s.size_m, s.min_y_m + s.size_m, tile.max_height_m}};
  }

  double pixel_error(double error_m, const Aabb& box) const {
    return error_m * pixels_per_slope_ / std::max(box.distance_to(camera_.position_m), kMinDistanceM);
  }

  void visit(const formats::TileKey& key, const ReadyTile& tile) {
    out_.in_use.push_back(key);
    const Aabb box = bounds(key, tile);
    const double error_px = pixel_error(tile.error_m, box);
    const bool texels_fine =
        options_.max_texel_pixels <= 0 || pixel_error(tile.texel_m, box) <= options_.max_texel_pixels;
    if ((error_px <= options_.max_pixel_error && texels_fine) || tile.children.empty()) {
      out_.drawn.push_back(key);
      return;
    }
    // The children in view; each must be ready before this tile gives way to them.
    struct Child {
      formats::TileKey key;
      const ReadyTile* tile;
    };
    Child in_view[4];
    int count = 0;
    bool all_ready = true;
    for (const formats::TileKey& child : tile.children) {
      const ReadyTile* ready = tiles_.ready(child);
      const Aabb box = ready ? bounds(child, *ready)
                             : layout_.unread_child_bounds(child, tile.min_height_m, tile.max_height_m, tile.error_m);
      if (!volume_.intersects(box)) continue;
      // A child that can never load keeps this tile on screen: its siblings are not worth reading.
      if (tiles_.failed(child)) {
        out_.drawn.push_back(key);
        return;
      }
      all_ready = all_ready && ready;
      in_view[count++] = {child, ready};
    }
    if (!all_ready) {
      for (int i = 0; i < count; ++i) {
        if (in_view[i].tile)
          out_.in_use.push_back(in_view[i].key);
        else
          out_.wanted.push_back({in_view[i].key, error_px});
      }
      out_.drawn.push_back(key);
      return;
    }
    for (int i = 0; i < count; ++i) visit(in_view[i].key, *in_view[i].tile);
  }

  const QuadtreeLayout& layout_;
  const TileLookup& tiles_;
  const ViewCamera& camera_;
  const Frustum& volume_;
  const SelectionOptions& options_;
  Selection& out_;
  const double pixels_per_slope_;
};

}  // namespace

Selection select_tiles(const QuadtreeLayout& layout, const TileLookup& tiles, const ViewCamera& camera,
                       const Frustum& volume, const SelectionOptions& options) {
  Selection selection;
  Traversal(layout, tiles, camera, volume, options, selection).run();
  return selection;
}

}  // namespace fvss::paging
