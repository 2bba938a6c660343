#include "pipeline/model/f16.h"

#include <cmath>
#include <numbers>

#include "pipeline/model/generated_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180;
enum Material : std::uint32_t { kGrey, kDarkGrey, kGlass, kMetal, kRadome, kWhite, kMaterialCount };

// Two-tone air superiority grey, a gold-tinted canopy, a bare metal nozzle.
std::vector<formats::ModelMaterial> materials() {
  std::vector<formats::ModelMaterial> list(kMaterialCount);
  list[kGrey] = material("paint_grey", {0.56f, 0.59f, 0.62f, 1}, 0.4f, 30);
  list[kDarkGrey] = material("paint_dark_grey", {0.36f, 0.38f, 0.41f, 1}, 0.4f, 30);
  list[kGlass] = material("canopy", {0.45f, 0.40f, 0.22f, 0.55f}, 0.9f, 90, formats::AlphaMode::kBlend, true);
  list[kMetal] = material("nozzle", {0.42f, 0.40f, 0.38f, 1}, 0.8f, 60);
  list[kRadome] = material("radome", {0.48f, 0.50f, 0.53f, 1}, 0.3f, 20);
  list[kWhite] = material("launcher", {0.85f, 0.85f, 0.83f, 1}, 0.5f, 40);
  return list;
}

struct Station {
  float x, a, b, cz, n;  // station, half-width, half-height, centre height, superellipse exponent
};

SourceMesh lofted(const std::vector<Station>& stations, std::uint32_t mat, int around = 32) {
  SourceMesh mesh;
  mesh.material = mat;
  std::vector<shapes::Section> sections;
  for (const Station& s : stations) sections.push_back({s.x, shapes::superellipse(0, s.cz, s.a, s.b, s.n, around)});
  shapes::loft(mesh, sections, true);
  return mesh;
}

// Wing: theoretical root chord 5.04 m on the centreline, tip chord 1.14 m at 4.725 m, leading
// edge swept 40 degrees; the root leading edge at x = 2.44 m puts 25 % of the mean aerodynamic
// chord (3.50 m at 1.87 m out) on the origin. Flaperons behind 76 % of the chord.
constexpr float kRootChord = 5.04f, kTipChord = 1.14f, kHalfSpan = 4.725f, kRootLeadingX = 2.44f;
constexpr float kSweep = 40 * kDeg, kWingZ = -0.05f, kHinge = 0.76f;
constexpr float kWingRootY = 0.82f, kFlaperonInner = 1.0f, kFlaperonOuter = 3.7f;

shapes::WingStation wing_station(float y) {
  const float f = std::abs(y) / kHalfSpan;
  return {{kRootLeadingX - std::abs(y) * std::tan(kSweep), y, kWingZ}, kRootChord + f * (kTipChord - kRootChord)};
}

SourceMesh wing_piece(float y0, float y1, float c0, float c1, std::uint32_t mat, float thickness = 0.04f) {
  SourceMesh mesh;
  mesh.material = mat;
  shapes::lifting_surface(mesh, {wing_station(y0), wing_station(y1)}, thickness, c0, c1, false);
  return mesh;
}

Vec3f hinge_at(float y) {
  const shapes::WingStation s = wing_station(y);
  return {s.leading_edge[0] - kHinge * s.chord, s.leading_edge[1], s.leading_edge[2]};
}

// Horizontal tails: 5.58 m span overall, 10 degrees of anhedral, pivoting about x = -5.2 m.
constexpr float kTailRootY = 0.95f, kTailTipY = 2.79f, kTailPivotX = -5.2f, kTailZ = -0.05f;

shapes::WingStation tail_station(float y) {
  const float f = (std::abs(y) - kTailRootY) / (kTailTipY - kTailRootY);
  const float z = kTailZ - (std::abs(y) - kTailRootY) * std::tan(10 * kDeg);
  return {{-4.2f - f * 1.55f, y, z}, 2.3f + f * (0.85f - 2.3f)};
}

SourceMesh tail_piece(float y0, float y1) {
  SourceMesh mesh;
  mesh.material = kGrey;
  shapes::lifting_surface(mesh, {tail_station(y0), tail_station(y1)}, 0.05f, 0, 1, false);
  return mesh;
}

// Fin: from the spine at z = 0.65 m to 3.1 m, rudder behind 72 %.
constexpr float kFinRootZ = 0.55f, kFinTopZ = 3.1f, kRudderHinge = 0.72f;

shapes::WingStation fin_station(float z) {
  const float f = (z - kFinRootZ) / (kFinTopZ - kFinRootZ);
  return {{-3.2f - f * 2.35f, 0, z}, 3.6f + f * (1.25f - 3.6f)};
}

SourceMesh fin_piece(float c0, float c1, std::uint32_t mat) {
  SourceMesh mesh;
  mesh.material = mat;
  shapes::lifting_surface(mesh, {fin_station(kFinRootZ - 0.1f), fin_station(kFinTopZ)}, 0.05f, c0, c1, true);
  return mesh;
}

Vec3f fin_chord_point(float z, float fraction) {
  const shapes::WingStation s = fin_station(z);
  return {s.leading_edge[0] - fraction * s.chord, 0, z};
}

