#include "tests/formats/visual_fixtures.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "formats/bc1.h"
#include "formats/model_codec.h"

namespace fvss::test {

using namespace formats;

namespace {

std::vector<std::uint8_t> pattern(std::size_t size, std::uint8_t seed) {
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(seed + 37 * i + (i >> 3));
  return bytes;
}

ModelVertex vertex(std::uint16_t x, std::uint16_t y, std::uint16_t z, std::int8_t nx, std::int8_t ny,
                   std::uint16_t s, std::uint16_t t) {
  return {{x, y, z}, {nx, ny}, {s, t}};
}

}  // namespace

TileTexture golden_texture() {
  TileTexture texture;
  texture.origin = TextureOrigin::kBakedFromElevation;
  texture.width = 8;
  texture.height = 8;
  texture.texel_origin_x_m = 0;
  texture.texel_origin_y_m = 0;
  texture.texel_size_m = 30.5;
  texture.levels = {pattern(32, 1), pattern(8, 2), pattern(8, 3), pattern(8, 4)};
  return texture;
}

TileCulture golden_culture() {
  TileCulture culture;
  culture.models = {{"models/house_a.fvm", CultureKind::kBuilding, 4000.f},
                    {"models/tree_broadleaf.fvm", CultureKind::kTree, 2500.f}};
  culture.instances = {{0, {120.5f, 300.25f, 48.f}, 0.5f, {1.f, 1.5f, 2.f}},
                       {1, {10.f, 20.f, 45.5f}, 0.f, {1.f, 1.f, 1.25f}},
                       {1, {11.f, 24.f, 45.75f}, 1.f, {0.9f, 0.9f, 0.9f}}};
  return culture;
}

Model golden_model() {
  Model model;
  model.name = "golden";
  model.lods = {{200.f, 0.f}, {2000.f, 0.05f}};
  model.textures = {{"checker", 2, 2, true, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128}}};
  model.materials = {{"body", {0.9f, 0.9f, 0.85f, 1.f}, {0, 0, 0}, 0.5f, 32.f, 0, AlphaMode::kOpaque, false},
                     {"blade", {0.1f, 0.1f, 0.1f, 1.f}, {0, 0, 0}, 0.f, 0.f, -1, AlphaMode::kMask, true}};
  ModelMesh box;
  box.material = 0;
  box.position_offset_m = {-1.f, -0.5f, 0.f};
  box.position_step_m = {0.001f, 0.001f, 0.002f};
  box.vertices = {vertex(0, 0, 0, 0, 0, 0, 0), vertex(2000, 0, 0, 10, -3, 65535, 0),
                  vertex(2000, 1000, 0, -5, 7, 65535, 65535), vertex(0, 1000, 500, 0, 127, 0, 65535)};
  box.indices = {0, 1, 2, 0, 2, 3};
  ModelMesh blade;
  blade.material = 1;
  blade.position_offset_m = {0.f, -1.f, -0.1f};
  blade.position_step_m = {0.0001f, 0.0001f, 0.0001f};
  blade.vertices = {vertex(0, 0, 0, 127, 0, 0, 0), vertex(0, 20000, 1000, 127, 0, 0, 0),
                    vertex(0, 20000, 2000, 127, 0, 0, 0)};
  blade.indices = {0, 1, 2};
  model.meshes = {box, blade};
  ModelNode body;
  body.name = "fuselage";
  body.lod_meshes = {{0}, {0}};
  ModelNode propeller;
  propeller.name = "propeller";
  propeller.parent = 0;
  propeller.translation_m = {2.f, 0.f, 0.5f};
  propeller.rotation = {0.f, 0.f, 0.f, 1.f};
  propeller.lod_meshes = {{1}, {}};
  propeller.motion = {PartChannel::kPropeller, 0, MotionKind::kRotation, {0, 0, 0}, {1, 0, 0}, 0.f, 1.f, false, 0, 0};
  model.nodes = {body, propeller};
  return model;
}

