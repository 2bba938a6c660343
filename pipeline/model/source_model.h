// A model as the pipeline edits it, before quantisation and optimisation: float vertices,
// triangle lists, a node hierarchy with the parts' motions. Importers (assimp, the parametric
// aircraft, the culture generators) produce it; model_optimiser.h turns it into a
// formats::Model and measures every step.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/model.h"

namespace fvss::pipeline {

using Vec3f = std::array<float, 3>;

struct SourceVertex {
  Vec3f position{};  // metres, in the node's frame
  Vec3f normal{0, 0, 1};
  std::array<float, 2> uv{};

  bool operator==(const SourceVertex&) const = default;
};

struct SourceMesh {
  std::uint32_t material = 0;
  std::vector<SourceVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise front faces
};

struct SourceNode {
  std::string name;
  std::int32_t parent = -1;  // an earlier node, -1 for a root
  Vec3f translation_m{};
  std::array<float, 4> rotation{0, 0, 0, 1};  // unit quaternion x, y, z, w
  Vec3f scale{1, 1, 1};
  std::vector<std::uint32_t> meshes;  // indices into SourceModel::meshes
  formats::PartMotion motion;
};

struct SourceModel {
  std::string name;
  formats::ModelKind kind = formats::ModelKind::kObject;
  std::vector<formats::ModelMaterial> materials;
  std::vector<formats::ModelTexture> textures;
  std::vector<SourceMesh> meshes;
  std::vector<SourceNode> nodes;

  std::size_t triangle_count() const;
  std::size_t vertex_count() const;
};

}  // namespace fvss::pipeline
