// What a tile shows beyond its mesh: its texture (TEXR) on its surface and its culture (CULT)
// under its transform. Called on the worker that builds the tile's node, after the terrain's
// own build_tile_node. A section that does not decode leaves the tile as it was (untextured,
// without culture) and says why, one line per section; the tile itself stays on screen.
#pragma once

#include <osg/MatrixTransform>

#include <string>
#include <vector>

#include "formats/tile.h"
#include "runtime/scene/culture_node.h"
#include "runtime/scene/model_library.h"

namespace fvss::scene {

struct TileVisualsReport {
  bool textured = false;
  std::size_t texture_bytes = 0;  // video memory of the texture, all levels
  CultureStats culture;
  std::vector<std::string> errors;
};

// `tile_node` is the tile's transform whose first child is a Geode holding the tile's geometry
// (runtime/terrain/tile_geometry.h). `models` may be null: culture is then left out.
TileVisualsReport attach_tile_visuals(osg::MatrixTransform& tile_node, const formats::Tile& tile, ModelLibrary* models);

}  // namespace fvss::scene
