#include "pipeline/model/kitty_hawk.h"

#include <cmath>

#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline {

namespace {

using namespace kitty_hawk;

formats::ModelMaterial material(const char* name, std::array<float, 4> rgba, float specular, float shininess,
                                formats::AlphaMode alpha = formats::AlphaMode::kOpaque, bool double_sided = false) {
  formats::ModelMaterial m;
  m.name = name;
  m.base_color = rgba;
  m.specular = specular;
  m.shininess = shininess;
  m.alpha_mode = alpha;
  m.double_sided = double_sided;
  return m;
}

std::vector<formats::ModelMaterial> materials() {
  std::vector<formats::ModelMaterial> list(kMaterialCount);
  list[kPaintWhite] = material("paint_white", {0.93f, 0.93f, 0.90f, 1}, 0.6f, 40);
  list[kPaintRed] = material("paint_red", {0.75f, 0.08f, 0.08f, 1}, 0.6f, 40);
  list[kGlass] = material("glass", {0.25f, 0.35f, 0.45f, 0.45f}, 0.9f, 90, formats::AlphaMode::kBlend, true);
  list[kTyre] = material("tyre", {0.08f, 0.08f, 0.08f, 1}, 0.1f, 8);
  list[kMetal] = material("metal", {0.62f, 0.63f, 0.65f, 1}, 0.8f, 60);
  list[kBlade] = material("propeller_blade", {0.10f, 0.10f, 0.10f, 1}, 0.3f, 20);
  list[kInterior] = material("interior", {0.20f, 0.20f, 0.22f, 1}, 0.1f, 8);
  return list;
}

}  // namespace

formats::PartMotion hinge_motion(formats::PartChannel channel, std::uint8_t index, const Vec3f& a, const Vec3f& b,
                                 float offset, float gain, float min_rad, float max_rad) {
  formats::PartMotion motion;
  motion.channel = channel;
  motion.channel_index = index;
  motion.kind = formats::MotionKind::kRotation;
  motion.pivot_m = a;
  const Vec3f d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const float length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  motion.axis = {d[0] / length, d[1] / length, d[2] / length};
  motion.offset = offset;
  motion.gain = gain;
  motion.limited = true;
  motion.min = min_rad;
  motion.max = max_rad;
  return motion;
}

std::uint32_t add_part(SourceModel& model, const char* name, std::int32_t parent, SourceMesh mesh,
                       const formats::PartMotion& motion) {
  std::vector<SourceMesh> meshes;
  meshes.push_back(std::move(mesh));
  return add_part(model, name, parent, std::move(meshes), motion);
}

std::uint32_t add_part(SourceModel& model, const char* name, std::int32_t parent, std::vector<SourceMesh> meshes,
                       const formats::PartMotion& motion) {
  SourceNode node;
  node.name = name;
  node.parent = parent;
  node.motion = motion;
  for (SourceMesh& mesh : meshes) {
    if (mesh.indices.empty()) continue;
    node.meshes.push_back(static_cast<std::uint32_t>(model.meshes.size()));
    model.meshes.push_back(std::move(mesh));
  }
  model.nodes.push_back(std::move(node));
  return static_cast<std::uint32_t>(model.nodes.size() - 1);
}

SourceModel make_kitty_hawk() {
  SourceModel model;
  model.name = "Kitty Hawk 500";
  model.materials = materials();
  const std::uint32_t body = add_part(model, "airframe", -1, airframe_meshes(), {});
  add_canopy_and_door(model, body);
  add_wing_surfaces(model, body);
  add_tail_surfaces(model, body);
  add_propeller(model, body);
  add_landing_gear(model, body);
  return model;
}

}  // namespace fvss::pipeline
