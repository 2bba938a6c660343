#include "runtime/scene/model_node.h"

#include <osg/AlphaFunc>
#include <osg/BlendFunc>
#include <osg/CullFace>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/Texture2D>

#include <algorithm>

#include "formats/model_codec.h"
#include "formats/vertex_attributes.h"

namespace fvss::scene {

namespace {

osg::ref_ptr<osg::Geometry> make_geometry(const formats::ModelMesh& mesh, bool textured) {
  osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec2Array> uvs = new osg::Vec2Array;
  positions->reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    const auto p = formats::vertex_position(mesh, v);
    const auto n = formats::decode_oct_normal(v.normal_oct);
    positions->push_back({p[0], p[1], p[2]});
    normals->push_back({n[0], n[1], n[2]});
    if (textured) {
      const auto uv = formats::vertex_uv(mesh, v);
      uvs->push_back({uv[0], uv[1]});
    }
  }
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setUseDisplayList(false);
  geometry->setUseVertexBufferObjects(true);
  geometry->setVertexArray(positions);
  geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  if (textured) geometry->setTexCoordArray(0, uvs, osg::Array::BIND_PER_VERTEX);
  if (mesh.vertices.size() <= 65536) {
    osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
    triangles->reserve(mesh.indices.size());
    for (std::uint32_t i : mesh.indices) triangles->push_back(static_cast<GLushort>(i));
    geometry->addPrimitiveSet(triangles);
  } else {
    geometry->addPrimitiveSet(new osg::DrawElementsUInt(GL_TRIANGLES, mesh.indices.size(), mesh.indices.data()));
  }
  return geometry;
}

osg::ref_ptr<osg::Texture2D> make_texture(const formats::ModelTexture& texture) {
  osg::ref_ptr<osg::Image> image = new osg::Image;
  auto* texels = new unsigned char[texture.rgba.size()];
  std::copy(texture.rgba.begin(), texture.rgba.end(), texels);
  image->setImage(static_cast<int>(texture.width), static_cast<int>(texture.height), 1, GL_RGBA8, GL_RGBA,
                  GL_UNSIGNED_BYTE, texels, osg::Image::USE_NEW_DELETE);
  osg::ref_ptr<osg::Texture2D> result = new osg::Texture2D(image);
  const auto wrap = texture.repeat ? osg::Texture::REPEAT : osg::Texture::CLAMP_TO_EDGE;
  result->setWrap(osg::Texture::WRAP_S, wrap);
  result->setWrap(osg::Texture::WRAP_T, wrap);
  result->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  result->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  return result;
}

osg::ref_ptr<osg::StateSet> make_state(const formats::ModelMaterial& m,
                                       const std::vector<osg::ref_ptr<osg::Texture2D>>& textures) {
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  osg::ref_ptr<osg::Material> material = new osg::Material;
  const osg::Vec4 base(m.base_color[0], m.base_color[1], m.base_color[2], m.base_color[3]);
  material->setDiffuse(osg::Material::FRONT_AND_BACK, base);
  material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(base.r() * 0.6f, base.g() * 0.6f, base.b() * 0.6f, base.a()));
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(m.specular, m.specular, m.specular, 1));
  material->setShininess(osg::Material::FRONT_AND_BACK, std::clamp(m.shininess, 0.f, 128.f));
  material->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(m.emissive[0], m.emissive[1], m.emissive[2], 1));
  state->setAttributeAndModes(material);
  if (m.texture >= 0) state->setTextureAttributeAndModes(0, textures[static_cast<std::size_t>(m.texture)]);
  if (m.double_sided) {
    state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    osg::ref_ptr<osg::LightModel> two_sided = new osg::LightModel;
    two_sided->setTwoSided(true);
    state->setAttribute(two_sided);
  } else {
    state->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
  }
  if (m.alpha_mode == formats::AlphaMode::kMask) {
    state->setAttributeAndModes(new osg::AlphaFunc(osg::AlphaFunc::GEQUAL, 0.5f));
  } else if (m.alpha_mode == formats::AlphaMode::kBlend) {
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  }
  return state;
}

