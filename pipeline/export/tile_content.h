// A tile as 3D Tiles content: one binary glTF whose positions are metres in the tile's own
// east-north-up tangent frame (at its centre; the tileset's transform places that frame on the
// globe), each vertex placed exactly through PROJ rather than by one plane for the whole
// database. Its terrain mesh (skirts included) with its texture, and its culture: one
// instanced mesh per model (EXT_mesh_gpu_instancing), headings turned from the frame's grid
// north to true north at the tile.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "formats/model.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/ingest/globe_placement.h"

namespace fvss::pipeline::exporting {

struct TileContent {
  std::vector<std::uint8_t> glb;
  Vec3d min_enu{}, max_enu{};  // bounds of everything drawn, in the tangent frame
  std::size_t instances = 0;
};

// The tangent frame at the tile's centre, halfway up its height range.
Result<TangentFrame> tile_tangent_frame(const formats::Tile& tile, const GlobePlacement& globe);

// `model_of` gives a culture model by its database path (models/house.fvm), or an error.
using ModelLookup = std::function<Result<const formats::Model*>(const std::string& path)>;

Result<TileContent> tile_content(const formats::Tile& tile, const TangentFrame& frame, const GlobePlacement& globe,
                                 const ModelLookup& model_of);

}  // namespace fvss::pipeline::exporting
