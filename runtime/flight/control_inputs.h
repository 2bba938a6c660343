// Scripted control inputs for `fvss-fly fdm --input`: a shape added to one control, on top of
// the trim (or initial) value. Spec: AXIS=SHAPE,START_S,DURATION_S,AMPLITUDE, e.g.
// "elevator=doublet,1,1,0.1": +0.1 of full elevator (pilot sense, stick back) for 0.5 s from
// t = 1 s, then -0.1 for 0.5 s. Axes: elevator, aileron, rudder, throttle. Shapes: step (from
// START on; DURATION ignored), pulse, doublet (+ then -), 3211 (+3 -2 +1 -1 sevenths).
#pragma once

#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/controls.h"

namespace fvss::flight {

enum class ControlAxis { kElevator, kAileron, kRudder, kThrottle };
enum class InputShape { kStep, kPulse, kDoublet, k3211 };

struct ControlInput {
  ControlAxis axis = ControlAxis::kElevator;
  InputShape shape = InputShape::kPulse;
  double start = 0, duration = 0, amplitude = 0;  // s, s, normalised control
};

Result<ControlInput> parse_control_input(const std::string& spec);

// The offset the input adds at time t.
double input_offset(const ControlInput& in, double t);

// `base` with every input's offset added (clamping is the Simulation's).
fdm::Controls apply_inputs(const std::vector<ControlInput>& inputs, double t, const fdm::Controls& base);

}  // namespace fvss::flight