osg::Matrixd rest_matrix(const formats::ModelNode& node) {
  const osg::Quat q(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]);
  return osg::Matrixd::scale(node.scale[0], node.scale[1], node.scale[2]) * osg::Matrixd::rotate(q) *
         osg::Matrixd::translate(node.translation_m[0], node.translation_m[1], node.translation_m[2]);
}

osg::ref_ptr<osg::Group> build_level(const formats::Model& model, std::size_t level, ModelGraph& graph) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  std::vector<osg::MatrixTransform*> transforms;
  for (const formats::ModelNode& node : model.nodes) {
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(rest_matrix(node));
    transform->setName(node.name);
    if (!node.lod_meshes[level].empty()) {
      osg::ref_ptr<osg::Geode> geode = new osg::Geode;
      for (std::uint32_t mesh : node.lod_meshes[level]) geode->addDrawable(graph.geometries[mesh]);
      transform->addChild(geode);
    }
    if (node.motion.channel != formats::PartChannel::kNone) {
      transform->setDataVariance(osg::Object::DYNAMIC);
      graph.parts.push_back({node.name, node.motion, transform->getMatrix(), transform.get()});
    }
    (node.parent < 0 ? root.get() : transforms[static_cast<std::size_t>(node.parent)])->addChild(transform);
    transforms.push_back(transform.get());
  }
  return root;
}

}  // namespace

ModelGraph build_model_graph(const formats::Model& model, const std::string& name) {
  ModelGraph graph;
  std::vector<osg::ref_ptr<osg::Texture2D>> textures;
  for (const auto& texture : model.textures) textures.push_back(make_texture(texture));
  std::vector<osg::ref_ptr<osg::StateSet>> states;
  for (const auto& material : model.materials) states.push_back(make_state(material, textures));
  for (const auto& mesh : model.meshes) {
    const bool textured = model.materials[mesh.material].texture >= 0;
    graph.geometries.push_back(make_geometry(mesh, textured));
    graph.geometries.back()->setStateSet(states[mesh.material]);
  }
  if (model.lods.size() == 1) {
    graph.root = build_level(model, 0, graph);
  } else {
    osg::ref_ptr<osg::LOD> lod = new osg::LOD;
    // Distances to the model's origin, the reference the switch distances were computed for.
    lod->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
    lod->setCenter(osg::Vec3(0, 0, 0));
    float near = 0;
    for (std::size_t level = 0; level < model.lods.size(); ++level) {
      lod->addChild(build_level(model, level, graph), near, model.lods[level].switch_out_m);
      near = model.lods[level].switch_out_m;
    }
    graph.root = lod;
  }
  graph.root->setName(name);
  return graph;
}

osg::Matrixd part_matrix(const PartHandle& part, double channel_value) {
  const formats::PartMotion& m = part.motion;
  double motion = m.offset + m.gain * channel_value;
  if (m.limited) motion = std::clamp(motion, static_cast<double>(m.min), static_cast<double>(m.max));
  const osg::Vec3d pivot(m.pivot_m[0], m.pivot_m[1], m.pivot_m[2]);
  const osg::Vec3d axis(m.axis[0], m.axis[1], m.axis[2]);
  const osg::Matrixd move = m.kind == formats::MotionKind::kRotation ? osg::Matrixd::rotate(motion, axis)
                                                                      : osg::Matrixd::translate(axis * motion);
  // Row vectors: applied right to left in formats' notation, so left to right here.
  return osg::Matrixd::translate(-pivot) * move * osg::Matrixd::translate(pivot) * part.rest;
}

osg::Matrixd model_to_body() { return osg::Matrixd::rotate(osg::PI, osg::Vec3d(1, 0, 0)); }

}  // namespace fvss::scene
