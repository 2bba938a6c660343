#include "pipeline/model/kitty_hawk.h"

#include <cmath>

#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline {

namespace {

using namespace kitty_hawk;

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
