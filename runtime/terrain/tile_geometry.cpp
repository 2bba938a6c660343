#include "runtime/terrain/tile_geometry.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/PrimitiveSet>

#include <algorithm>
#include <array>
#include <cmath>

namespace fvss::terrain {
namespace {

// Hypsometric tint: lowland green to upland brown, bare rock grey, snow white above 3500 m.
osg::Vec4ub height_colour(double height_m) {
  struct Stop {
    double height_m;
    std::array<float, 3> rgb;
  };
  static constexpr Stop kStops[] = {{0, {0.30f, 0.52f, 0.25f}},    {400, {0.45f, 0.60f, 0.30f}},
                                    {1200, {0.60f, 0.52f, 0.34f}}, {2500, {0.55f, 0.50f, 0.47f}},
                                    {3500, {0.95f, 0.95f, 0.97f}}};
  const double h = std::clamp(height_m, kStops[0].height_m, kStops[4].height_m);
  int i = 0;
  while (i < 3 && h > kStops[i + 1].height_m) ++i;
  const double t = (h - kStops[i].height_m) / (kStops[i + 1].height_m - kStops[i].height_m);
  osg::Vec4ub colour(0, 0, 0, 255);
  for (int c = 0; c < 3; ++c)
    colour[c] = static_cast<unsigned char>(std::lround(255 * (kStops[i].rgb[c] + t * (kStops[i + 1].rgb[c] - kStops[i].rgb[c]))));
  return colour;
}

template <class Elements>
osg::ref_ptr<osg::PrimitiveSet> triangles(const std::vector<std::uint32_t>& indices) {
  osg::ref_ptr<Elements> elements = new Elements(GL_TRIANGLES);
  elements->reserve(indices.size());
  for (std::uint32_t index : indices) elements->push_back(static_cast<typename Elements::value_type>(index));
  return elements;
}

}  // namespace

osg::Vec3 decode_normal_oct(const std::int8_t encoded[2]) {
  float x = std::max(encoded[0] / 127.0f, -1.0f), y = std::max(encoded[1] / 127.0f, -1.0f);
  const float z = 1.0f - std::abs(x) - std::abs(y);
  if (z < 0) {
    const float fx = (1.0f - std::abs(y)) * (x >= 0 ? 1.0f : -1.0f);
    const float fy = (1.0f - std::abs(x)) * (y >= 0 ? 1.0f : -1.0f);
    x = fx;
    y = fy;
  }
  osg::Vec3 n(x, y, z);
  n.normalize();
  return n;
}

osg::ref_ptr<osg::MatrixTransform> build_tile_node(const formats::Tile& tile) {
  const auto& mesh = tile.mesh;
  osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4ubArray> colours = new osg::Vec4ubArray;
  positions->reserve(mesh.vertices.size());
  normals->reserve(mesh.vertices.size());
  colours->reserve(mesh.vertices.size());
  for (const formats::MeshVertex& v : mesh.vertices) {
    const double height_m = mesh.height_offset_m + v.height_q * mesh.height_step_m;
    // Offsets within a tile are at most its side: float keeps them to well under a millimetre
    // for tiles up to a few kilometres, a few millimetres for a continent-sized root.
    positions->push_back(osg::Vec3(static_cast<float>(v.u * tile.sample_spacing_m),
                                   static_cast<float>(v.v * tile.sample_spacing_m), static_cast<float>(height_m)));
    normals->push_back(decode_normal_oct(v.normal_oct));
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
