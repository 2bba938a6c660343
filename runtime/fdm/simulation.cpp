#include "runtime/fdm/fast_math.h"
#include "runtime/fdm/simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "runtime/fdm/simulation_impl.h"

namespace fvss::fdm {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxAdvance = 1.0;  // s: a stalled caller does not get a burst of catch-up steps
}  // namespace

const char* crash_reason_name(CrashReason r) {
  switch (r) {
    case CrashReason::kNone: return "none";
    case CrashReason::kHardLanding: return "hard landing";
    case CrashReason::kGearBottomed: return "gear bottomed out";
    case CrashReason::kStructureContact: return "structure contact";
    case CrashReason::kTerrainImpact: return "terrain impact";
    case CrashReason::kOverload: return "structural overload";
    case CrashReason::kOverspeed: return "overspeed";
    case CrashReason::kNumericalFailure: return "numerical failure";
  }
  return "?";
}

double Snapshot::time() const { return data_->time; }

Simulation::Impl::Impl(const Vehicle& v, const SimulationOptions& o)
    : vehicle(v), options(o), model(v, o.earth), map(o.origin), dt(1.0 / o.step_rate) {
  for (int i = 0; i < model.leg_count(); ++i) contact_radius = std::max(contact_radius, model.leg_position(i).norm());
  for (const Eigen::Vector3d& p : model.structure_positions()) contact_radius = std::max(contact_radius, p.norm());
  s.actuators = Actuators(v);
  s.gear_previous = s.actuators.gear();
  s.turbulence = DrydenTurbulence(o.turbulence, v.aero.present ? v.aero.reference.span : 1.0);
  s.autopilot = Autopilot(v.autopilot);
  s.owner_vehicle = this;
  s.terrain_known.assign(1 + v.gear.size() + v.structure.size(), kNaN);
  s.brake_hold.assign(v.gear.size(), 0.0);
  inputs.gear_extension.assign(v.gear.size(), 1.0);
  inputs.terrain_height.assign(v.gear.size(), kNaN);
  structure_terrain.assign(v.structure.size(), kNaN);
  loads.wheels.resize(v.gear.size());
  kin.wheels.resize(v.gear.size());
  out.gear.resize(v.gear.size());
}

Result<std::unique_ptr<Simulation>> Simulation::create(const Vehicle& vehicle, const SimulationOptions& o) {
  if (auto st = validate(vehicle); !st) return Error{"vehicle '" + vehicle.name + "': " + st.error()};
  if (!(o.step_rate >= 10 && o.step_rate <= 100000)) return Error{"step rate must be in [10, 100000] Hz"};
  if (!o.wind_ned.allFinite()) return Error{"wind must be finite"};
  if (!(std::isfinite(o.origin.latitude) && std::isfinite(o.origin.longitude) && std::isfinite(o.origin.altitude)) ||
      std::abs(o.origin.latitude) > 1.5707)
    return Error{"origin must be a finite latitude within (-90, 90) deg and longitude"};
  return std::unique_ptr<Simulation>(new Simulation(std::make_unique<Impl>(vehicle, o)));
}

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulation::~Simulation() = default;

const std::optional<TrimResult>& Simulation::trim_result() const { return impl_->trim; }
const std::optional<ControlLawTrim>& Simulation::control_law_trim() const { return impl_->control_law_trim; }
const Controls& Simulation::controls() const { return impl_->s.pilot; }
double Simulation::step_size() const { return impl_->dt; }
double Simulation::time() const { return impl_->s.time; }
Autopilot& Simulation::autopilot() { return impl_->s.autopilot; }
const Vehicle& Simulation::vehicle() const { return impl_->vehicle; }
bool Simulation::has_control_law() const { return impl_->model.has_control_law(); }
const SimulationOptions& Simulation::options() const { return impl_->options; }

const daveml::ControlLawInputs& Simulation::control_law_inputs() const { return impl_->s.law; }

Status Simulation::set_control_law_inputs(const daveml::ControlLawInputs& in) {
  for (double v : {in.trim_throttle, in.trim_long, in.airspeed_command, in.altitude_command, in.course_command,
                   in.lateral_deviation})
    if (!std::isfinite(v)) return Error{"control law inputs must be finite numbers"};
  impl_->s.law = in;
  impl_->outputs_valid = false;
  return Ok{};
}

Status Simulation::set_controls(const Controls& c) {
  for (double v : {c.elevator, c.aileron, c.rudder, c.throttle, c.flaps, c.brake_left, c.brake_right, c.steering})
    if (!std::isfinite(v)) return Error{"controls must be finite numbers"};
  impl_->s.pilot = clamped(c);
  return Ok{};
}

Eigen::Vector2d Simulation::Impl::north_east(const StateVector& x, const Loads& k) const {
  if (options.earth == EarthModel::kFlat) return position(x).head<2>();
  return map.north_east_of(k.geodetic);
}

