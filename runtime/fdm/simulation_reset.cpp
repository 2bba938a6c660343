// Simulation::reset: from an initial condition (trimmed, on the ground, or as given) or a
// full initial state to the integrated state, with every input checked first.
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "runtime/fdm/atmosphere.h"
#include "runtime/fdm/initial_state.h"
#include "runtime/fdm/trim_control_law.h"
#include "runtime/fdm/simulation_impl.h"

namespace fvss::fdm {
namespace {

constexpr double kRpm = 2 * std::numbers::pi / 60.0;  // rad/s per rpm

bool finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool finite(const Controls& c) {
  return finite({c.elevator, c.aileron, c.rudder, c.throttle, c.flaps, c.brake_left, c.brake_right, c.steering});
}

Status check(const InitialCondition& ic) {
  if (!finite({ic.north, ic.east, ic.altitude, ic.heading, ic.pitch, ic.roll, ic.airspeed, ic.alpha, ic.beta,
               ic.engine_rpm, ic.flight_path_angle, ic.turn_rate}) ||
      !ic.omega_body.allFinite() || !finite(ic.controls))
    return Error{"initial condition holds a non-finite number"};
  if (std::abs(ic.north) > 1e7 || std::abs(ic.east) > 1e7) return Error{"initial position is more than 10000 km from the origin"};
  if (ic.altitude < -500 || ic.altitude > 80000) return Error{"initial altitude must be within [-500, 80000] m MSL"};
  if (ic.airspeed < 0 || ic.airspeed > 1500) return Error{"initial airspeed must be within [0, 1500] m/s"};
  if (std::abs(ic.pitch) > std::numbers::pi / 2 + 1e-9) return Error{"initial pitch must be within +-90 deg"};
  if (std::abs(ic.alpha) >= std::numbers::pi / 2 || std::abs(ic.beta) >= std::numbers::pi / 2)
    return Error{"initial alpha and beta must be within +-90 deg"};
  if (ic.omega_body.norm() > 20) return Error{"initial body rates beyond 20 rad/s"};
  if (std::abs(ic.flight_path_angle) > 1.2) return Error{"flight-path angle must be within +-69 deg"};
  if (std::abs(ic.turn_rate) > 1.0) return Error{"turn rate must be within +-1 rad/s"};
  return Ok{};
}

Status check(const InitialState& s) {
  if (!finite({s.position.latitude, s.position.longitude, s.position.altitude, s.north, s.east, s.attitude.yaw,
               s.attitude.pitch, s.attitude.roll, s.engine_rpm}) ||
      !s.v_body.allFinite() || !s.omega_body.allFinite() || !finite(s.controls))
    return Error{"initial state holds a non-finite number"};
  if (std::abs(s.position.latitude) > std::numbers::pi / 2) return Error{"initial latitude beyond +-90 deg"};
  if (s.position.altitude < -500 || s.position.altitude > 80000) return Error{"initial altitude must be within [-500, 80000] m"};
  if (s.v_body.norm() > 1500) return Error{"initial speed beyond 1500 m/s"};
  if (s.omega_body.norm() > 20) return Error{"initial body rates beyond 20 rad/s"};
  if (s.engine_rpm < 0 || s.engine_rpm > 20000) return Error{"initial engine rpm must be within [0, 20000]"};
  return Ok{};
}

// Static equilibrium on linear springs (small angles): height, pitch and roll at which the
// legs carry the weight with no moment about the centre of mass.
Result<EulerAngles> stand_on_gear(const FlightModel& model, double terrain, double heading, double& altitude) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  const Vehicle& v = model.vehicle();
  for (int i = 0; i < model.leg_count(); ++i) {
    const Eigen::Vector3d& r = model.leg_position(i);
    const double k = v.gear[i].spring;
    // compression = (terrain + z) - h - x theta + y phi; rows: force, pitch moment, roll moment.
    const Eigen::Vector3d row(-1.0, -r.x(), r.y());
    const Eigen::Vector3d weight(1.0, r.x(), r.y());
    a += k * weight * row.transpose();
    b += k * weight * -(terrain + r.z());
  }
  b.x() += v.mass.mass * kStandardGravity;
  Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
  if (model.leg_count() < 3 || !lu.isInvertible()) return Error{"the vehicle cannot stand on its gear (needs 3 legs not in a line)"};
  const Eigen::Vector3d hpr = lu.solve(b);
  for (int i = 0; i < model.leg_count(); ++i) {
    const Eigen::Vector3d& r = model.leg_position(i);
    const double compression = terrain + r.z() - hpr.x() - r.x() * hpr.y() + r.y() * hpr.z();
    if (!(compression > 0 && compression < v.gear[i].stroke))
      return Error{"gear leg '" + v.gear[i].name + "' cannot carry its share of the weight at rest"};
  }
  altitude = hpr.x();
  return EulerAngles{heading, hpr.y(), hpr.z()};
}

}  // namespace

