// One tile as OpenSceneGraph draws it: float vertices relative to the tile's south-west corner
// under a double-precision transform, so a tile far from the frame's origin is placed to the
// millimetre and does not jitter (the modelview is composed in double, only the small local
// offsets are float). Normals from the tile, a hypsometric colour per vertex, skirts included.
// Pure construction without GL: safe on worker threads.
#pragma once

#include <osg/MatrixTransform>
#include <osg/StateSet>
#include <osg/ref_ptr>

#include "formats/tile.h"

namespace fvss::terrain {

// The layout runtime/paging/tile_memory.h charges for: Vec3 position, Vec3 normal, RGBA8 colour,
// 16-bit indices when the vertex count allows. VBOs, no display lists.
osg::ref_ptr<osg::MatrixTransform> build_tile_node(const formats::Tile& tile);

// The state every tile shares, set once on the terrain's root: lighting on, the vertex colour
// driving ambient and diffuse, no back-face culling (skirts are seen from both sides).
osg::ref_ptr<osg::StateSet> make_terrain_state();

}  // namespace fvss::terrain
