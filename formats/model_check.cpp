// check_model: the structural rules of a Model (formats/model_codec.h).
#include <cmath>
#include <string>

#include "formats/model_codec.h"

namespace fvss::formats {

namespace {

template <std::size_t N>
bool finite(const std::array<float, N>& values) {
  for (float v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

template <std::size_t N>
bool unit_length(const std::array<float, N>& values) {
  double sum = 0;
  for (float v : values) sum += double{v} * v;
  return std::abs(std::sqrt(sum) - 1.0) <= 1e-3;
}

Status check_name(const std::string& name, const std::string& what) {
  if (name.size() > kMaxModelNameBytes)
    return Error{what + " name is " + std::to_string(name.size()) + " bytes (at most " +
                 std::to_string(kMaxModelNameBytes) + ")"};
  return Ok{};
}

Status check_materials_and_textures(const Model& model) {
  if (model.materials.size() > kMaxModelMaterials || model.textures.size() > kMaxModelTextures)
    return Error{"model has too many materials or textures"};
  for (std::size_t i = 0; i < model.textures.size(); ++i) {
    const ModelTexture& t = model.textures[i];
    if (Status s = check_name(t.name, "texture " + std::to_string(i)); !s) return s;
    if (t.width == 0 || t.height == 0 || t.width > kMaxModelTextureExtent || t.height > kMaxModelTextureExtent)
      return Error{"texture " + std::to_string(i) + " extent " + std::to_string(t.width) + " x " +
                   std::to_string(t.height) + " is out of range"};
    if (t.rgba.size() != std::size_t{t.width} * t.height * 4)
      return Error{"texture " + std::to_string(i) + " holds " + std::to_string(t.rgba.size()) + " bytes, not " +
                   std::to_string(std::size_t{t.width} * t.height * 4)};
  }
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const ModelMaterial& m = model.materials[i];
    const std::string what = "material " + std::to_string(i);
    if (Status s = check_name(m.name, what); !s) return s;
    if (!finite(m.base_color) || !finite(m.emissive) || !std::isfinite(m.specular) || !std::isfinite(m.shininess))
      return Error{what + " is not finite"};
    if (m.texture < -1 || m.texture >= static_cast<std::int64_t>(model.textures.size()))
      return Error{what + " names texture " + std::to_string(m.texture) + " of " +
                   std::to_string(model.textures.size())};
    if (m.alpha_mode != AlphaMode::kOpaque && m.alpha_mode != AlphaMode::kMask && m.alpha_mode != AlphaMode::kBlend)
      return Error{what + " has an unknown alpha mode"};
  }
  return Ok{};
}

Status check_mesh(const Model& model, std::size_t index) {
  const ModelMesh& mesh = model.meshes[index];
  const std::string what = "mesh " + std::to_string(index);
  if (mesh.material >= model.materials.size())
    return Error{what + " names material " + std::to_string(mesh.material) + " of " +
                 std::to_string(model.materials.size())};
  if (!finite(mesh.position_offset_m) || !finite(mesh.position_step_m) || !finite(mesh.uv_offset) ||
      !finite(mesh.uv_step))
    return Error{what + " quantisation is not finite"};
  for (float step : mesh.position_step_m)
    if (!(step > 0)) return Error{what + " position step is not positive"};
  for (float step : mesh.uv_step)
    if (!(step > 0)) return Error{what + " texture coordinate step is not positive"};
  if (mesh.vertices.size() > kMaxMeshVertices || mesh.indices.size() > kMaxMeshIndices)
    return Error{what + " has too many vertices or indices"};
  if (mesh.indices.size() % 3 != 0) return Error{what + " holds a partial triangle"};
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.vertices.size())
      return Error{what + " index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                   " is out of range of its " + std::to_string(mesh.vertices.size()) + " vertices"};
  return Ok{};
}

Status check_motion(const PartMotion& m, const std::string& what) {
  if (static_cast<int>(m.channel) >= kPartChannelCount) return Error{what + " has an unknown channel"};
  if (m.kind != MotionKind::kRotation && m.kind != MotionKind::kTranslation)
    return Error{what + " has an unknown motion kind"};
  if (m.channel == PartChannel::kNone) return Ok{};
  if (!finite(m.pivot_m) || !finite(m.axis) || !std::isfinite(m.offset) || !std::isfinite(m.gain) ||
      !std::isfinite(m.min) || !std::isfinite(m.max))
    return Error{what + " motion is not finite"};
  if (!unit_length(m.axis)) return Error{what + " motion axis is not a unit vector"};
  if (m.limited && !(m.min <= m.max)) return Error{what + " motion range is not ordered"};
  return Ok{};
}

Status check_node(const Model& model, std::size_t index) {
  const ModelNode& node = model.nodes[index];
  const std::string what = "node " + std::to_string(index) + " '" + node.name.substr(0, 64) + "'";
  if (Status s = check_name(node.name, "node " + std::to_string(index)); !s) return s;
  if (node.parent < -1 || node.parent >= static_cast<std::int64_t>(index))
    return Error{what + " has parent " + std::to_string(node.parent) + ", not an earlier node"};
  if (!finite(node.translation_m) || !finite(node.rotation) || !finite(node.scale))
    return Error{what + " transform is not finite"};
  if (!unit_length(node.rotation)) return Error{what + " rotation is not a unit quaternion"};
  if (node.lod_meshes.size() != model.lods.size())
    return Error{what + " has " + std::to_string(node.lod_meshes.size()) + " mesh lists for " +
                 std::to_string(model.lods.size()) + " levels of detail"};
  for (const auto& meshes : node.lod_meshes)
    for (std::uint32_t mesh : meshes)
      if (mesh >= model.meshes.size())
        return Error{what + " names mesh " + std::to_string(mesh) + " of " + std::to_string(model.meshes.size())};
  return check_motion(node.motion, what);
}

}  // namespace

Status check_model(const Model& model) {
  if (Status s = check_name(model.name, "model"); !s) return s;
  if (model.kind != ModelKind::kObject && model.kind != ModelKind::kBillboard)
    return Error{"model kind " + std::to_string(static_cast<int>(model.kind)) + " is unknown"};
  if (model.lods.empty() || model.lods.size() > kMaxModelLods)
    return Error{"model has " + std::to_string(model.lods.size()) + " levels of detail (1.." +
                 std::to_string(kMaxModelLods) + " allowed)"};
  for (std::size_t l = 0; l < model.lods.size(); ++l) {
    const ModelLod& lod = model.lods[l];
    if (!(std::isfinite(lod.switch_out_m) && lod.switch_out_m > 0) || !(std::isfinite(lod.error_m) && lod.error_m >= 0))
      return Error{"level of detail " + std::to_string(l) + " has a bad switch distance or error"};
    if (l > 0 && !(lod.switch_out_m > model.lods[l - 1].switch_out_m))
      return Error{"level of detail " + std::to_string(l) + " switch distance does not increase"};
  }
  if (Status s = check_materials_and_textures(model); !s) return s;
  if (model.meshes.size() > kMaxModelMeshes) return Error{"model has too many meshes"};
  for (std::size_t i = 0; i < model.meshes.size(); ++i)
    if (Status s = check_mesh(model, i); !s) return s;
  if (model.nodes.empty() || model.nodes.size() > kMaxModelNodes)
    return Error{"model has " + std::to_string(model.nodes.size()) + " nodes (1.." + std::to_string(kMaxModelNodes) +
                 " allowed)"};
  if (model.kind == ModelKind::kBillboard && model.nodes.size() != 1) return Error{"a billboard model has one node"};
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (Status s = check_node(model, i); !s) return s;
  return Ok{};
}

std::array<float, 3> vertex_position(const ModelMesh& mesh, const ModelVertex& vertex) {
  std::array<float, 3> p;
  for (int a = 0; a < 3; ++a) p[a] = mesh.position_offset_m[a] + vertex.position_q[a] * mesh.position_step_m[a];
  return p;
}

std::array<float, 2> vertex_uv(const ModelMesh& mesh, const ModelVertex& vertex) {
  return {mesh.uv_offset[0] + vertex.uv_q[0] * mesh.uv_step[0], mesh.uv_offset[1] + vertex.uv_q[1] * mesh.uv_step[1]};
}

}  // namespace fvss::formats