StateVector Simulation::Impl::state_from(const InitialState& st) const {
  StateVector x = state_vector_of(st, options.earth);
  x[state_index::kEngineSpeed] = st.engine_rpm * kRpm;
  return x;
}

void Simulation::Impl::start(const StateVector& x, const Controls& c) {
  s.x = s.x_previous = x;
  s.steps = 0;
  s.time = 0;
  s.remainder = 0;
  s.pilot = s.applied = c;
  s.actuators.settle(c);
  s.gear_previous = s.actuators.gear();
  s.events = EventState{};
  std::fill(s.brake_hold.begin(), s.brake_hold.end(), 0.0);
  s.turbulence = DrydenTurbulence(options.turbulence, vehicle.aero.present ? vehicle.aero.reference.span : 1.0);
  s.autopilot = Autopilot(vehicle.autopilot);
  s.law_flown_by_autopilot = false;
  std::fill(s.terrain_known.begin(), s.terrain_known.end(), std::numeric_limits<double>::quiet_NaN());
  model.kinematics(0, s.x, kin);
  sample_terrain(kin);
  fill_inputs();
  s.surfaces_previous = s.surfaces;
  StateVector dx;
  model.derivatives(0, s.x, inputs, dx, &loads);
  for (const WheelLoad& w : loads.wheels) s.events.on_ground = s.events.on_ground || w.normal_force > 0;
  outputs_valid = false;
}