TileTexture random_texture(std::mt19937& rng) {
  TileTexture texture;
  texture.origin = rng() % 2 ? TextureOrigin::kDrapedImagery : TextureOrigin::kBakedFromElevation;
  texture.width = 4u << (rng() % 5);
  texture.height = 4u << (rng() % 5);
  texture.texel_origin_x_m = std::uniform_real_distribution<double>(-10, 10)(rng);
  texture.texel_origin_y_m = std::uniform_real_distribution<double>(-10, 10)(rng);
  texture.texel_size_m = std::uniform_real_distribution<double>(0.1, 500)(rng);
  const bool uniform = rng() % 3 == 0;  // compressible, as sea and plains are
  const int levels = std::bit_width(std::max(texture.width, texture.height));
  for (int k = 0; k < levels; ++k) {
    std::vector<std::uint8_t> level(bc1_level_bytes(mip_extent(texture.width, k), mip_extent(texture.height, k)));
    for (std::size_t i = 0; i < level.size(); ++i)
      level[i] = uniform ? static_cast<std::uint8_t>(i % 8 * 31) : static_cast<std::uint8_t>(rng());
    texture.levels.push_back(std::move(level));
  }
  return texture;
}

TileCulture random_culture(std::mt19937& rng) {
  TileCulture culture;
  const int models = 1 + static_cast<int>(rng() % 4);
  for (int m = 0; m < models; ++m)
    culture.models.push_back({"models/m" + std::to_string(m) + ".fvm", m % 2 ? CultureKind::kTree : CultureKind::kBuilding,
                              std::uniform_real_distribution<float>(100, 9000)(rng)});
  std::uniform_real_distribution<float> coord(0, 7680), height(-50, 3000), unit(0.2f, 3.f);
  const int count = static_cast<int>(rng() % 300);
  for (int i = 0; i < count; ++i)
    culture.instances.push_back({static_cast<std::uint16_t>(rng() % models),
                                 {coord(rng), coord(rng), height(rng)},
                                 std::uniform_real_distribution<float>(-3.2f, 3.2f)(rng),
                                 {unit(rng), unit(rng), unit(rng)}});
  return culture;
}

Model random_model(std::mt19937& rng) {
  Model model;
  model.name = "random";
  model.kind = ModelKind::kObject;
  const int lods = 1 + static_cast<int>(rng() % 3);
  for (int l = 0; l < lods; ++l) model.lods.push_back({100.f * (l + 1), 0.01f * l});
  model.materials.push_back({"m", {1, 1, 1, 1}, {0, 0, 0}, 0, 0, -1, AlphaMode::kOpaque, false});
  const int meshes = 1 + static_cast<int>(rng() % 4);
  for (int m = 0; m < meshes; ++m) {
    ModelMesh mesh;
    const int vertices = 3 + static_cast<int>(rng() % 200);
    for (int v = 0; v < vertices; ++v)
      mesh.vertices.push_back(vertex(static_cast<std::uint16_t>(rng()), static_cast<std::uint16_t>(rng()),
                                     static_cast<std::uint16_t>(rng()), static_cast<std::int8_t>(rng()),
                                     static_cast<std::int8_t>(rng()), static_cast<std::uint16_t>(rng()),
                                     static_cast<std::uint16_t>(rng())));
    const int triangles = static_cast<int>(rng() % 300);
    for (int i = 0; i < 3 * triangles; ++i) mesh.indices.push_back(rng() % vertices);
    mesh.position_step_m = {0.001f, 0.002f, 0.003f};
    model.meshes.push_back(std::move(mesh));
  }
  const int nodes = 1 + static_cast<int>(rng() % 6);
  for (int n = 0; n < nodes; ++n) {
    ModelNode node;
    node.name = "node" + std::to_string(n);
    node.parent = n == 0 ? -1 : static_cast<std::int32_t>(rng() % n);
    node.translation_m = {1.f * n, 0.5f, -0.25f};
    const float half = std::uniform_real_distribution<float>(0, 3.14159f)(rng);
    node.rotation = {0.f, 0.f, std::sin(half), std::cos(half)};
    for (int l = 0; l < lods; ++l) node.lod_meshes.push_back({static_cast<std::uint32_t>(rng() % meshes)});
    if (rng() % 2)
      node.motion = {static_cast<PartChannel>(1 + rng() % 7), static_cast<std::uint8_t>(rng() % 3),
                     MotionKind::kRotation, {0.1f, 0.2f, 0.3f}, {0, 1, 0}, 0.1f, -1.f, true, -0.5f, 0.5f};
    model.nodes.push_back(std::move(node));
  }
  return model;
}

}  // namespace fvss::test
