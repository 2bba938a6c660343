#include "pipeline/export/glb_export.h"

#include <nlohmann/json.hpp>
#include <osg/Image>
#include <osgDB/Registry>

#include <fstream>
#include <sstream>

#include "formats/bc1.h"
#include "formats/culture_section.h"
#include "formats/model_codec.h"
#include "formats/texture_section.h"
#include "formats/vertex_attributes.h"
#include "pipeline/export/glb_writer.h"

namespace fvss::pipeline::exporting {

namespace {

// Frame (x east, y north, z up) to glTF (x, y up, z toward the viewer = south).
std::array<float, 3> to_gltf(float x, float y, float z) { return {x, z, -y}; }

std::string flat_name(const formats::TileKey& key) {
  return std::to_string(key.level) + "_" + std::to_string(key.x) + "_" + std::to_string(key.y);
}

int tile_mesh(GlbWriter& glb, const formats::Tile& tile) {
  GlbPrimitive p;
  const formats::TileMesh& mesh = tile.mesh;
  std::optional<formats::TileTexture> texture;
  if (const auto* section = formats::find_section(tile, formats::kSectionTexture))
    if (auto decoded = formats::decode_texture_section(section->bytes)) texture = std::move(*decoded);
  for (const formats::MeshVertex& v : mesh.vertices) {
    const float x = static_cast<float>(v.u * tile.sample_spacing_m), y = static_cast<float>(v.v * tile.sample_spacing_m);
    p.positions.push_back(to_gltf(x, y, static_cast<float>(formats::vertex_height_m(mesh, v))));
    const auto n = formats::decode_oct_normal(v.normal_oct);
    p.normals.push_back(to_gltf(n[0], n[1], n[2]));
    if (texture) {
      const double su = texture->texel_size_m * texture->width, sv = texture->texel_size_m * texture->height;
      // glTF's texture origin is the image's top-left: t runs down.
      p.uvs.push_back({static_cast<float>((x - texture->texel_origin_x_m) / su + 0.5 / texture->width),
                       static_cast<float>(1 - ((y - texture->texel_origin_y_m) / sv + 0.5 / texture->height))});
    }
  }
  p.indices = mesh.indices;
  GlbMaterial material;
  material.name = "terrain";
  if (texture) {
    const auto rgba = formats::decode_bc1_level(texture->levels[0], texture->width, texture->height);
    material.texture = glb.add_image_png(png_bytes(rgba, texture->width, texture->height), false);
  }
  p.material = glb.add_material(material);
  return glb.add_mesh(formats::tile_path(tile.key), {p});
}

// The model's finest level as one glTF mesh per model node (its rest transform on a node).
struct EmbeddedModel {
  std::vector<int> node_meshes;   // per model node, -1 without geometry
};

EmbeddedModel embed_model(GlbWriter& glb, const formats::Model& model) {
  std::vector<int> materials;
  std::vector<int> textures;
  for (const auto& t : model.textures) textures.push_back(glb.add_image_png(png_bytes(t.rgba, t.width, t.height), t.repeat));
  for (const auto& m : model.materials) {
    GlbMaterial g;
    g.name = m.name;
    g.base_color = m.base_color;
    g.texture = m.texture >= 0 ? textures[static_cast<std::size_t>(m.texture)] : -1;
    g.alpha_mode = m.alpha_mode == formats::AlphaMode::kMask ? "MASK" : m.alpha_mode == formats::AlphaMode::kBlend ? "BLEND" : "OPAQUE";
    g.double_sided = m.double_sided;
    materials.push_back(glb.add_material(g));
  }
  EmbeddedModel embedded;
  for (const auto& node : model.nodes) {
    std::vector<GlbPrimitive> primitives;
    for (std::uint32_t m : node.lod_meshes[0]) {
      const formats::ModelMesh& mesh = model.meshes[m];
      GlbPrimitive p;
      for (const auto& v : mesh.vertices) {
        const auto pos = formats::vertex_position(mesh, v);
        const auto n = formats::decode_oct_normal(v.normal_oct);
        const auto uv = formats::vertex_uv(mesh, v);
        p.positions.push_back(to_gltf(pos[0], pos[1], pos[2]));
        p.normals.push_back(to_gltf(n[0], n[1], n[2]));
        p.uvs.push_back({uv[0], 1 - uv[1]});
      }
      p.indices = mesh.indices;
      p.material = materials[mesh.material];
      primitives.push_back(std::move(p));
    }
    embedded.node_meshes.push_back(primitives.empty() ? -1 : glb.add_mesh(model.name + "/" + node.name, primitives));
  }
  return embedded;
}

// Instances of a model: a node per instance, over a copy of the model's node tree whose
// meshes are the shared ones.
int instance_node(GlbWriter& glb, const formats::Model& model, const EmbeddedModel& embedded,
                  const formats::CultureInstance& i) {
  GlbNode top;
  top.name = model.name;
  const auto t = to_gltf(i.position_m[0], i.position_m[1], i.position_m[2]);
  top.translation = {t[0], t[1], t[2]};
  top.rotation = {0, std::sin(i.heading_rad / 2), 0, std::cos(i.heading_rad / 2)};  // about glTF's +y (up)
  top.scale = {i.scale[0], i.scale[2], i.scale[1]};
  const int root = glb.add_node(top);
  std::vector<int> made;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const auto& node = model.nodes[n];
    GlbNode g;
    g.name = node.name;
    const auto tr = to_gltf(node.translation_m[0], node.translation_m[1], node.translation_m[2]);
    g.translation = {tr[0], tr[1], tr[2]};
    const auto& q = node.rotation;  // a rotation's axis turns like a vector
    const auto axis = to_gltf(q[0], q[1], q[2]);
    g.rotation = {axis[0], axis[1], axis[2], q[3]};
    g.scale = {node.scale[0], node.scale[2], node.scale[1]};
    g.mesh = embedded.node_meshes[n];
    made.push_back(glb.add_node(g));
    glb.add_child(node.parent < 0 ? root : made[static_cast<std::size_t>(node.parent)], made.back());
  }
  return root;
}

}  // namespace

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

