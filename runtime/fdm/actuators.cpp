#include "runtime/fdm/actuators.h"

#include <algorithm>
#include <cmath>

namespace fvss::fdm {

Controls clamped(const Controls& c) {
  Controls o = c;
  o.elevator = std::clamp(c.elevator, -1.0, 1.0);
  o.aileron = std::clamp(c.aileron, -1.0, 1.0);
  o.rudder = std::clamp(c.rudder, -1.0, 1.0);
  o.steering = std::clamp(c.steering, -1.0, 1.0);
  o.throttle = std::clamp(c.throttle, 0.0, 1.0);
  o.flaps = std::clamp(c.flaps, 0.0, 1.0);
  o.brake_left = std::clamp(c.brake_left, 0.0, 1.0);
  o.brake_right = std::clamp(c.brake_right, 0.0, 1.0);
  return o;
}

SurfaceDeflections deflections_of(const Controls& c, const ControlSurfaces& l) {
  SurfaceDeflections d;
  // Stick back (+) raises the elevator's trailing edge: negative in the aerodynamic convention.
  d.elevator = -c.elevator * (c.elevator > 0 ? l.elevator_up : l.elevator_down);
  d.aileron = -c.aileron * l.aileron;
  d.rudder = -c.rudder * l.rudder;
  d.flaps = c.flaps * l.flaps_full;
  return d;
}

void set_controls_from(const SurfaceDeflections& d, const ControlSurfaces& l, Controls& c) {
  auto ratio = [](double value, double limit) { return limit > 0 ? value / limit : 0.0; };
  c.elevator = d.elevator < 0 ? ratio(-d.elevator, l.elevator_up) : -ratio(d.elevator, l.elevator_down);
  c.aileron = -ratio(d.aileron, l.aileron);
  c.rudder = -ratio(d.rudder, l.rudder);
  c.flaps = ratio(d.flaps, l.flaps_full);
}

double steering_angle_of(const Controls& c, const ControlSurfaces& l) { return c.steering * l.steering; }

Actuators::Actuators(const Vehicle& v) : limits_(v.surfaces), times_(v.gear_times) {
  for (const GearLeg& g : v.gear) retractable_.push_back(g.retractable);
  gear_.resize(v.gear.size());
}

void Actuators::settle(const Controls& c) {
  flaps_ = c.flaps * limits_.flaps_full;
  for (std::size_t i = 0; i < gear_.size(); ++i)
    gear_[i] = GearActuator{!retractable_[i] || c.gear_down ? 1.0 : 0.0, 0.0};
}

namespace {
double towards(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}
}  // namespace

void Actuators::advance(const Controls& c, double dt, bool weight_on_wheels) {
  flaps_ = towards(flaps_, c.flaps * limits_.flaps_full, limits_.flaps_full * dt / limits_.flap_time);
  const bool down = c.gear_down || weight_on_wheels;
  const double target = down ? 1.0 : 0.0;
  for (std::size_t i = 0; i < gear_.size(); ++i) {
    if (!retractable_[i]) continue;
    GearActuator& g = gear_[i];
    const double door_step = dt / times_.door;
    if (g.extension != target) {  // doors open first, then the leg travels
      if (g.door < 1.0) {
        g.door = towards(g.door, 1.0, door_step);
      } else {
        g.extension = towards(g.extension, target, dt / times_.travel);
      }
    } else {
      g.door = towards(g.door, 0.0, door_step);
    }
  }
}

}  // namespace fvss::fdm
