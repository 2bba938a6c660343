#include "pipeline/export/tile_content.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "formats/bc1.h"
#include "formats/culture_section.h"
#include "formats/texture_section.h"
#include "formats/vertex_attributes.h"
#include "pipeline/export/gltf_model.h"

namespace fvss::pipeline::exporting {

namespace {

Vec3d tile_centre(const formats::Tile& tile) {
  return {tile.origin_x_m + tile.size_m() / 2, tile.origin_y_m + tile.size_m() / 2,
          (tile.min_height_m + tile.max_height_m) / 2.0};
}

struct Bounds {
  Vec3d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3d hi{-lo[0], -lo[1], -lo[2]};
  void add(const Vec3d& p, double radius = 0) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a] - radius), hi[a] = std::max(hi[a], p[a] + radius);
  }
};

// Frame points to the tangent frame, exactly (through PROJ and ECEF), in place.
Status to_tangent(std::vector<Vec3d>& points, const TangentFrame& frame, const GlobePlacement& globe) {
  if (Status s = globe.to_ecef(points); !s) return s;
  for (Vec3d& p : points) p = frame.to_local(p);
  return Ok{};
}

// The frame's axes at the tile seen in the tangent frame (columns: where a metre east, north
// and up in the frame goes), from 10 m differences: it turns normals and culture headings,
// which vary far less across a tile than the 8-bit normals and the 1e-4 rad headings resolve.
Result<Eigen::Matrix3d> frame_axes(const formats::Tile& tile, const TangentFrame& frame, const GlobePlacement& globe) {
  const Vec3d c = tile_centre(tile);
  std::vector<Vec3d> points{c, {c[0] + 10, c[1], c[2]}, {c[0], c[1] + 10, c[2]}, {c[0], c[1], c[2] + 10}};
  if (Status s = to_tangent(points, frame, globe); !s) return s.take_error();
  Eigen::Matrix3d axes;
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) axes(r, a) = (points[a + 1][r] - points[0][r]) / 10.0;
  return axes;
}

std::optional<formats::TileTexture> texture_of(const formats::Tile& tile) {
  if (const auto* section = formats::find_section(tile, formats::kSectionTexture))
    if (auto decoded = formats::decode_texture_section(section->bytes)) return std::move(*decoded);
  return std::nullopt;
}

int terrain_mesh(GlbWriter& glb, const formats::Tile& tile, const std::vector<Vec3d>& enu, const Eigen::Matrix3d& axes) {
  const Eigen::Matrix3d normal_matrix = axes.inverse().transpose();
  const auto texture = texture_of(tile);
  GlbPrimitive p;
  for (std::size_t i = 0; i < tile.mesh.vertices.size(); ++i) {
    const formats::MeshVertex& v = tile.mesh.vertices[i];
    p.positions.push_back(gltf_of_enu(enu[i][0], enu[i][1], enu[i][2]));
    const auto n = formats::decode_oct_normal(v.normal_oct);
    const Eigen::Vector3d turned = (normal_matrix * Eigen::Vector3d(n[0], n[1], n[2])).normalized();
    p.normals.push_back(gltf_of_enu(turned.x(), turned.y(), turned.z()));
    if (texture) {
      const auto [x, y, z] = formats::vertex_local_position_m(tile, v);
      const double su = texture->texel_size_m * texture->width, sv = texture->texel_size_m * texture->height;
      // glTF's texture origin is the image's top-left: t runs down.
      p.uvs.push_back({static_cast<float>((x - texture->texel_origin_x_m) / su + 0.5 / texture->width),
                       static_cast<float>(1 - ((y - texture->texel_origin_y_m) / sv + 0.5 / texture->height))});
    }
  }
  p.indices = tile.mesh.indices;
  GlbMaterial material;
  material.name = "terrain";
  if (texture) {
    const auto rgba = formats::decode_bc1_level(texture->levels[0], texture->width, texture->height);
    material.texture = glb.add_image_png(png_bytes(rgba, texture->width, texture->height), false);
  }
  p.material = glb.add_material(material);
  return glb.add_mesh(formats::tile_path(tile.key), {p});
}

