// What a pilot (or the autopilot) commands, and the surface deflections that result.
#pragma once

namespace fvss::fdm {

// Pilot inputs, normalised, in the pilot's sense: elevator +1 is full stick back (nose up),
// aileron +1 full right roll, rudder +1 full right pedal (nose right), steering +1 nose wheel
// right. throttle, flaps and brakes are in [0, 1]; flaps and gear move at the vehicle's
// actuator rates. Values outside their range are clamped; NaN is rejected by the Simulation.
struct Controls {
  double elevator = 0;
  double aileron = 0;
  double rudder = 0;
  double throttle = 0;
  double flaps = 0;
  bool gear_down = true;
  double brake_left = 0;
  double brake_right = 0;
  double steering = 0;
  bool ignition = true;
};

// Surface deflections in radians, aerodynamic sign convention (vehicle.h): elevator trailing
// edge down is positive (nose down), aileron right trailing edge down (roll left), rudder
// trailing edge left (nose left), flaps down.
struct SurfaceDeflections {
  double elevator = 0;
  double aileron = 0;
  double rudder = 0;
  double flaps = 0;
};

}  // namespace fvss::fdm