std::vector<SourceMesh> airframe() {
  std::vector<SourceMesh> meshes;
  // Fuselage from the radome's tip (x = 8.30 m) to the nozzle's lip (-6.76 m): a blended body,
  // widest at the wing root where the strakes join it.
  meshes.push_back(lofted({{8.30f, 0.02f, 0.02f, 0.05f, 2.0f}, {7.60f, 0.28f, 0.28f, 0.05f, 2.0f},
                           {6.70f, 0.42f, 0.45f, 0.08f, 2.0f}}, kRadome));
  meshes.push_back(lofted({{6.70f, 0.42f, 0.45f, 0.08f, 2.0f}, {5.40f, 0.55f, 0.60f, 0.12f, 2.2f},
                           {3.80f, 0.70f, 0.66f, 0.10f, 2.6f}, {2.20f, 0.84f, 0.66f, 0.02f, 3.0f},
                           {0.00f, 0.86f, 0.66f, 0.00f, 3.0f}, {-2.20f, 0.82f, 0.64f, 0.02f, 2.8f},
                           {-4.30f, 0.66f, 0.60f, 0.08f, 2.4f}, {-5.90f, 0.56f, 0.56f, 0.10f, 2.0f}}, kGrey));
  // The chin intake under the forward fuselage, a darker duct.
  meshes.push_back(lofted({{3.60f, 0.52f, 0.34f, -0.78f, 3.2f}, {2.40f, 0.55f, 0.38f, -0.72f, 3.2f},
                           {0.20f, 0.50f, 0.32f, -0.60f, 3.0f}, {-1.40f, 0.30f, 0.15f, -0.45f, 2.5f}}, kDarkGrey));
  // Strakes (leading-edge root extensions) from the canopy to the wing root.
  for (float side : {1.f, -1.f}) {
    SourceMesh strake;
    strake.material = kGrey;
    shapes::lifting_surface(strake, {{{5.4f, side * 0.62f, 0.0f}, 3.4f}, {{2.6f, side * 1.05f, kWingZ}, 0.7f}}, 0.03f, 0, 1,
                            false);
    meshes.push_back(std::move(strake));
  }
  // Fixed wing: the box ahead of the flaperons, the root and tip behind them; tip launchers.
  for (float side : {1.f, -1.f}) {
    meshes.push_back(wing_piece(side * kWingRootY, side * kHalfSpan, 0, kHinge, kGrey));
    meshes.push_back(wing_piece(side * kWingRootY, side * kFlaperonInner, kHinge, 1, kGrey));
    meshes.push_back(wing_piece(side * kFlaperonOuter, side * kHalfSpan, kHinge, 1, kGrey));
    SourceMesh launcher;
    launcher.material = kWhite;
    const float y = side * (kHalfSpan + 0.09f);
    shapes::cylinder(launcher, {-1.2f, y, kWingZ}, {1.9f, y, kWingZ}, 0.07f, 10);
    meshes.push_back(std::move(launcher));
  }
  // Nozzle.
  SourceMesh nozzle;
  nozzle.material = kMetal;
  shapes::revolve_x(nozzle, {{-5.80f, 0.56f}, {-6.30f, 0.54f}, {-6.76f, 0.47f}, {-6.76f, 0.0f}}, 24, {0, 0, 0.10f});
  meshes.push_back(std::move(nozzle));
  meshes.push_back(fin_piece(0, kRudderHinge, kGrey));
  return meshes;
}

}  // namespace

SourceModel make_f16() {
  SourceModel model;
  model.name = "F-16";
  model.materials = materials();
  const std::uint32_t body = add_part(model, "airframe", -1, airframe(), {});
  const auto p = static_cast<std::int32_t>(body);
  // Canopy: a bubble over the cockpit.
  std::vector<SourceMesh> canopy;
  canopy.push_back(lofted({{5.90f, 0.05f, 0.05f, 0.62f, 2.0f}, {5.20f, 0.36f, 0.36f, 0.62f, 2.0f},
                           {4.20f, 0.44f, 0.50f, 0.66f, 2.0f}, {3.10f, 0.40f, 0.44f, 0.62f, 2.0f},
                           {2.30f, 0.10f, 0.12f, 0.58f, 2.0f}}, kGlass, 24));
  add_part(model, "canopy", p, std::move(canopy), {});
  // Flaperons: hinge axes toward +y (left) on both sides, as the Kitty Hawk's ailerons.
  const float flaperon_limit = 21.5f * kDeg;  // F16_control.dml: aileron = -21.5 x stick
  add_part(model, "flaperon_left", p, wing_piece(kFlaperonInner, kFlaperonOuter, kHinge, 1, kGrey),
           hinge_motion(formats::PartChannel::kAileron, 0, hinge_at(kFlaperonInner), hinge_at(kFlaperonOuter), 0, 1,
                        -flaperon_limit, flaperon_limit));
  add_part(model, "flaperon_right", p, wing_piece(-kFlaperonInner, -kFlaperonOuter, kHinge, 1, kGrey),
           hinge_motion(formats::PartChannel::kAileron, 0, hinge_at(-kFlaperonOuter), hinge_at(-kFlaperonInner), 0, -1,
                        -flaperon_limit, flaperon_limit));
  // Stabilators: trailing edge down (positive elevator) is negative about +y.
  for (float side : {1.f, -1.f}) {
    const Vec3f a{kTailPivotX, 0, kTailZ}, b{kTailPivotX, 1, kTailZ};
    add_part(model, side > 0 ? "stabilator_left" : "stabilator_right", p, tail_piece(side * kTailRootY, side * kTailTipY),
             hinge_motion(formats::PartChannel::kElevator, 0, a, b, 0, -1, -25 * kDeg, 25 * kDeg));
  }
  add_part(model, "rudder", p, fin_piece(kRudderHinge, 1, kGrey),
           hinge_motion(formats::PartChannel::kRudder, 0, fin_chord_point(kFinRootZ, kRudderHinge),
                        fin_chord_point(kFinTopZ, kRudderHinge), 0, -1, -30 * kDeg, 30 * kDeg));
  return model;
}

}  // namespace fvss::pipeline
