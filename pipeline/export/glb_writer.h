// A binary glTF 2.0 (.glb) writer for the export: one buffer, meshes of float positions,
// normals and texture coordinates with 32-bit indices, metallic-roughness materials with a
// base colour and an optional PNG texture, and a node tree. What it writes follows the glTF
// 2.0 specification's requirements for these parts (accessor min/max on positions, 4-byte
// alignment of buffer views and chunks, targets on vertex and index views).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fvss::pipeline::exporting {

struct GlbPrimitive {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<float, 3>> normals;
  std::vector<std::array<float, 2>> uvs;  // empty: none
  std::vector<std::uint32_t> indices;
  int material = 0;
};

struct GlbMaterial {
  std::string name;
  std::array<float, 4> base_color{1, 1, 1, 1};
  int texture = -1;  // index into the images
  std::string alpha_mode = "OPAQUE";  // OPAQUE, MASK, BLEND
  bool double_sided = false;
};

struct GlbNode {
  std::string name;
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 4> rotation{0, 0, 0, 1};
  std::array<double, 3> scale{1, 1, 1};
  int mesh = -1;
  std::vector<int> children;
};

class GlbWriter {
 public:
  int add_image_png(std::vector<std::uint8_t> png, bool repeat);
  int add_material(const GlbMaterial& material);
  // A mesh of one or more primitives; returns its index.
  int add_mesh(const std::string& name, const std::vector<GlbPrimitive>& primitives);
  int add_node(const GlbNode& node);
  void add_child(int parent, int child);
  // The file; `roots` are the scene's root nodes.
  std::vector<std::uint8_t> finish(const std::vector<int>& roots, const std::string& generator);

  std::size_t mesh_count() const { return meshes_.size(); }

 private:
  int add_view(const void* data, std::size_t bytes, int target);
  int add_accessor(int view, int component_type, std::size_t count, const std::string& type,
                   const std::optional<std::array<float, 3>>& min, const std::optional<std::array<float, 3>>& max);

  std::vector<std::uint8_t> binary_;
  std::vector<std::string> views_, accessors_, images_, textures_, samplers_, materials_, meshes_;
  std::vector<GlbNode> nodes_;
};

}  // namespace fvss::pipeline::exporting
