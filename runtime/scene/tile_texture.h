// A tile's TEXR section as OpenSceneGraph draws it: the BC1 image with its whole mip chain
// handed to GL as it is stored (GL_COMPRESSED_RGB_S3TC_DXT1_EXT: no decoding, 4 bits a texel
// in video memory), and texture coordinates for the tile's vertices from the section's texel
// placement (formats/texture_section.h). Pure construction without GL: safe on worker threads.
#pragma once

#include <osg/Array>
#include <osg/Texture2D>
#include <osg/ref_ptr>

#include "formats/texture_section.h"
#include "formats/tile.h"

namespace fvss::scene {

osg::ref_ptr<osg::Texture2D> make_tile_texture(const formats::TileTexture& texture);

// One coordinate per tile vertex (surface and skirt), in the mesh's vertex order.
osg::ref_ptr<osg::Vec2Array> tile_texture_coordinates(const formats::Tile& tile, const formats::TileTexture& texture);

// Bytes the texture occupies in video memory (all levels), for the pager's budget.
std::size_t tile_texture_bytes(const formats::TileTexture& texture);

}  // namespace fvss::scene