Status Simulation::reset(const InitialCondition& ic) {
  Impl& m = *impl_;
  if (auto st = check(ic); !st) return st;
  Controls c = clamped(ic.controls);
  m.trim.reset();
  InitialState st;
  st.north = ic.north;
  st.east = ic.east;
  st.attitude = {ic.heading, ic.pitch, ic.roll};
  st.omega_body = ic.omega_body;
  double altitude = ic.altitude;
  double engine_speed = ic.engine_rpm * kRpm;
  const Eigen::Matrix3d c_body_ned = quaternion_from_euler(st.attitude).toRotationMatrix().transpose();

  if (ic.on_ground) {
    const std::optional<double> ground = m.options.terrain ? m.options.terrain(ic.north, ic.east) : std::nullopt;
    if (!ground || !std::isfinite(*ground)) return Error{"the terrain height at the start position is unknown: cannot stand on it"};
    if (!c.gear_down) return Error{"a start on the ground needs the gear down"};
    auto attitude = stand_on_gear(m.model, *ground, ic.heading, altitude);
    if (!attitude) return attitude.take_error();
    st.attitude = *attitude;
    st.omega_body.setZero();
  } else if (ic.trim != TrimMode::kNone && m.model.has_control_law()) {
    // A DAVE-ML vehicle trims through its control law's trimmed positions (trim_control_law.h).
    if (ic.trim == TrimMode::kTurn) return Error{"a vehicle with a DAVE-ML control law trims in level or climbing flight, not in a turn"};
    ControlLawTrimTarget target;
    target.position = m.options.earth == EarthModel::kWgs84 ? m.map.geodetic_of(ic.north, ic.east, altitude)
                                                            : Geodetic{0, 0, altitude};
    target.heading = ic.heading;
    target.airspeed = ic.airspeed;
    target.flight_path_angle = ic.trim == TrimMode::kClimb ? ic.flight_path_angle : 0.0;
    target.wind_ned = m.options.wind_ned;
    auto t = trim_control_law(m.model, target);
    if (!t) {
      char where[96];
      std::snprintf(where, sizeof where, "trim at %.2f m/s (%.1f km/h), %.1f m: ", ic.airspeed, ic.airspeed * 3.6, ic.altitude);
      return Error{where + t.error()};
    }
    InitialState trimmed = t->state;
    trimmed.north = ic.north;
    trimmed.east = ic.east;
    trimmed.controls = c;
    // The stick and pedals centred on the law's trim; the throttle lever at the trimmed throttle.
    trimmed.controls.elevator = trimmed.controls.aileron = trimmed.controls.rudder = 0;
    trimmed.controls.throttle = t->state.controls.throttle;
    // The trimmed positions, with the stability augmentation on (the bare F-16 is for check
    // cases), set before the start so its first loads already fly them.
    const daveml::ControlLawInputs before = m.s.law;
    m.s.law = t->law;
    m.s.law.stability_augmentation = true;
    m.s.law.airspeed_command = t->equivalent_airspeed;
    m.s.law.altitude_command = altitude;
    m.s.law.course_command = ic.heading;
    if (auto s = reset(trimmed); !s) {
      m.s.law = before;
      return s;
    }
    m.control_law_trim = *t;
    return Ok{};
  } else if (ic.trim != TrimMode::kNone) {
    TrimTarget target{ic.airspeed, ic.altitude, ic.heading, ic.trim == TrimMode::kClimb ? ic.flight_path_angle : 0.0,
                      ic.trim == TrimMode::kTurn ? ic.turn_rate : 0.0, c.flaps * m.vehicle.surfaces.flaps_full, c.gear_down};
    if (ic.trim == TrimMode::kTurn && ic.turn_rate == 0) return Error{"a trimmed turn needs a non-zero turn rate"};
    FlightModel flat(m.vehicle, EarthModel::kFlat);
    auto t = fdm::trim(flat, target);
    if (!t) {
      char where[96];
      std::snprintf(where, sizeof where, "trim at %.2f m/s (%.1f km/h), %.1f m: ", ic.airspeed, ic.airspeed * 3.6, ic.altitude);
      return Error{where + t.error()};
    }
    const Eigen::Quaterniond q = attitude_quaternion(t->state);
    st.attitude = {ic.heading, t->pitch, t->roll};
    st.v_body = q.conjugate() * velocity(t->state) + q.conjugate() * m.options.wind_ned;
    st.omega_body = omega(t->state);
    engine_speed = t->engine_speed;
    c.elevator = t->controls.elevator;
    c.aileron = t->controls.aileron;
    c.rudder = t->controls.rudder;
    c.throttle = t->controls.throttle;
    m.trim = *t;
  } else {
    const Eigen::Vector3d v_air(std::cos(ic.alpha) * std::cos(ic.beta), std::sin(ic.beta),
                                std::sin(ic.alpha) * std::cos(ic.beta));
    st.v_body = ic.airspeed * v_air + c_body_ned * m.options.wind_ned;
  }
  if (engine_speed < 0 && m.vehicle.powerplant) {
    const AtmosphereSample air = standard_atmosphere(altitude);
    const Eigen::Vector3d v_air_body = st.v_body - c_body_ned * m.options.wind_ned;
    engine_speed = equilibrium_engine_speed(*m.vehicle.powerplant, c.throttle, c.ignition, air.density_kg_m3,
                                            v_air_body.dot(m.vehicle.powerplant->propeller.axis));
  }
  st.engine_rpm = std::max(engine_speed, 0.0) / kRpm;
  st.position = m.options.earth == EarthModel::kWgs84 ? m.map.geodetic_of(ic.north, ic.east, altitude)
                                                      : Geodetic{0, 0, altitude};
  st.controls = c;
  return reset(st);
}

Status Simulation::reset(const InitialState& st) {
  Impl& m = *impl_;
  if (auto s = check(st); !s) return s;
  InitialState local = st;
  if (m.options.earth == EarthModel::kWgs84) {
    const Eigen::Vector2d ne = m.map.north_east_of(st.position);
    local.north = ne.x();
    local.east = ne.y();
  }
  const StateVector x = m.state_from(local);
  // Starting inside the terrain would fire the gear like a catapult: refuse it.
  const std::optional<double> ground = m.options.terrain ? m.options.terrain(local.north, local.east) : std::nullopt;
  if (ground && std::isfinite(*ground)) {
    m.model.kinematics(0, x, m.kin);
    const BodyKinematics k = body_kinematics(m.kin.c_ned_body, m.kin.geodetic.altitude);
    double lowest = point_height(Eigen::Vector3d::Zero(), k, *ground);
    for (int i = 0; i < m.model.leg_count(); ++i)
      lowest = std::min(lowest, point_height(m.model.leg_position(i), k, *ground) + m.vehicle.gear[i].stroke);
    for (const Eigen::Vector3d& p : m.model.structure_positions()) lowest = std::min(lowest, point_height(p, k, *ground));
    if (lowest < 0)
      return Error{"the start position is " + std::to_string(m.kin.geodetic.altitude - *ground) +
                   " m above the terrain: part of the vehicle would be inside it"};
  }
  m.start(x, clamped(st.controls));
  return Ok{};
}

}  // namespace fvss::fdm
