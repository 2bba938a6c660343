// A parametric F-16, the jet the viewer draws for the DAVE-ML F-16 (data/aircraft/
// nasa_f16_s119.json), built like the Kitty Hawk 500 (kitty_hawk.h) from the published outline:
// length 15.06 m, span 9.45 m (9.96 m over the wing-tip launchers), height about 4.9 m on the
// ground; cropped-delta wing of 27.87 m^2 (300 ft^2, F16_aero.dml's referenceWingArea) with 40
// degrees of leading-edge sweep and a mean aerodynamic chord of 3.45 m (11.32 ft); chin intake,
// bubble canopy, single fin, all-moving horizontal tails with 10 degrees of anhedral.
//
// Frame: formats/model.h (x forward, y left, z up), origin at the centre of mass the flight
// model uses (25 % of the mean aerodynamic chord, F16_inertia.dml's input). Moving parts, with
// the flight model's sign conventions (formats/model.h PartChannel):
//   flaperon_left / flaperon_right (aileron channel), stabilator_left / stabilator_right
//   (elevator channel: the whole surface turns, +-25 degrees), rudder (+-30 degrees).
#pragma once

#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

inline constexpr float kF16Span_m = 9.45f;
inline constexpr float kF16Length_m = 15.06f;

SourceModel make_f16();

}  // namespace fvss::pipeline