double Simulation::Impl::terrain_at(double north, double east, std::size_t slot) {
  if (options.terrain) {
    const std::optional<double> h = options.terrain(north, east);
    if (h && std::isfinite(*h)) s.terrain_known[slot] = *h;
  }
  return s.terrain_known[slot];
}

void Simulation::Impl::sample_terrain(const Loads& k) {
  std::fill(inputs.terrain_height.begin(), inputs.terrain_height.end(), kNaN);
  std::fill(structure_terrain.begin(), structure_terrain.end(), kNaN);
  if (!options.terrain) return;
  const Eigen::Vector2d ne = north_east(s.x, k);
  const double ground = terrain_at(ne.x(), ne.y(), 0);
  // Only near the ground is it worth asking under every wheel: one step's fall plus a margin.
  const double reach = contact_radius + std::abs(k.v_ned.z()) * dt + 1.0;
  if (!(k.geodetic.altitude - ground < reach)) return;
  auto under = [&](const Eigen::Vector3d& r_body, std::size_t slot) {
    const Eigen::Vector3d offset = k.c_ned_body * r_body;
    return terrain_at(ne.x() + offset.x(), ne.y() + offset.y(), slot);
  };
  for (int i = 0; i < model.leg_count(); ++i) inputs.terrain_height[i] = under(model.leg_position(i), 1 + i);
  const auto& points = model.structure_positions();
  for (std::size_t i = 0; i < points.size(); ++i) structure_terrain[i] = under(points[i], 1 + vehicle.gear.size() + i);
}

void Simulation::Impl::fill_inputs() {
  const Controls& c = s.applied;
  s.surfaces = deflections_of(c, vehicle.surfaces);
  s.surfaces.flaps = s.actuators.flaps();
  inputs.surfaces = s.surfaces;
  inputs.throttle = c.throttle;
  inputs.ignition = c.ignition;
  inputs.brake_left = c.brake_left;
  inputs.brake_right = c.brake_right;
  const double steering = steering_angle_of(c, vehicle.surfaces);
  inputs.steering = {std::cos(steering), std::sin(steering)};
  inputs.wind_ned = options.wind_ned;
  inputs.gust_body = s.turbulence.gust().velocity_body;
  inputs.gust_rate_body = s.turbulence.gust().rate_body;
  for (std::size_t i = 0; i < vehicle.gear.size(); ++i) inputs.gear_extension[i] = s.actuators.gear()[i].extension;
  inputs.brake_hold = s.brake_hold;
  inputs.control_law = s.law;
  inputs.control_law.pilot_throttle = c.throttle;
  // The throttle is a lever, its position absolute. A law that adds the pilot's throttle to its
  // trimmed throttle (F16_control.dml, which also limits that input to 0..1) could not be flown
  // below the trim: there the lever re-trims the law instead, as a pilot moves the trim, so the
  // power lever follows the pilot's lever both ways (plus the augmentation's corrections).
  if (model.law_trims_throttle() && !s.law.autopilot) {
    inputs.control_law.trim_throttle = std::min(s.law.trim_throttle, c.throttle);
    inputs.control_law.pilot_throttle = c.throttle - inputs.control_law.trim_throttle;
  }
  inputs.control_law.pilot_long = c.elevator;
  inputs.control_law.pilot_lat = c.aileron;
  inputs.control_law.pilot_yaw = c.rudder;
}

// The patch of a braked wheel that has stopped (within the viscous band) is pushed along by
// what it rolls in this step; a wheel that rolls faster, unbraked or off the ground lets go.
// Beyond the hold's travel the tyre slides: the displacement stays at its limit.
void Simulation::Impl::update_brake_hold(const Loads& l) {
  for (std::size_t i = 0; i < vehicle.gear.size(); ++i) {
    const GearLeg& leg = vehicle.gear[i];
    const double brake = leg.brake == BrakeSide::kLeft ? s.applied.brake_left
                         : leg.brake == BrakeSide::kRight ? s.applied.brake_right : 0.0;
    const WheelLoad& w = l.wheels[i];
    const bool held = brake > 0 && leg.brake_friction > 0 && w.normal_force > 0 &&
                      std::abs(w.rolling_speed) < kFrictionSlipSpeed;
    s.brake_hold[i] = held ? std::clamp(s.brake_hold[i] + w.rolling_speed * dt, -kBrakeHoldTravel, kBrakeHoldTravel) : 0.0;
  }
}

// A DAVE-ML vehicle's control law has its own autopilot (F16_control.dml: altitude, airspeed,
// course). While ours is engaged its guidance (route legs, turn leads, cross-track correction)
// sets that autopilot's commands; released, the law's autopilot is released with it.
void Simulation::Impl::steer_control_law(const AutopilotSensors& sensed) {
  const AutopilotStatus& st = s.autopilot.status();
  if (!s.autopilot.engaged()) {
    if (s.law_flown_by_autopilot) s.law.autopilot = false;
    s.law_flown_by_autopilot = false;
    return;
  }
  const double eas_ratio = std::sqrt(model.air(sensed.altitude).density_kg_m3 / model.air(0.0).density_kg_m3);
  s.law.autopilot = s.law.stability_augmentation = true;
  s.law.altitude_command = st.altitude_hold ? st.target_altitude : sensed.altitude;
  s.law.airspeed_command = (st.airspeed_hold ? st.target_airspeed : sensed.airspeed) * eas_ratio;
  s.law.course_command = st.heading_hold ? st.target_heading : sensed.euler.yaw;
  s.law.lateral_deviation = 0;  // the course already carries our cross-track correction
  s.law_flown_by_autopilot = true;
}

