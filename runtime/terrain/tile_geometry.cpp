#include "runtime/terrain/tile_geometry.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/PrimitiveSet>

#include <algorithm>
#include <array>
#include <cmath>

#include "formats/hypsometric_tint.h"
#include "formats/vertex_attributes.h"

namespace fvss::terrain {
namespace {

// The database's one hypsometric ramp (formats/hypsometric_tint.h), as the textures bake it.
osg::Vec4ub height_colour(double height_m) {
  const std::array<double, 3> rgb = formats::hypsometric_tint(height_m);
  return osg::Vec4ub(static_cast<unsigned char>(std::lround(rgb[0])), static_cast<unsigned char>(std::lround(rgb[1])),
                     static_cast<unsigned char>(std::lround(rgb[2])), 255);
}

template <class Elements>
osg::ref_ptr<osg::PrimitiveSet> triangles(const std::vector<std::uint32_t>& indices) {
  osg::ref_ptr<Elements> elements = new Elements(GL_TRIANGLES);
  elements->reserve(indices.size());
  for (std::uint32_t index : indices) elements->push_back(static_cast<typename Elements::value_type>(index));
  return elements;
}

}  // namespace

osg::ref_ptr<osg::MatrixTransform> build_tile_node(const formats::Tile& tile) {
  const auto& mesh = tile.mesh;
  osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4ubArray> colours = new osg::Vec4ubArray;
  positions->reserve(mesh.vertices.size());
  normals->reserve(mesh.vertices.size());
  colours->reserve(mesh.vertices.size());
  for (const formats::MeshVertex& v : mesh.vertices) {
    const auto [x_m, y_m, height_m] = formats::vertex_local_position_m(tile, v);
    // Offsets within a tile are at most its side: float keeps them to well under a millimetre
    // for tiles up to a few kilometres, a few millimetres for a continent-sized root.
    positions->push_back(osg::Vec3(static_cast<float>(x_m), static_cast<float>(y_m), static_cast<float>(height_m)));
    const auto n = formats::decode_oct_normal(v.normal_oct);
    normals->push_back(osg::Vec3(n[0], n[1], n[2]));
    colours->push_back(height_colour(height_m));
  }
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setUseDisplayList(false);
  geometry->setUseVertexBufferObjects(true);
  geometry->setVertexArray(positions);
  geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  geometry->setColorArray(colours, osg::Array::BIND_PER_VERTEX);
  colours->setNormalize(true);
  if (mesh.vertices.size() <= 65536)
    geometry->addPrimitiveSet(triangles<osg::DrawElementsUShort>(mesh.indices));
  else
    geometry->addPrimitiveSet(triangles<osg::DrawElementsUInt>(mesh.indices));
  geometry->setDataVariance(osg::Object::STATIC);

  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry);
  osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform;
  placed->setMatrix(osg::Matrixd::translate(tile.origin_x_m, tile.origin_y_m, 0.0));
  placed->addChild(geode);
  placed->setName(formats::tile_path(tile.key));
  placed->getBound();  // computed here, on the worker, not in the first cull
  return placed;
}

osg::ref_ptr<osg::StateSet> make_terrain_state() {
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  state->setAttributeAndModes(material);
  state->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  state->setMode(GL_NORMALIZE, osg::StateAttribute::OFF);
  return state;
}

}  // namespace fvss::terrain