Status export_glb(const std::vector<formats::Tile>& tiles, const std::map<std::string, formats::Model>& models,
                  const formats::Manifest& manifest, const std::filesystem::path& out, ExportReport& report) {
  nlohmann::json tileset;
  tileset["frame"] = manifest.frame.proj_definition;
  tileset["up"] = "+y (glTF); x east, -z north";
  tileset["tiles"] = nlohmann::json::array();
  for (const formats::Tile& tile : tiles) {
    GlbWriter glb;
    GlbNode root;
    root.name = formats::tile_path(tile.key);
    root.translation = {tile.origin_x_m, 0, -tile.origin_y_m};  // double: the tile is placed exactly
    root.mesh = tile_mesh(glb, tile);
    const int root_index = glb.add_node(root);
    if (const auto* section = formats::find_section(tile, formats::kSectionCulture))
      if (auto culture = formats::decode_culture_section(section->bytes)) {
        std::map<std::uint16_t, EmbeddedModel> embedded;
        for (const auto& i : culture->instances) {
          const formats::Model& model = models.at(culture->models[i.model].path);
          if (!embedded.count(i.model)) embedded[i.model] = embed_model(glb, model);
          glb.add_child(root_index, instance_node(glb, model, embedded[i.model], i));
          ++report.instances;
        }
      }
    const std::string file = "tiles/" + flat_name(tile.key) + ".glb";
    const auto bytes = glb.finish({root_index}, "fvss-db export");
    std::ofstream stream(out / file, std::ios::binary);
    stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!stream) return Error{"cannot write " + (out / file).string()};
    ++report.files;
    nlohmann::json children = nlohmann::json::array();
    for (const auto& child : tile.child_paths)
      if (auto key = formats::parse_tile_path(child)) children.push_back("tiles/" + flat_name(*key) + ".glb");
    tileset["tiles"].push_back({{"file", file},
                                {"key", {tile.key.level, tile.key.x, tile.key.y}},
                                {"origin_m", {tile.origin_x_m, tile.origin_y_m}},
                                {"size_m", tile.size_m()},
                                {"height_range_m", {tile.min_height_m, tile.max_height_m}},
                                {"error_m", tile.measured_error_m},
                                {"children", children}});
  }
  std::ofstream(out / "tileset.json") << tileset.dump(2) << "\n";
  return Ok{};
}

}  // namespace fvss::pipeline::exporting
