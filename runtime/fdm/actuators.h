// From pilot controls to surfaces, and the actuators that take time: flaps move at the
// vehicle's rate; each retractable leg opens its door, travels, and closes the door again.
#pragma once

#include <vector>

#include "runtime/fdm/controls.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

// Clamps every control to its range (NaN must be rejected before).
Controls clamped(const Controls& c);

// Instantaneous surfaces (elevator, aileron, rudder) of the pilot controls; flaps = commanded.
SurfaceDeflections deflections_of(const Controls& c, const ControlSurfaces& limits);
// The pilot controls (elevator, aileron, rudder) producing these deflections.
void set_controls_from(const SurfaceDeflections& d, const ControlSurfaces& limits, Controls& c);
double steering_angle_of(const Controls& c, const ControlSurfaces& limits);

struct GearActuator {
  double extension = 1;  // 0..1
  double door = 0;       // 0..1
};

class Actuators {
 public:
  Actuators() = default;
  explicit Actuators(const Vehicle& v);

  // Places everything where the controls command it, instantly (a reset).
  void settle(const Controls& c);
  // Moves towards the controls for dt; the gear stays down while weight is on the wheels.
  void advance(const Controls& c, double dt, bool weight_on_wheels);

  double flaps() const { return flaps_; }  // rad
  const std::vector<GearActuator>& gear() const { return gear_; }

 private:
  ControlSurfaces limits_;
  GearTimes times_;
  std::vector<bool> retractable_;
  double flaps_ = 0;
  std::vector<GearActuator> gear_;
};

}  // namespace fvss::fdm
