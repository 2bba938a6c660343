// The Kitty Hawk's wing (fixed box, flaps, ailerons) and tail (stabiliser, elevator, fin,
// rudder). Control surfaces are the aft part of the same airfoil, cut at the hinge line.
#include <cmath>

#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/shape_builder.h"

namespace fvss::pipeline::kitty_hawk {

WingGeometry wing_at(float y_m) {
  const float f = (std::abs(y_m) - kWingRootY_m) / (kWingTipY_m - kWingRootY_m);
  const float x = kWingRootLeadingX_m + f * (kWingTipLeadingX_m - kWingRootLeadingX_m);
  const float z = kWingRootZ_m + (std::abs(y_m) - kWingRootY_m) * std::tan(kDihedral_rad);
  return {{x, y_m, z}, kWingRootChord_m + f * (kWingTipChord_m - kWingRootChord_m)};
}

namespace {

// Spanwise extent of the pieces along one half wing (|y|, metres).
constexpr float kFlapInner = 0.9f, kFlapOuter = 2.9f, kAileronInner = 3.0f, kAileronOuter = 4.7f;

SourceMesh wing_piece(float y0, float y1, float c0, float c1, std::uint32_t material) {
  SourceMesh mesh;
  mesh.material = material;
  std::vector<shapes::WingStation> stations;
  for (float y : {y0, y1}) {
    const WingGeometry g = wing_at(y);
    stations.push_back({g.leading_edge, g.chord});
  }
  shapes::lifting_surface(mesh, stations, kWingThickness, c0, c1, false);
  return mesh;
}

Vec3f hinge_point(float y) {
  const WingGeometry g = wing_at(y);
  return {g.leading_edge[0] - kHingeChord * g.chord, g.leading_edge[1], g.leading_edge[2]};
}

}  // namespace

void add_wing_surfaces(SourceModel& model, std::uint32_t parent) {
  const auto p = static_cast<std::int32_t>(parent);
  std::vector<SourceMesh> fixed;
  for (float side : {1.f, -1.f}) {
    fixed.push_back(wing_piece(side * kWingRootY_m, side * kWingTipY_m, 0, kHingeChord, kPaintWhite));
    fixed.push_back(wing_piece(side * kWingRootY_m, side * kFlapInner, kHingeChord, 1, kPaintWhite));
    fixed.push_back(wing_piece(side * kFlapOuter, side * kAileronInner, kHingeChord, 1, kPaintWhite));
    fixed.push_back(wing_piece(side * kAileronOuter, side * kWingTipY_m, kHingeChord, 1, kPaintRed));
  }
  add_part(model, "wing", p, std::move(fixed), {});
  // Hinge axes run toward +y (left) on both sides, so trailing edge down is a negative rotation
  // and the gains carry the sign: the right aileron follows the channel (its trailing edge goes
  // down for a positive deflection), the left one opposes it; flaps go down together.
  const float aileron_limit = 20 * kDeg, flap_limit = 35 * kDeg;
  add_part(model, "aileron_left", p, wing_piece(kAileronInner, kAileronOuter, kHingeChord, 1, kPaintWhite),
           hinge_motion(formats::PartChannel::kAileron, 0, hinge_point(kAileronInner), hinge_point(kAileronOuter), 0, 1,
                        -aileron_limit, aileron_limit));
  add_part(model, "aileron_right", p, wing_piece(-kAileronInner, -kAileronOuter, kHingeChord, 1, kPaintWhite),
           hinge_motion(formats::PartChannel::kAileron, 0, hinge_point(-kAileronOuter), hinge_point(-kAileronInner), 0,
                        -1, -aileron_limit, aileron_limit));
  add_part(model, "flap_left", p, wing_piece(kFlapInner, kFlapOuter, kHingeChord, 1, kPaintWhite),
           hinge_motion(formats::PartChannel::kFlaps, 0, hinge_point(kFlapInner), hinge_point(kFlapOuter), 0, -1,
                        -flap_limit, 0));
  add_part(model, "flap_right", p, wing_piece(-kFlapInner, -kFlapOuter, kHingeChord, 1, kPaintWhite),
           hinge_motion(formats::PartChannel::kFlaps, 0, hinge_point(-kFlapOuter), hinge_point(-kFlapInner), 0, -1,
                        -flap_limit, 0));
}

namespace {

// Horizontal tail: 3.6 m span, 0.95 m root chord, elevator behind 62%; fin 1.35 m tall with a
// swept leading edge, rudder behind 60%.
constexpr float kTailLeadingX_m = -3.65f, kTailZ_m = 0.30f, kTailHalfSpan_m = 1.8f;
constexpr float kTailRootChord_m = 0.95f, kTailTipChord_m = 0.65f, kElevatorHinge = 0.62f;
constexpr float kFinRootX_m = -3.35f, kFinRootZ_m = 0.35f, kFinTopZ_m = 1.70f, kFinSweep_m = 0.68f;
constexpr float kFinRootChord_m = 1.35f, kFinTipChord_m = 0.70f, kRudderHinge = 0.60f;

shapes::WingStation tail_station(float y) {
  const float f = std::abs(y) / kTailHalfSpan_m;
  return {{kTailLeadingX_m - 0.15f * f, y, kTailZ_m}, kTailRootChord_m + f * (kTailTipChord_m - kTailRootChord_m)};
}

shapes::WingStation fin_station(float z) {
  const float f = (z - kFinRootZ_m) / (kFinTopZ_m - kFinRootZ_m);
  return {{kFinRootX_m - f * kFinSweep_m, 0, z}, kFinRootChord_m + f * (kFinTipChord_m - kFinRootChord_m)};
}

SourceMesh tail_piece(float c0, float c1, std::uint32_t material) {
  SourceMesh mesh;
  mesh.material = material;
  shapes::lifting_surface(mesh, {tail_station(-kTailHalfSpan_m), tail_station(0), tail_station(kTailHalfSpan_m)}, 0.10f,
                          c0, c1, false);
  return mesh;
}

SourceMesh fin_piece(float c0, float c1, std::uint32_t material) {
  SourceMesh mesh;
  mesh.material = material;
  shapes::lifting_surface(mesh, {fin_station(kFinRootZ_m - 0.1f), fin_station(kFinTopZ_m)}, 0.11f, c0, c1, true);
  return mesh;
}

Vec3f chord_point(const shapes::WingStation& s, float fraction) {
  return {s.leading_edge[0] - fraction * s.chord, s.leading_edge[1], s.leading_edge[2]};
}

}  // namespace

void add_tail_surfaces(SourceModel& model, std::uint32_t parent) {
  const auto p = static_cast<std::int32_t>(parent);
  std::vector<SourceMesh> fixed;
  fixed.push_back(tail_piece(0, kElevatorHinge, kPaintWhite));
  fixed.push_back(fin_piece(0, kRudderHinge, kPaintWhite));
  add_part(model, "tail", p, std::move(fixed), {});
  // Elevator: trailing edge down is negative about +y; 25 degrees up, 15 down (motion units).
  const Vec3f elevator_a = chord_point(tail_station(0), kElevatorHinge);
  add_part(model, "elevator", p, tail_piece(kElevatorHinge, 1, kPaintWhite),
           hinge_motion(formats::PartChannel::kElevator, 0, elevator_a, {elevator_a[0], 1, elevator_a[2]}, 0, -1,
                        -15 * kDeg, 25 * kDeg));
  // Rudder: hinge line up the fin; trailing edge left (+y) is negative about the upward axis.
  add_part(model, "rudder", p, fin_piece(kRudderHinge, 1, kPaintRed),
           hinge_motion(formats::PartChannel::kRudder, 0, chord_point(fin_station(kFinRootZ_m), kRudderHinge),
                        chord_point(fin_station(kFinTopZ_m), kRudderHinge), 0, -1, -25 * kDeg, 25 * kDeg));
}

}  // namespace fvss::pipeline::kitty_hawk
