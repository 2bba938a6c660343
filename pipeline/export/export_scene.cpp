#include "pipeline/export/export_scene.h"

#include <osg/BlendFunc>
#include <osg/CullFace>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LOD>
#include <osg/Material>
#include <osg/ProxyNode>
#include <osg/Texture2D>

#include <GL/gl.h>

#include <map>

#include "formats/bc1.h"
#include "formats/model_codec.h"
#include "formats/texture_section.h"
#include "formats/vertex_attributes.h"

#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#endif

namespace fvss::pipeline::exporting {

namespace {

osg::ref_ptr<osg::Image> compressed_image(const formats::TileTexture& texture) {
  std::size_t total = 0;
  for (const auto& level : texture.levels) total += level.size();
  auto* data = new unsigned char[total];
  osg::Image::MipmapDataType offsets;
  std::size_t at = 0;
  for (std::size_t k = 0; k < texture.levels.size(); ++k) {
    if (k > 0) offsets.push_back(static_cast<unsigned>(at));
    std::copy(texture.levels[k].begin(), texture.levels[k].end(), data + at);
    at += texture.levels[k].size();
  }
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->setImage(static_cast<int>(texture.width), static_cast<int>(texture.height), 1, GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                  GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_UNSIGNED_BYTE, data, osg::Image::USE_NEW_DELETE);
  image->setMipmapLevels(offsets);
  return image;
}

osg::ref_ptr<osg::Image> rgb_image(const formats::TileTexture& texture) {
  const auto rgba = formats::decode_bc1_level(texture.levels[0], texture.width, texture.height);
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(static_cast<int>(texture.width), static_cast<int>(texture.height), 1, GL_RGB, GL_UNSIGNED_BYTE);
  for (std::size_t t = 0; t < std::size_t{texture.width} * texture.height; ++t)
    for (int c = 0; c < 3; ++c) image->data()[3 * t + c] = rgba[4 * t + c];
  return image;
}

osg::ref_ptr<osg::Texture2D> texture_of(osg::Image* image, bool repeat) {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
  const auto wrap = repeat ? osg::Texture::REPEAT : osg::Texture::CLAMP_TO_EDGE;
  texture->setWrap(osg::Texture::WRAP_S, wrap);
  texture->setWrap(osg::Texture::WRAP_T, wrap);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  return texture;
}

void add_triangles(osg::Geometry& geometry, const std::vector<std::uint32_t>& indices, std::size_t vertices) {
  if (vertices <= 65536) {
    osg::ref_ptr<osg::DrawElementsUShort> e = new osg::DrawElementsUShort(GL_TRIANGLES);
    for (std::uint32_t i : indices) e->push_back(static_cast<GLushort>(i));
    geometry.addPrimitiveSet(e);
  } else {
    geometry.addPrimitiveSet(new osg::DrawElementsUInt(GL_TRIANGLES, indices.size(), indices.data()));
  }
}

}  // namespace

osg::ref_ptr<osg::Image> tile_texture_image(const formats::Tile& tile) {
  const formats::TileSection* section = formats::find_section(tile, formats::kSectionTexture);
  if (!section) return nullptr;
  auto texture = formats::decode_texture_section(section->bytes);
  return texture ? rgb_image(*texture) : nullptr;
}

osg::ref_ptr<osg::MatrixTransform> tile_node(const formats::Tile& tile, const TextureRef& texture_ref) {
  const formats::TileMesh& mesh = tile.mesh;
  osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  for (const formats::MeshVertex& v : mesh.vertices) {
    positions->push_back(osg::Vec3(static_cast<float>(v.u * tile.sample_spacing_m), static_cast<float>(v.v * tile.sample_spacing_m),
                                   static_cast<float>(formats::vertex_height_m(mesh, v))));
    const auto n = formats::decode_oct_normal(v.normal_oct);
    normals->push_back(osg::Vec3(n[0], n[1], n[2]));
  }
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(positions);
  geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  osg::ref_ptr<osg::Vec4Array> white = new osg::Vec4Array;
  white->push_back(osg::Vec4(1, 1, 1, 1));
  geometry->setColorArray(white, osg::Array::BIND_OVERALL);
  add_triangles(*geometry, mesh.indices, mesh.vertices.size());
  if (const formats::TileSection* section = formats::find_section(tile, formats::kSectionTexture)) {
    if (auto texture = formats::decode_texture_section(section->bytes)) {
      osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
      const double su = texture->texel_size_m * texture->width, sv = texture->texel_size_m * texture->height;
      for (const formats::MeshVertex& v : mesh.vertices)
        uv->push_back(osg::Vec2(static_cast<float>((v.u * tile.sample_spacing_m - texture->texel_origin_x_m) / su + 0.5 / texture->width),
                                static_cast<float>((v.v * tile.sample_spacing_m - texture->texel_origin_y_m) / sv + 0.5 / texture->height)));
      geometry->setTexCoordArray(0, uv, osg::Array::BIND_PER_VERTEX);
      osg::ref_ptr<osg::Image> image =
          texture_ref.form == TextureForm::kEmbeddedBc1 ? compressed_image(*texture) : rgb_image(*texture);
      if (texture_ref.form == TextureForm::kReferencedFile) image->setFileName(texture_ref.file_name);
      osg::StateSet* state = geometry->getOrCreateStateSet();
      state->setTextureAttributeAndModes(0, texture_of(image.get(), false));
    }
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry);
  osg::ref_ptr<osg::MatrixTransform> placed =
      new osg::MatrixTransform(osg::Matrixd::translate(tile.origin_x_m, tile.origin_y_m, 0));
  placed->setName(formats::tile_path(tile.key));
  placed->addChild(geode);
  return placed;
}

osg::ref_ptr<osg::Group> culture_node(const formats::TileCulture& culture,
                                      const std::function<std::string(const std::string&)>& model_file, bool shared) {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  group->setName("culture");
  std::vector<osg::ref_ptr<osg::ProxyNode>> proxies;
  auto proxy_for = [&](const std::string& path) {
    osg::ref_ptr<osg::ProxyNode> proxy = new osg::ProxyNode;
    proxy->setFileName(0, model_file(path));
    proxy->setLoadingExternalReferenceMode(osg::ProxyNode::LOAD_IMMEDIATELY);
    return proxy;
  };
  for (const auto& ref : culture.models) proxies.push_back(proxy_for(ref.path));
  for (const formats::CultureInstance& i : culture.instances) {
    osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform(
        osg::Matrixd::scale(i.scale[0], i.scale[1], i.scale[2]) * osg::Matrixd::rotate(i.heading_rad, osg::Vec3d(0, 0, 1)) *
        osg::Matrixd::translate(i.position_m[0], i.position_m[1], i.position_m[2]));
    placed->addChild(shared ? proxies[i.model].get() : proxy_for(culture.models[i.model].path).get());
    group->addChild(placed);
  }
  return group;
}

namespace {

osg::ref_ptr<osg::StateSet> material_state(const formats::ModelMaterial& m, const std::vector<osg::ref_ptr<osg::Texture2D>>& textures) {
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  osg::ref_ptr<osg::Material> material = new osg::Material;
  const osg::Vec4 base(m.base_color[0], m.base_color[1], m.base_color[2], m.base_color[3]);
  material->setDiffuse(osg::Material::FRONT_AND_BACK, base);
  material->setAmbient(osg::Material::FRONT_AND_BACK, base * 0.6f);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(m.specular, m.specular, m.specular, 1));
  material->setShininess(osg::Material::FRONT_AND_BACK, std::clamp(m.shininess, 0.f, 128.f));
  state->setAttributeAndModes(material);
  if (m.texture >= 0) state->setTextureAttributeAndModes(0, textures[static_cast<std::size_t>(m.texture)]);
  if (!m.double_sided) state->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
  if (m.alpha_mode != formats::AlphaMode::kOpaque) {
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  }
  return state;
}

}  // namespace