AutopilotSensors Simulation::Impl::sensors(const Loads& k, double density) const {
  AutopilotSensors a;
  const Eigen::Vector2d ne = north_east(s.x, k);
  a.position_ned = {ne.x(), ne.y(), -k.geodetic.altitude};
  a.altitude = k.geodetic.altitude;
  a.vertical_speed = -k.v_ned.z();
  a.euler = euler_from_dcm(k.c_ned_body);
  a.omega_body = k.omega_earth_body;
  a.v_ned = k.v_ned;
  const Eigen::Vector3d v_air = k.c_ned_body.transpose() * (k.v_ned - options.wind_ned) - s.turbulence.gust().velocity_body;
  a.airspeed = v_air.norm();
  a.alpha = fast_atan2(v_air.z(), v_air.x());
  a.beta = fast_atan2(v_air.y(), std::sqrt(v_air.x() * v_air.x() + v_air.z() * v_air.z()));
  a.dynamic_pressure = 0.5 * density * a.airspeed * a.airspeed;
  a.gravity = k.gravity;
  a.on_ground = s.events.on_ground;
  if (!std::isnan(s.terrain_known[0])) a.height_agl = k.geodetic.altitude - s.terrain_known[0];
  return a;
}

void Simulation::Impl::crash(CrashReason reason, std::string detail) {
  s.events.crashed = true;
  s.events.reason = reason;
  s.events.detail = std::move(detail);
}

void Simulation::step() {
  Impl& m = *impl_;
  if (m.s.events.crashed) return;
  m.outputs_valid = false;
  // The step's kinematics serve the sensors and then the first stage's derivatives.
  m.model.kinematics(m.s.time, m.s.x, m.loads);
  m.s.applied = m.s.pilot;
  const AutopilotSensors sensed = m.sensors(m.loads, m.model.air(m.loads.geodetic.altitude).density_kg_m3);
  if (m.model.has_control_law()) {
    Controls guidance_only = m.s.applied;  // the vehicle's own control law flies the targets
    m.s.autopilot.update(sensed, m.dt, guidance_only);
    m.steer_control_law(sensed);
  } else {
    m.s.autopilot.update(sensed, m.dt, m.s.applied);
  }
  m.s.gear_previous = m.s.actuators.gear();
  m.s.surfaces_previous = m.s.surfaces;
  m.s.actuators.advance(m.s.applied, m.dt, m.s.events.on_ground);
  m.sample_terrain(m.loads);
  const double agl = std::isnan(m.s.terrain_known[0]) ? 1e9 : m.loads.geodetic.altitude - m.s.terrain_known[0];
  m.s.turbulence.step(m.dt, sensed.airspeed, agl);
  m.fill_inputs();

  StateVector k1;
  m.model.derivatives_after_kinematics(m.s.x, m.inputs, k1, m.loads);
  m.detect_events(m.loads);
  if (m.s.events.crashed) return;
  m.update_brake_hold(m.loads);
  const StateVector before = m.s.x;
  m.inputs.hold_control_law = true;  // k1 ran the law; the later stages hold its commands
  integrate_step(m.options.integrator, m.model, m.inputs, m.s.time, m.dt, k1, m.s.x);
  m.inputs.hold_control_law = false;
  if (!m.s.x.allFinite()) {
    m.s.x = before;
    m.crash(CrashReason::kNumericalFailure, "the state stopped being finite; the flight was stopped");
    return;
  }
  m.s.x_previous = before;
  ++m.s.steps;
  m.s.time = static_cast<double>(m.s.steps) * m.dt;
}

int Simulation::advance(double elapsed) {
  Impl& m = *impl_;
  if (!(elapsed > 0)) return 0;
  m.s.remainder += std::min(elapsed, kMaxAdvance);
  int steps = 0;
  // A remainder within rounding of a whole step counts as one (2.5 + 0.5 steps make 3).
  while (m.s.remainder >= m.dt * (1 - 1e-9)) {
    step();
    m.s.remainder = std::max(m.s.remainder - m.dt, 0.0);
    ++steps;
  }
  return steps;
}

Snapshot Simulation::save() const { return Snapshot(std::make_shared<const Snapshot::Data>(impl_->s)); }

void Simulation::restore(const Snapshot& snapshot) {
  assert(snapshot.data().owner_vehicle == impl_.get());
  impl_->s = snapshot.data();
  impl_->outputs_valid = false;
}

}  // namespace fvss::fdm