// A culture instance's transform in glTF axes: its heading turned from grid to true north.
void add_instance(GlbInstances& out, const formats::CultureInstance& i, const Vec3d& enu, double grid_turn_rad) {
  out.translations.push_back(gltf_of_enu(enu[0], enu[1], enu[2]));
  const double half = (i.heading_rad + grid_turn_rad) / 2;  // about glTF's +y (up)
  out.rotations.push_back({0, static_cast<float>(std::sin(half)), 0, static_cast<float>(std::cos(half))});
  out.scales.push_back({i.scale[0], i.scale[2], i.scale[1]});
}

}  // namespace

Result<TangentFrame> tile_tangent_frame(const formats::Tile& tile, const GlobePlacement& globe) {
  std::vector<Vec3d> centre{tile_centre(tile)};
  if (Status s = globe.to_geodetic(centre); !s) return s.take_error();
  return tangent_frame(centre[0][1], centre[0][0], centre[0][2]);
}

Result<TileContent> tile_content(const formats::Tile& tile, const TangentFrame& frame, const GlobePlacement& globe,
                                 const ModelLookup& model_of) {
  formats::TileCulture culture;
  if (const auto* section = formats::find_section(tile, formats::kSectionCulture)) {
    auto decoded = formats::decode_culture_section(section->bytes);
    if (!decoded) return Error{formats::tile_path(tile.key) + ": " + decoded.error()};
    culture = std::move(*decoded);
  }
  // Vertices, then culture instances, placed in one pass through PROJ.
  std::vector<Vec3d> points;
  points.reserve(tile.mesh.vertices.size() + culture.instances.size());
  for (const formats::MeshVertex& v : tile.mesh.vertices) {
    const auto local = formats::vertex_local_position_m(tile, v);
    points.push_back({tile.origin_x_m + local[0], tile.origin_y_m + local[1], local[2]});
  }
  for (const formats::CultureInstance& i : culture.instances)
    points.push_back({tile.origin_x_m + i.position_m[0], tile.origin_y_m + i.position_m[1], i.position_m[2]});
  if (Status s = to_tangent(points, frame, globe); !s) return s.take_error();
  auto axes = frame_axes(tile, frame, globe);
  if (!axes) return axes.take_error();

  GlbWriter glb;
  Bounds bounds;
  for (std::size_t v = 0; v < tile.mesh.vertices.size(); ++v) bounds.add(points[v]);
  GlbNode root;
  root.name = formats::tile_path(tile.key);
  root.mesh = terrain_mesh(glb, tile, points, *axes);
  const int root_index = glb.add_node(root);

  const double grid_turn = std::atan2((*axes)(1, 0), (*axes)(0, 0));
  std::map<std::uint16_t, GlbInstances> by_model;
  for (std::size_t n = 0; n < culture.instances.size(); ++n)
    add_instance(by_model[culture.instances[n].model], culture.instances[n], points[tile.mesh.vertices.size() + n],
                 grid_turn);
  std::map<std::uint16_t, float> radius_m;
  for (const auto& [model_index, instances] : by_model) {
    auto model = model_of(culture.models[model_index].path);
    if (!model) return model.take_error();
    const InstanceMesh mesh = model_instance_mesh(glb, **model);
    radius_m[model_index] = mesh.radius_m;
    glb.add_child(root_index, glb.add_instanced_node((*model)->name, mesh.mesh, instances));
  }
  // A model's radius bounds it whatever its heading; a scale stretches it at most by its largest.
  for (std::size_t n = 0; n < culture.instances.size(); ++n) {
    const auto& i = culture.instances[n];
    bounds.add(points[tile.mesh.vertices.size() + n], std::max({i.scale[0], i.scale[1], i.scale[2]}) * radius_m[i.model]);
  }
  TileContent content;
  content.glb = glb.finish({root_index}, "fvss-db export --format 3dtiles");
  content.min_enu = bounds.lo;
  content.max_enu = bounds.hi;
  content.instances = culture.instances.size();
  return content;
}

}  // namespace fvss::pipeline::exporting
