#include "pipeline/model/generated_parts.h"

#include <cmath>
#include <utility>

namespace fvss::pipeline {

formats::ModelMaterial material(const char* name, std::array<float, 4> rgba, float specular, float shininess,
                                formats::AlphaMode alpha, bool double_sided) {
  formats::ModelMaterial m;
  m.name = name;
  m.base_color = rgba;
  m.specular = specular;
  m.shininess = shininess;
  m.alpha_mode = alpha;
  m.double_sided = double_sided;
  return m;
}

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

}  // namespace fvss::pipeline
