#include "runtime/scene/tile_visuals.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/TexEnv>

#include "formats/culture_section.h"
#include "formats/texture_section.h"
#include "formats/tile_key.h"
#include "runtime/scene/tile_texture.h"

namespace fvss::scene {

namespace {

osg::Geometry* tile_geometry(osg::MatrixTransform& tile_node) {
  for (unsigned c = 0; c < tile_node.getNumChildren(); ++c)
    if (osg::Geode* geode = tile_node.getChild(c)->asGeode())
      for (unsigned d = 0; d < geode->getNumDrawables(); ++d)
        if (osg::Geometry* geometry = geode->getDrawable(d)->asGeometry()) return geometry;
  return nullptr;
}

}  // namespace

TileVisualsReport attach_tile_visuals(osg::MatrixTransform& tile_node, const formats::Tile& tile, ModelLibrary* models) {
  TileVisualsReport report;
  const std::string name = formats::tile_path(tile.key);
  if (const formats::TileSection* section = formats::find_section(tile, formats::kSectionTexture)) {
    auto texture = formats::decode_texture_section(section->bytes);
    osg::Geometry* geometry = tile_geometry(tile_node);
    if (!texture) {
      report.errors.push_back(name + ": " + texture.error());
    } else if (geometry) {
      geometry->setTexCoordArray(0, tile_texture_coordinates(tile, *texture), osg::Array::BIND_PER_VERTEX);
      // The texture carries the colour: the vertex tint becomes white so lighting modulates
      // the texture alone.
      osg::ref_ptr<osg::Vec4ubArray> white = new osg::Vec4ubArray(1);
      (*white)[0] = osg::Vec4ub(255, 255, 255, 255);
      white->setNormalize(true);
      geometry->setColorArray(white, osg::Array::BIND_OVERALL);
      osg::StateSet* state = geometry->getOrCreateStateSet();
      state->setTextureAttributeAndModes(0, make_tile_texture(*texture));
      state->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::MODULATE));
      report.textured = true;
      report.texture_bytes = tile_texture_bytes(*texture);
    }
  }
  if (const formats::TileSection* section = formats::find_section(tile, formats::kSectionCulture); section && models) {
    auto culture = formats::decode_culture_section(section->bytes);
    if (!culture) {
      report.errors.push_back(name + ": " + culture.error());
    } else {
      tile_node.addChild(build_culture_node(*culture, *models, &report.culture));
      for (std::string& error : models->take_new_errors()) report.errors.push_back(std::move(error));
    }
  }
  return report;
}

}  // namespace fvss::scene