osg::ref_ptr<osg::Node> model_node(const formats::Model& model) {
  std::vector<osg::ref_ptr<osg::Texture2D>> textures;
  for (const auto& t : model.textures) {
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(static_cast<int>(t.width), static_cast<int>(t.height), 1, GL_RGBA, GL_UNSIGNED_BYTE);
    std::copy(t.rgba.begin(), t.rgba.end(), image->data());
    image->setFileName(t.name);
    textures.push_back(texture_of(image.get(), t.repeat));
  }
  std::vector<osg::ref_ptr<osg::StateSet>> states;
  for (const auto& m : model.materials) states.push_back(material_state(m, textures));
  std::vector<osg::ref_ptr<osg::Geometry>> geometries;
  for (const auto& mesh : model.meshes) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> p = new osg::Vec3Array, n = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
    for (const auto& v : mesh.vertices) {
      const auto pos = formats::vertex_position(mesh, v);
      const auto nor = formats::decode_oct_normal(v.normal_oct);
      const auto tex = formats::vertex_uv(mesh, v);
      p->push_back({pos[0], pos[1], pos[2]});
      n->push_back({nor[0], nor[1], nor[2]});
      uv->push_back({tex[0], tex[1]});
    }
    g->setVertexArray(p);
    g->setNormalArray(n, osg::Array::BIND_PER_VERTEX);
    if (model.materials[mesh.material].texture >= 0) g->setTexCoordArray(0, uv, osg::Array::BIND_PER_VERTEX);
    add_triangles(*g, mesh.indices, mesh.vertices.size());
    g->setStateSet(states[mesh.material]);
    geometries.push_back(g);
  }
  auto level = [&](std::size_t l) {
    osg::ref_ptr<osg::Group> root = new osg::Group;
    std::vector<osg::MatrixTransform*> nodes;
    for (const auto& node : model.nodes) {
      const osg::Quat q(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]);
      osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(
          osg::Matrixd::scale(node.scale[0], node.scale[1], node.scale[2]) * osg::Matrixd::rotate(q) *
          osg::Matrixd::translate(node.translation_m[0], node.translation_m[1], node.translation_m[2]));
      t->setName(node.name);
      if (!node.lod_meshes[l].empty()) {
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        for (std::uint32_t m : node.lod_meshes[l]) geode->addDrawable(geometries[m]);
        t->addChild(geode);
      }
      (node.parent < 0 ? root.get() : nodes[static_cast<std::size_t>(node.parent)])->addChild(t);
      nodes.push_back(t.get());
    }
    return root;
  };
  if (model.lods.size() == 1) {
    osg::ref_ptr<osg::Group> root = level(0);
    root->setName(model.name);
    return root;
  }
  osg::ref_ptr<osg::LOD> lod = new osg::LOD;
  lod->setName(model.name);
  float near = 0;
  for (std::size_t l = 0; l < model.lods.size(); ++l) {
    lod->addChild(level(l), near, model.lods[l].switch_out_m);
    near = model.lods[l].switch_out_m;
  }
  return lod;
}

}  // namespace fvss::pipeline::exporting
