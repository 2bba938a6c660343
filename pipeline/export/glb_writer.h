// A binary glTF 2.0 (.glb) writer for the exports: one buffer, meshes of float positions,
// normals and texture coordinates with 32-bit indices, metallic-roughness materials with a
// base colour and an optional PNG texture, a node tree, and instanced nodes
// (EXT_mesh_gpu_instancing: one mesh drawn at many transforms). What it writes follows the
// glTF 2.0 specification's requirements for these parts (accessor min/max on positions, 4-byte
// alignment of buffer views and chunks, targets on vertex and index views, none on instance
// attribute views, unit quaternions), which the Khronos validator checks in the tests.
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
  // EXT_mesh_gpu_instancing accessors (TRANSLATION, ROTATION, SCALE); -1: not instanced.
  std::array<int, 3> instance_accessors{-1, -1, -1};
};

// The transforms of a mesh's instances, in the parent node's space (glTF axes).
struct GlbInstances {
  std::vector<std::array<float, 3>> translations;
  std::vector<std::array<float, 4>> rotations;  // unit quaternions x, y, z, w
  std::vector<std::array<float, 3>> scales;
};

// glTF is y up: a right-handed (east, north, up) position is (east, up, -north) there.
inline std::array<float, 3> gltf_of_enu(double east, double north, double up) {
  return {static_cast<float>(east), static_cast<float>(up), static_cast<float>(-north)};
}

class GlbWriter {
 public:
  int add_image_png(std::vector<std::uint8_t> png, bool repeat);
  int add_material(const GlbMaterial& material);
  // A mesh of one or more primitives; returns its index.
  int add_mesh(const std::string& name, const std::vector<GlbPrimitive>& primitives);
  int add_node(const GlbNode& node);
  // A node drawing `mesh` once per instance (not empty); the file then requires
  // EXT_mesh_gpu_instancing.
  int add_instanced_node(const std::string& name, int mesh, const GlbInstances& instances);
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
  bool instanced_ = false;
};

// PNG bytes of an RGBA8 image (rows bottom-up as the formats store them; PNG's go top-down).
std::vector<std::uint8_t> png_bytes(const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height);

}  // namespace fvss::pipeline::exporting
