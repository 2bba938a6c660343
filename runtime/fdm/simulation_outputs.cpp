// What the Simulation reports: events after each step's first evaluation, the outputs on
// demand, and the interpolated pose for rendering.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "runtime/fdm/simulation_impl.h"

namespace fvss::fdm {
namespace {

std::string format(const char* pattern, double a, double b = 0) {
  char text[200];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

// Eq. (12): V' = v.a / V and beta' = (v' V - v V') / (V sqrt(u^2 + w^2)) from the body-axis
// acceleration of the air-relative velocity; zero where the angles are undefined (V = 0).
void air_data_rates(const Loads& l, Outputs& o) {
  const Eigen::Vector3d& v = l.v_air_body;
  const Eigen::Vector3d& a = l.air_acceleration_body;
  const double speed = v.norm(), uw = std::hypot(v.x(), v.z());
  o.airspeed_rate = speed > 0 ? v.dot(a) / speed : 0.0;
  o.beta_dot = uw > 0 ? (a.y() * speed - v.y() * o.airspeed_rate) / (speed * uw) : 0.0;
}

}  // namespace

void Simulation::Impl::detect_events(const Loads& l) {
  EventState& e = s.events;
  e.touchdown = false;
  bool contact = false;
  for (int i = 0; i < model.leg_count(); ++i) {
    const WheelLoad& w = l.wheels[i];
    contact = contact || w.normal_force > 0;
    if (w.compression > vehicle.gear[i].stroke)
      return crash(CrashReason::kGearBottomed, "gear leg '" + vehicle.gear[i].name + "' " +
                                                   format("compressed %.3f m, beyond its %.3f m stroke", w.compression,
                                                          vehicle.gear[i].stroke));
  }
  if (contact && !e.on_ground) {
    // From the last airborne state down to the ground at its acceleration, or what this state shows.
    const double v2 = e.sink * e.sink + 2 * e.sink_rate_change * e.wheel_gap;
    const double extrapolated = e.wheel_gap >= 0 && e.sink > 0 && v2 > 0 ? std::sqrt(v2) : 0.0;
    const double sink = std::max(l.v_ned.z(), extrapolated);
    e.touchdown = true;
    e.last_touchdown = Touchdown{s.time, sink, l.aero.airspeed, std::hypot(l.v_ned.x(), l.v_ned.y())};
    if (sink > vehicle.limits.max_sink_rate)
      return crash(CrashReason::kHardLanding,
                   format("touched down sinking at %.2f m/s, beyond the gear's %.2f m/s", sink, vehicle.limits.max_sink_rate));
  }
  e.on_ground = contact;
  e.wheel_gap = -1;
  e.sink = l.v_ned.z();
  e.sink_rate_change = (l.c_ned_body * l.specific_force_body).z() + l.gravity;
  if (!contact) {
    const BodyKinematics at = body_kinematics(l.c_ned_body, l.geodetic.altitude);
    for (int i = 0; i < model.leg_count(); ++i)
      if (inputs.gear_extension[i] >= 1.0 && !std::isnan(inputs.terrain_height[i])) {
        const double gap = point_height(model.leg_position(i), at, inputs.terrain_height[i]);
        e.wheel_gap = e.wheel_gap < 0 ? gap : std::min(e.wheel_gap, gap);
      }
  }

  const BodyKinematics k = body_kinematics(l.c_ned_body, l.geodetic.altitude);
  const auto& points = model.structure_positions();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isnan(structure_terrain[i]) && point_height(points[i], k, structure_terrain[i]) < 0)
      return crash(CrashReason::kStructureContact,
                   "the " + vehicle.structure[i].name + format(" hit the ground at %.1f m/s", l.v_ned.norm()));
  if (!std::isnan(s.terrain_known[0]) && l.geodetic.altitude < s.terrain_known[0])
    return crash(CrashReason::kTerrainImpact, format("hit the terrain at %.1f m/s", l.v_ned.norm()));
  const double n = -l.specific_force_body.z() / kStandardGravity;
  if (n > vehicle.limits.max_load_factor || n < vehicle.limits.min_load_factor)
    return crash(CrashReason::kOverload, format("load factor %.2f g beyond the structure's limits", n));
  if (vehicle.limits.max_airspeed > 0 && l.aero.airspeed > vehicle.limits.max_airspeed)
    return crash(CrashReason::kOverspeed, format("airspeed %.1f m/s beyond the structural limit %.1f m/s",
                                                 l.aero.airspeed, vehicle.limits.max_airspeed));
}

Pose Simulation::Impl::pose_of(const StateVector& x, double t, const std::vector<GearActuator>& gear,
                               const SurfaceDeflections& surfaces) const {
  Pose p;
  Loads k;
  model.kinematics(t, x, k);
  const Eigen::Vector2d ne = north_east(x, k);
  p.position_ned = {ne.x(), ne.y(), -k.geodetic.altitude};
  p.q_body_to_ned = Eigen::Quaterniond(k.c_ned_body).normalized();
  p.propeller_angle = x[state_index::kPropellerAngle];
  for (const GearActuator& g : gear) p.gear_extension.push_back(g.extension);
  p.surfaces = surfaces;
  return p;
}

Pose Simulation::pose_at(double fraction) const {
  const Impl& m = *impl_;
  const double f = std::clamp(fraction, 0.0, 1.0);
  const Pose a = m.pose_of(m.s.x_previous, m.s.time - m.dt, m.s.gear_previous, m.s.surfaces_previous);
  Pose b = m.pose_of(m.s.x, m.s.time, m.s.actuators.gear(), m.s.surfaces);
  if (m.s.events.crashed) return b;
  b.position_ned = a.position_ned + f * (b.position_ned - a.position_ned);
  b.q_body_to_ned = a.q_body_to_ned.slerp(f, b.q_body_to_ned);
  // The propeller turns less than a revolution per step up to 7200 rpm at 120 Hz: unwrap once.
  double turn = m.s.x[state_index::kPropellerAngle] - a.propeller_angle;
  if (turn < 0) turn += 2 * std::numbers::pi;
  b.propeller_angle = std::fmod(a.propeller_angle + f * turn, 2 * std::numbers::pi);
  for (std::size_t i = 0; i < b.gear_extension.size(); ++i)
    b.gear_extension[i] = a.gear_extension[i] + f * (b.gear_extension[i] - a.gear_extension[i]);
  auto mix = [f](double x0, double x1) { return x0 + f * (x1 - x0); };
  b.surfaces = {mix(a.surfaces.elevator, b.surfaces.elevator), mix(a.surfaces.aileron, b.surfaces.aileron),
                mix(a.surfaces.rudder, b.surfaces.rudder), mix(a.surfaces.flaps, b.surfaces.flaps)};
  return b;
}

Pose Simulation::interpolated() const { return pose_at(impl_->s.remainder / impl_->dt); }

void Simulation::Impl::compute_outputs() {
  Loads l;
  l.wheels.resize(vehicle.gear.size());
  StateVector dx;
  model.derivatives(s.time, s.x, inputs, dx, &l);
  Outputs& o = out;
  o.time = s.time;
  const Eigen::Vector2d ne = north_east(s.x, l);
  o.altitude = l.geodetic.altitude;
  o.position_ned = {ne.x(), ne.y(), -o.altitude};
  o.geodetic = l.geodetic;
  o.height_agl.reset();
  if (!std::isnan(s.terrain_known[0])) o.height_agl = o.altitude - s.terrain_known[0];
  o.q_body_to_ned = Eigen::Quaterniond(l.c_ned_body).normalized();
  o.euler = euler_from_dcm(l.c_ned_body);
  o.v_ned = l.v_ned;
  o.v_body = l.c_ned_body.transpose() * l.v_ned;
  o.omega_body = l.omega_earth_body;
  o.omega_body_inertial = omega(s.x);
  o.gravity = l.gravity;
  o.airspeed = l.aero.airspeed;
  o.equivalent_airspeed = o.airspeed * std::sqrt(l.density / 1.225);
  o.alpha = l.aero.alpha;
  o.beta = l.aero.beta;
  o.alpha_dot = l.alpha_dot;
  air_data_rates(l, o);
  o.mach = o.airspeed / l.speed_of_sound;
  o.dynamic_pressure = l.aero.dynamic_pressure;
  o.vertical_speed = -l.v_ned.z();
  o.ground_speed = std::hypot(l.v_ned.x(), l.v_ned.y());
  o.course = o.ground_speed > 0 ? std::atan2(l.v_ned.y(), l.v_ned.x()) : o.euler.yaw;
  o.load_factor = -l.specific_force_body.z() / kStandardGravity;
  o.aero_force_body = l.aero_force_body;
  o.aero_moment_body = l.aero_moment_body;
  o.air_density = l.density;
  o.air_pressure = l.pressure;
  o.air_temperature = l.temperature;
  o.speed_of_sound = l.speed_of_sound;
  o.engine_rpm = s.x[state_index::kEngineSpeed] * 60.0 / (2 * std::numbers::pi);
  o.engine_power = l.propulsion.engine_power;
  o.thrust = l.propulsion.thrust;
  o.propeller_angle = s.x[state_index::kPropellerAngle];
  o.advance_ratio = l.propulsion.advance_ratio;
  o.surfaces = vehicle.daveml ? l.airframe.surfaces : s.surfaces;
  o.controls = s.applied;
  // A DAVE-ML control law sets the engine itself (trimmed position plus its autopilot): show that.
  if (l.airframe.power_lever) o.controls.throttle = *l.airframe.power_lever;
  o.on_ground = false;
  for (std::size_t i = 0; i < o.gear.size(); ++i) {
    const GearActuator& g = s.actuators.gear()[i];
    o.gear[i] = GearLegOutput{g.extension, g.door, l.wheels[i].compression, l.wheels[i].normal_force,
                              l.wheels[i].normal_force > 0};
    o.on_ground = o.on_ground || o.gear[i].in_contact;
  }
  o.touchdown = s.events.touchdown;
  o.last_touchdown = s.events.last_touchdown;
  o.crashed = s.events.crashed;
  o.crash_reason = s.events.reason;
  o.crash_detail = s.events.detail;
}

const Outputs& Simulation::outputs() {
  if (!impl_->outputs_valid) {
    impl_->compute_outputs();
    impl_->outputs_valid = true;
  }
  return impl_->out;
}

}  // namespace fvss::fdm
