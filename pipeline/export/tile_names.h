// The file names every export gives a tile: L_X_Y (tiles/L_X_Y.osgb, .flt, .glb), one flat
// folder, so a tool's file list sorts by level.
#pragma once

#include <string>

#include "formats/tile_key.h"

namespace fvss::pipeline::exporting {

inline std::string flat_name(const formats::TileKey& key) {
  return std::to_string(key.level) + "_" + std::to_string(key.x) + "_" + std::to_string(key.y);
}

}  // namespace fvss::pipeline::exporting
