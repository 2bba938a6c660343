// Inside the parametric Kitty Hawk 500 (kitty_hawk.h): its dimensions, materials and the
// builders of its parts, one file per group (airframe, lifting surfaces, propeller and gear);
// the part and material helpers it shares with the F-16 are in generated_parts.h.
#pragma once

#include <numbers>
#include <vector>

#include "pipeline/model/generated_parts.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline::kitty_hawk {

inline constexpr float kDeg = std::numbers::pi_v<float> / 180;

enum Material : std::uint32_t { kPaintWhite, kPaintRed, kGlass, kTyre, kMetal, kBlade, kInterior, kMaterialCount };

// Wing: low, 6 degrees of dihedral, root chord 2.1 m tapering to 1.5 m (mean chord 1.82 m, the
// paper's 1.9 m within 5%), control surfaces behind 72% of the chord.
inline constexpr float kWingRootY_m = 0.55f;
inline constexpr float kWingTipY_m = 5.0f;  // half the 10 m span
inline constexpr float kWingRootZ_m = -0.45f;
inline constexpr float kDihedral_rad = 6 * kDeg;
inline constexpr float kWingRootChord_m = 2.1f;
inline constexpr float kWingTipChord_m = 1.5f;
inline constexpr float kWingRootLeadingX_m = 0.55f;
inline constexpr float kWingTipLeadingX_m = 0.25f;
inline constexpr float kHingeChord = 0.72f;
inline constexpr float kWingThickness = 0.15f;

// The wing's leading edge, chord and mid-thickness height at a spanwise position |y|.
struct WingGeometry {
  Vec3f leading_edge;
  float chord;
};
WingGeometry wing_at(float y_m);

// Main gear: legs under the wing at |y| = 1.7 m, behind the reference point; wheels 0.44 m.
inline constexpr float kMainGearY_m = 1.7f;
inline constexpr float kMainGearX_m = -0.35f;
inline constexpr float kNoseGearX_m = 2.05f;
inline constexpr float kWheelRadius_m = 0.22f;
inline constexpr float kGroundZ_m = -1.5f;  // the ground under the extended gear

std::vector<SourceMesh> airframe_meshes();
void add_canopy_and_door(SourceModel& model, std::uint32_t parent);
void add_wing_surfaces(SourceModel& model, std::uint32_t parent);
void add_tail_surfaces(SourceModel& model, std::uint32_t parent);
void add_propeller(SourceModel& model, std::uint32_t parent);
void add_landing_gear(SourceModel& model, std::uint32_t parent);

}  // namespace fvss::pipeline::kitty_hawk
