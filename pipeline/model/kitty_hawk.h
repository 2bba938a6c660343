// The default aircraft: a parametric Kitty Hawk 500, the paper's four-seat low-wing light
// aircraft (its real counterpart is the AVIC LE-500 "Little Eagle", derived from the Socata
// TB20; ../shared/docs/FLIGHT-DATA.md) at the definition's scale: span 10 m, length 7.75 m,
// height about 2.9 m over the extended gear.
//
// Frame: formats/model.h (x forward, y left, z up), origin at the wing root's quarter chord on
// the fuselage centreline (the reference point). Parts, each a node with its motion (pivot and
// axis in the model frame, nodes carry no rest transform):
//   propeller (spinner and two blades) about +x, clockwise seen from the cockpit;
//   gear_nose / gear_left / gear_right (legs, wheels as their children), channel kGear with leg
//   index 0 / 1 / 2: the nose leg folds back, the main legs inward into the wing;
//   door (left half of the canopy, gull-wing) about the canopy's top line;
//   aileron_left / aileron_right, flap_left / flap_right, elevator, rudder about their hinge
//   lines, with the flight model's sign conventions (formats/model.h PartChannel).
#pragma once

#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

inline constexpr float kKittyHawkSpan_m = 10.0f;
inline constexpr float kKittyHawkLength_m = 7.75f;

SourceModel make_kitty_hawk();

}  // namespace fvss::pipeline
