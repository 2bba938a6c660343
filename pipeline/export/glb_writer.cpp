#include "pipeline/export/glb_writer.h"

#include <nlohmann/json.hpp>

#include <osg/Image>
#include <osgDB/Registry>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <sstream>

namespace fvss::pipeline::exporting {

namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

void pad_to_4(std::vector<std::uint8_t>& bytes, std::uint8_t with) {
  while (bytes.size() % 4 != 0) bytes.push_back(with);
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

int GlbWriter::add_view(const void* data, std::size_t bytes, int target) {
  pad_to_4(binary_, 0);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", binary_.size()}, {"byteLength", bytes}};
  if (target) view["target"] = target;
  const auto* p = static_cast<const std::uint8_t*>(data);
  binary_.insert(binary_.end(), p, p + bytes);
  views_.push_back(view.dump());
  return static_cast<int>(views_.size() - 1);
}

int GlbWriter::add_accessor(int view, int component_type, std::size_t count, const std::string& type,
                            const std::optional<std::array<float, 3>>& min,
                            const std::optional<std::array<float, 3>>& max) {
  nlohmann::json accessor = {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
  if (min) accessor["min"] = *min;
  if (max) accessor["max"] = *max;
  accessors_.push_back(accessor.dump());
  return static_cast<int>(accessors_.size() - 1);
}

int GlbWriter::add_image_png(std::vector<std::uint8_t> png, bool repeat) {
  const int view = add_view(png.data(), png.size(), 0);
  images_.push_back(nlohmann::json{{"bufferView", view}, {"mimeType", "image/png"}}.dump());
  const int wrap = repeat ? 10497 : 33071;  // REPEAT, CLAMP_TO_EDGE
  samplers_.push_back(
      nlohmann::json{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", wrap}, {"wrapT", wrap}}.dump());
  textures_.push_back(nlohmann::json{{"source", images_.size() - 1}, {"sampler", samplers_.size() - 1}}.dump());
  return static_cast<int>(textures_.size() - 1);
}

int GlbWriter::add_material(const GlbMaterial& m) {
  nlohmann::json pbr = {{"baseColorFactor", m.base_color}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}};
  if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
  nlohmann::json material = {{"name", m.name}, {"pbrMetallicRoughness", pbr}, {"alphaMode", m.alpha_mode},
                             {"doubleSided", m.double_sided}};
  materials_.push_back(material.dump());
  return static_cast<int>(materials_.size() - 1);
}

int GlbWriter::add_mesh(const std::string& name, const std::vector<GlbPrimitive>& primitives) {
  nlohmann::json list = nlohmann::json::array();
  for (const GlbPrimitive& p : primitives) {
    std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const auto& v : p.positions)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    nlohmann::json attributes;
    attributes["POSITION"] = add_accessor(add_view(p.positions.data(), p.positions.size() * 12, kArrayBuffer), kFloat,
                                          p.positions.size(), "VEC3", lo, hi);
    attributes["NORMAL"] = add_accessor(add_view(p.normals.data(), p.normals.size() * 12, kArrayBuffer), kFloat,
                                        p.normals.size(), "VEC3", std::nullopt, std::nullopt);
    if (!p.uvs.empty())
      attributes["TEXCOORD_0"] = add_accessor(add_view(p.uvs.data(), p.uvs.size() * 8, kArrayBuffer), kFloat, p.uvs.size(),
                                              "VEC2", std::nullopt, std::nullopt);
    const int indices = add_accessor(add_view(p.indices.data(), p.indices.size() * 4, kElementArrayBuffer), kUnsignedInt,
                                     p.indices.size(), "SCALAR", std::nullopt, std::nullopt);
    list.push_back({{"attributes", attributes}, {"indices", indices}, {"material", p.material}, {"mode", 4}});
  }
  meshes_.push_back(nlohmann::json{{"name", name}, {"primitives", list}}.dump());
  return static_cast<int>(meshes_.size() - 1);
}

int GlbWriter::add_node(const GlbNode& node) {
  nodes_.push_back(node);
  return static_cast<int>(nodes_.size() - 1);
}

int GlbWriter::add_instanced_node(const std::string& name, int mesh, const GlbInstances& instances) {
  const std::size_t n = instances.translations.size();
  assert(n > 0 && instances.rotations.size() == n && instances.scales.size() == n);
  GlbNode node;
  node.name = name;
  node.mesh = mesh;
  // Instance attributes are not vertex data: their views carry no target.
  node.instance_accessors = {
      add_accessor(add_view(instances.translations.data(), n * 12, 0), kFloat, n, "VEC3", std::nullopt, std::nullopt),
      add_accessor(add_view(instances.rotations.data(), n * 16, 0), kFloat, n, "VEC4", std::nullopt, std::nullopt),
      add_accessor(add_view(instances.scales.data(), n * 12, 0), kFloat, n, "VEC3", std::nullopt, std::nullopt)};
  instanced_ = true;
  return add_node(node);
}

void GlbWriter::add_child(int parent, int child) { nodes_[static_cast<std::size_t>(parent)].children.push_back(child); }

std::vector<std::uint8_t> GlbWriter::finish(const std::vector<int>& roots, const std::string& generator) {
  auto parse_all = [](const std::vector<std::string>& items) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& item : items) array.push_back(nlohmann::json::parse(item));
    return array;
  };
  nlohmann::json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", generator}};
  if (instanced_) doc["extensionsUsed"] = doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
  doc["scene"] = 0;
  doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
  nlohmann::json nodes = nlohmann::json::array();
  for (const GlbNode& n : nodes_) {
    nlohmann::json node = {{"name", n.name}, {"translation", n.translation}, {"rotation", n.rotation}, {"scale", n.scale}};
    if (n.mesh >= 0) node["mesh"] = n.mesh;
    if (!n.children.empty()) node["children"] = n.children;
    if (n.instance_accessors[0] >= 0)
      node["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"TRANSLATION", n.instance_accessors[0]},
                                                                      {"ROTATION", n.instance_accessors[1]},
                                                                      {"SCALE", n.instance_accessors[2]}};
    nodes.push_back(node);
  }
  doc["nodes"] = nodes;
  if (!meshes_.empty()) doc["meshes"] = parse_all(meshes_);
  if (!materials_.empty()) doc["materials"] = parse_all(materials_);
  if (!textures_.empty()) {
    doc["textures"] = parse_all(textures_);
    doc["images"] = parse_all(images_);
    doc["samplers"] = parse_all(samplers_);
  }
  doc["accessors"] = parse_all(accessors_);
  doc["bufferViews"] = parse_all(views_);
  pad_to_4(binary_, 0);
  doc["buffers"] = nlohmann::json::array({{{"byteLength", binary_.size()}}});
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  std::vector<std::uint8_t> out;
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + binary_.size()));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  put_u32(out, static_cast<std::uint32_t>(binary_.size()));
  put_u32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), binary_.begin(), binary_.end());
  return out;
}

std::vector<std::uint8_t> png_bytes(const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height) {
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(static_cast<int>(width), static_cast<int>(height), 1, GL_RGBA, GL_UNSIGNED_BYTE);
  std::copy(rgba.begin(), rgba.end(), image->data());
  // Row 0 is the bottom, as in OpenGL and the formats; OSG's PNG writer writes the top row first.
  std::ostringstream out;
  osgDB::ReaderWriter* png = osgDB::Registry::instance()->getReaderWriterForExtension("png");
  if (!png || !png->writeImage(*image, out).success()) return {};
  const std::string bytes = out.str();
  return {bytes.begin(), bytes.end()};
}

}  // namespace fvss::pipeline::exporting
