#include "runtime/scene/tile_texture.h"

#include <osg/Image>

#include <GL/gl.h>

#include "formats/bc1.h"

#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#endif

namespace fvss::scene {

osg::ref_ptr<osg::Texture2D> make_tile_texture(const formats::TileTexture& texture) {
  // One buffer holding every level back to back, with OSG's offsets of levels 1.. in it.
  std::size_t total = tile_texture_bytes(texture);
  auto* data = new unsigned char[total];
  osg::Image::MipmapDataType offsets;
  std::size_t at = 0;
  for (std::size_t k = 0; k < texture.levels.size(); ++k) {
    if (k > 0) offsets.push_back(static_cast<unsigned int>(at));
    std::copy(texture.levels[k].begin(), texture.levels[k].end(), data + at);
    at += texture.levels[k].size();
  }
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->setImage(static_cast<int>(texture.width), static_cast<int>(texture.height), 1,
                  GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_UNSIGNED_BYTE, data,
                  osg::Image::USE_NEW_DELETE);
  image->setMipmapLevels(offsets);
  osg::ref_ptr<osg::Texture2D> result = new osg::Texture2D(image);
  result->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  result->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  result->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  result->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  // Trilinear only: anisotropic filtering tripled the terrain's frame time under llvmpipe
  // (measured, make bench-fly), and the haze softens the grazing distance where it would show.
  return result;
}

osg::ref_ptr<osg::Vec2Array> tile_texture_coordinates(const formats::Tile& tile, const formats::TileTexture& texture) {
  osg::ref_ptr<osg::Vec2Array> coordinates = new osg::Vec2Array;
  coordinates->reserve(tile.mesh.vertices.size());
  const double su = texture.texel_size_m * texture.width, sv = texture.texel_size_m * texture.height;
  for (const formats::MeshVertex& v : tile.mesh.vertices) {
    const double x = v.u * tile.sample_spacing_m, y = v.v * tile.sample_spacing_m;
    coordinates->push_back(osg::Vec2(static_cast<float>((x - texture.texel_origin_x_m) / su + 0.5 / texture.width),
                                     static_cast<float>((y - texture.texel_origin_y_m) / sv + 0.5 / texture.height)));
  }
  return coordinates;
}

std::size_t tile_texture_bytes(const formats::TileTexture& texture) {
  std::size_t total = 0;
  for (const auto& level : texture.levels) total += level.size();
  return total;
}

}  // namespace fvss::scene
