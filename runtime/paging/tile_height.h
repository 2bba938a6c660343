// The height of one tile's surface mesh at a point of the database frame.
#pragma once

#include <optional>

#include "formats/tile.h"

namespace fvss::paging {

// Interpolated on the surface triangle holding (x, y); nullopt outside the tile's surface.
std::optional<double> tile_height_at(const formats::Tile& tile, double x_m, double y_m);

}  // namespace fvss::paging
