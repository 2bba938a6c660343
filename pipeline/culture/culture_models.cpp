#include "pipeline/culture/culture_models.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline {

namespace {

const std::vector<CultureModelInfo> kCatalogue = {
    {CultureModelId::kHouse, "models/house.fvm", formats::CultureKind::kBuilding, 10, 8, 8},
    {CultureModelId::kApartmentBlock, "models/apartment_block.fvm", formats::CultureKind::kBuilding, 36, 14, 24},
    {CultureModelId::kTower, "models/tower.fvm", formats::CultureKind::kBuilding, 26, 26, 72},
    {CultureModelId::kWarehouse, "models/warehouse.fvm", formats::CultureKind::kBuilding, 40, 24, 9},
    {CultureModelId::kBroadleafTree, "models/tree_broadleaf.fvm", formats::CultureKind::kTree, 8, 8, 11},
    {CultureModelId::kConiferTree, "models/tree_conifer.fvm", formats::CultureKind::kTree, 5, 5, 14},
};

using Rgba = std::array<std::uint8_t, 4>;

// A facade tile of one storey and one bay (3 m x 3 m): wall with a window.
formats::ModelTexture facade(const char* name, Rgba wall, Rgba glass) {
  formats::ModelTexture t;
  t.name = name;
  t.width = t.height = 32;
  for (std::uint32_t y = 0; y < 32; ++y)
    for (std::uint32_t x = 0; x < 32; ++x) {
      const bool window = x >= 8 && x < 24 && y >= 9 && y < 25;
      const Rgba& c = window ? glass : wall;
      t.rgba.insert(t.rgba.end(), c.begin(), c.end());
    }
  return t;
}

// A tree's silhouette: a crown (an ellipse for broadleaf, a triangle for conifers) with leafy
// noise, and a trunk; transparent outside.
formats::ModelTexture tree_texture(bool conifer) {
  formats::ModelTexture t;
  t.name = conifer ? "conifer" : "broadleaf";
  t.width = 64;
  t.height = 128;
  t.repeat = false;
  for (std::uint32_t y = 0; y < t.height; ++y)
    for (std::uint32_t x = 0; x < t.width; ++x) {
      const double u = (x + 0.5) / t.width - 0.5, v = (y + 0.5) / t.height;  // v from the base up
      const std::uint32_t h = (x * 73856093u) ^ (y * 19349663u);
      const double leaf = ((h >> 8) % 100) / 100.0;
      bool crown, trunk = std::abs(u) < 0.05 && v < 0.35;
      if (conifer) {
        crown = v > 0.12 && std::abs(u) < 0.5 * (1 - (v - 0.12) / 0.88) - 0.02 * leaf;
      } else {
        const double du = u / 0.48, dv = (v - 0.60) / 0.40;
        crown = du * du + dv * dv < 1 - 0.12 * leaf;
      }
      // Transparent texels keep the crown's colour: mip levels average them in, and black
      // would darken distant trees into dark discs.
      Rgba c = conifer ? Rgba{30, 82, 42, 0} : Rgba{62, 112, 40, 0};
      if (crown) {
        const double shade = 0.75 + 0.25 * leaf + 0.15 * v;
        c = conifer ? Rgba{static_cast<std::uint8_t>(30 * shade), static_cast<std::uint8_t>(82 * shade),
                           static_cast<std::uint8_t>(42 * shade), 255}
                    : Rgba{static_cast<std::uint8_t>(62 * shade), static_cast<std::uint8_t>(112 * shade),
                           static_cast<std::uint8_t>(40 * shade), 255};
      } else if (trunk) {
        c = {92, 64, 42, 255};
      }
      t.rgba.insert(t.rgba.end(), c.begin(), c.end());
    }
  return t;
}

formats::ModelMaterial material(const char* name, std::array<float, 4> colour, int texture,
                                formats::AlphaMode alpha = formats::AlphaMode::kOpaque) {
  formats::ModelMaterial m;
  m.name = name;
  m.base_color = colour;
  m.texture = texture;
  m.alpha_mode = alpha;
  m.double_sided = alpha == formats::AlphaMode::kMask;
  return m;
}

// Texture coordinates of the shape builder are metres: one facade tile per 3 m.
void uv_per_storey(SourceMesh& mesh) {
  for (auto& v : mesh.vertices) v.uv = {v.uv[0] / 3.f, v.uv[1] / 3.f};
}

SourceModel building(const CultureModelInfo& info, Rgba wall, Rgba glass, std::array<float, 4> roof_colour,
                     bool gable) {
  SourceModel model;
  model.name = std::string(info.path).substr(7, std::string(info.path).size() - 11);
  model.textures.push_back(facade("facade", wall, glass));
  model.materials.push_back(material("walls", {1, 1, 1, 1}, 0));
  model.materials.push_back(material("roof", roof_colour, -1));
  const float hx = info.length_m / 2, hy = info.width_m / 2;
  const float eaves = gable ? info.height_m * 0.62f : info.height_m;
  SourceMesh walls, roof;
  walls.material = 0;
  roof.material = 1;
  // Walls from 1 m below ground: instances on a slope never show a gap under the wall.
  shapes::prism(walls, {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, -1.f, eaves, false);
  uv_per_storey(walls);
  if (gable)
    shapes::gable_roof(roof, -hx - 0.4f, hx + 0.4f, -hy - 0.4f, hy + 0.4f, eaves, info.height_m);
  else
    shapes::box(roof, {-hx, -hy, eaves - 0.05f}, {hx, hy, eaves + 0.6f});
  model.meshes = {std::move(walls), std::move(roof)};
  SourceNode node;
  node.name = model.name;
  node.meshes = {0, 1};
  model.nodes.push_back(node);
  return model;
}

SourceModel tree(const CultureModelInfo& info, bool conifer) {
  SourceModel model;
  model.name = conifer ? "tree_conifer" : "tree_broadleaf";
  model.kind = formats::ModelKind::kBillboard;
  model.textures.push_back(tree_texture(conifer));
  model.materials.push_back(material("foliage", {1, 1, 1, 1}, 0, formats::AlphaMode::kMask));
  SourceMesh quad;
  const float hw = info.length_m / 2, h = info.height_m;
  // Lit as if from above (normal up): a billboard's own facing says nothing about its light.
  quad.vertices = {{{-hw, 0, 0}, {0, 0, 1}, {0, 0}}, {{hw, 0, 0}, {0, 0, 1}, {1, 0}},
                   {{hw, 0, h}, {0, 0, 1}, {1, 1}}, {{-hw, 0, h}, {0, 0, 1}, {0, 1}}};
  quad.indices = {0, 1, 2, 0, 2, 3};  // faces -y, the billboard's normal
  model.meshes.push_back(std::move(quad));
  SourceNode node;
  node.name = model.name;
  node.meshes = {0};
  model.nodes.push_back(node);
  return model;
}

}  // namespace

const std::vector<CultureModelInfo>& culture_model_catalogue() { return kCatalogue; }

const CultureModelInfo& culture_model_info(CultureModelId id) {
  for (const auto& info : kCatalogue)
    if (info.id == id) return info;
  assert(!"every id is in the catalogue");
  return kCatalogue.front();
}

SourceModel make_culture_model(CultureModelId id) {
  const CultureModelInfo& info = culture_model_info(id);
  switch (id) {
    case CultureModelId::kHouse: return building(info, {214, 200, 176, 255}, {70, 84, 100, 255}, {0.62f, 0.24f, 0.18f, 1}, true);
    case CultureModelId::kApartmentBlock:
      return building(info, {196, 190, 182, 255}, {60, 72, 90, 255}, {0.45f, 0.45f, 0.46f, 1}, false);
    case CultureModelId::kTower: return building(info, {150, 170, 190, 255}, {40, 70, 110, 255}, {0.35f, 0.37f, 0.40f, 1}, false);
    case CultureModelId::kWarehouse:
      return building(info, {170, 172, 168, 255}, {150, 152, 150, 255}, {0.55f, 0.56f, 0.58f, 1}, false);
    case CultureModelId::kBroadleafTree: return tree(info, false);
    case CultureModelId::kConiferTree: return tree(info, true);
    case CultureModelId::kCount: break;
  }
  assert(!"every id has a model");
  return {};
}

}  // namespace fvss::pipeline
