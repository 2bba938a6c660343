#include "pipeline/export/gltf_model.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "formats/model_codec.h"
#include "formats/vertex_attributes.h"

namespace fvss::pipeline::exporting {

namespace {

std::array<float, 3> gltf_of_model(const Eigen::Vector3d& p) { return gltf_of_enu(p.x(), p.y(), p.z()); }

// The model's materials (and their textures) added once; indices by model material.
std::vector<int> add_materials(GlbWriter& glb, const formats::Model& model, bool force_double_sided) {
  std::vector<int> textures;
  for (const auto& t : model.textures) textures.push_back(glb.add_image_png(png_bytes(t.rgba, t.width, t.height), t.repeat));
  std::vector<int> materials;
  for (const auto& m : model.materials) {
    GlbMaterial g;
    g.name = m.name;
    g.base_color = m.base_color;
    g.texture = m.texture >= 0 ? textures[static_cast<std::size_t>(m.texture)] : -1;
    g.alpha_mode = m.alpha_mode == formats::AlphaMode::kMask    ? "MASK"
                   : m.alpha_mode == formats::AlphaMode::kBlend ? "BLEND"
                                                                : "OPAQUE";
    g.double_sided = m.double_sided || force_double_sided;
    materials.push_back(glb.add_material(g));
  }
  return materials;
}

// A model mesh as a primitive, its positions through `place` (model space, metres) and its
// normals through the matching normal matrix; texture coordinates only for a textured material.
GlbPrimitive primitive(const formats::Model& model, const formats::ModelMesh& mesh, const Eigen::Affine3d& place,
                       int material) {
  const bool textured = model.materials[mesh.material].texture >= 0;
  const Eigen::Matrix3d normal_matrix = place.linear().inverse().transpose();
  GlbPrimitive p;
  for (const auto& v : mesh.vertices) {
    const auto pos = formats::vertex_position(mesh, v);
    const auto n = formats::decode_oct_normal(v.normal_oct);
    const auto uv = formats::vertex_uv(mesh, v);
    p.positions.push_back(gltf_of_model(place * Eigen::Vector3d(pos[0], pos[1], pos[2])));
    p.normals.push_back(gltf_of_model((normal_matrix * Eigen::Vector3d(n[0], n[1], n[2])).normalized()));
    if (textured) p.uvs.push_back({uv[0], 1 - uv[1]});  // glTF's t runs down the image
  }
  p.indices = mesh.indices;
  p.material = material;
  return p;
}

Eigen::Affine3d rest_transform(const formats::ModelNode& node) {
  const auto& q = node.rotation;
  return Eigen::Translation3d(node.translation_m[0], node.translation_m[1], node.translation_m[2]) *
         Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized() *
         Eigen::Scaling(double{node.scale[0]}, double{node.scale[1]}, double{node.scale[2]});
}

// Every node's transform to the model's space (nodes name only earlier nodes as parents).
std::vector<Eigen::Affine3d> global_transforms(const formats::Model& model) {
  std::vector<Eigen::Affine3d> global;
  for (const auto& node : model.nodes)
    global.push_back(node.parent < 0 ? rest_transform(node)
                                     : global[static_cast<std::size_t>(node.parent)] * rest_transform(node));
  return global;
}

const std::vector<std::uint32_t>& finest_meshes(const formats::ModelNode& node) {
  static const std::vector<std::uint32_t> kNone;
  return node.lod_meshes.empty() ? kNone : node.lod_meshes[0];
}

}  // namespace

InstanceMesh model_instance_mesh(GlbWriter& glb, const formats::Model& model) {
  const bool billboard = model.kind == formats::ModelKind::kBillboard;
  const std::vector<int> materials = add_materials(glb, model, billboard);
  const std::vector<Eigen::Affine3d> global = global_transforms(model);
  std::vector<GlbPrimitive> primitives;
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    for (std::uint32_t m : finest_meshes(model.nodes[n])) {
      const formats::ModelMesh& mesh = model.meshes[m];
      primitives.push_back(primitive(model, mesh, global[n], materials[mesh.material]));
      if (billboard)  // the crossed copy, a quarter turn about the model's up axis
        primitives.push_back(
            primitive(model, mesh, Eigen::AngleAxisd(std::acos(0.0), Eigen::Vector3d::UnitZ()) * global[n], materials[mesh.material]));
    }
  InstanceMesh out;
  for (const auto& p : primitives)
    for (const auto& v : p.positions) out.radius_m = std::max(out.radius_m, std::hypot(v[0], v[1], v[2]));
  out.mesh = glb.add_mesh(model.name, primitives);
  return out;
}

std::vector<std::uint8_t> model_glb(const formats::Model& model, const std::string& generator) {
  GlbWriter glb;
  const std::vector<int> materials = add_materials(glb, model, false);
  std::vector<int> nodes, roots;
  for (const auto& node : model.nodes) {
    std::vector<GlbPrimitive> primitives;
    for (std::uint32_t m : finest_meshes(node))
      primitives.push_back(primitive(model, model.meshes[m], Eigen::Affine3d::Identity(), materials[model.meshes[m].material]));
    GlbNode g;
    g.name = node.name;
    const auto t = gltf_of_enu(node.translation_m[0], node.translation_m[1], node.translation_m[2]);
    g.translation = {t[0], t[1], t[2]};
    const auto& q = node.rotation;  // a rotation's axis turns like a vector
    const auto axis = gltf_of_enu(q[0], q[1], q[2]);
    g.rotation = {axis[0], axis[1], axis[2], q[3]};
    g.scale = {node.scale[0], node.scale[2], node.scale[1]};
    if (!primitives.empty()) g.mesh = glb.add_mesh(model.name + "/" + node.name, primitives);
    nodes.push_back(glb.add_node(g));
    if (node.parent < 0)
      roots.push_back(nodes.back());
    else
      glb.add_child(nodes[static_cast<std::size_t>(node.parent)], nodes.back());
  }
  return glb.finish(roots, generator);
}

}  // namespace fvss::pipeline::exporting
