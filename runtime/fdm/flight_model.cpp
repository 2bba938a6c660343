#include "runtime/fdm/flight_model.h"

#include <algorithm>
#include <cmath>

#include "runtime/fdm/rotation.h"

namespace fvss::fdm {
namespace {

// C_frame_body of an unnormalised quaternion: an RK stage's q is off unit length by rounding.
Eigen::Matrix3d dcm_of(const StateVector& x) {
  const Eigen::Quaterniond q = attitude_quaternion(x);
  return dcm_from_quaternion(q) * (1.0 / q.squaredNorm());
}

}  // namespace

FlightModel::FlightModel(const Vehicle& vehicle, EarthModel earth) : vehicle_(vehicle), earth_(earth) {
  inertia_inverse_ = vehicle_.mass.inertia.inverse();
  const Eigen::Vector3d& cg = vehicle_.mass.cg;
  aero_arm_ = vehicle_.aero.reference.aero_reference_point - cg;
  if (vehicle_.powerplant) propeller_arm_ = vehicle_.powerplant->propeller.position - cg;
  int retractable = 0;
  for (const GearLeg& g : vehicle_.gear) {
    legs_.push_back(g.position - cg);
    retractable += g.retractable ? 1 : 0;
  }
  retractable_share_ = retractable > 0 ? 1.0 / retractable : 0.0;
  for (const StructurePoint& p : vehicle_.structure) structure_.push_back(p.position - cg);
  scratch_.wheels.resize(legs_.size());
  if (vehicle_.daveml) airframe_ = *vehicle_.daveml;
  sea_level_density_ = atmosphere_(0.0).density_kg_m3;
}

// The air data a DAVE-ML model reads, from the quantities of this evaluation.
daveml::FlightSignals FlightModel::airframe_signals(const Loads& l, const Eigen::Vector3d& rates,
                                                    bool hold_control_law) const {
  daveml::FlightSignals s;
  const Eigen::Vector3d& va = l.v_air_body;
  s.airspeed = va.norm();
  s.alpha = std::atan2(va.z(), va.x());
  s.beta = s.airspeed > 0 ? std::asin(std::clamp(va.y() / s.airspeed, -1.0, 1.0)) : 0.0;
  s.rates = rates;
  s.altitude = l.geodetic.altitude;
  s.mach = s.airspeed / l.speed_of_sound;
  s.dynamic_pressure = 0.5 * l.density * s.airspeed * s.airspeed;
  s.equivalent_airspeed = s.airspeed * std::sqrt(l.density / sea_level_density_);
  // Euler angles only for a model that reads them (the F-16's control law, which runs once a
  // step): the held stages skip three arc tangents.
  if (airframe_->reads_attitude(hold_control_law)) {
    const EulerAngles e = euler_from_dcm(l.c_ned_body);
    s.roll = e.roll;
    s.pitch = e.pitch;
    s.heading = e.yaw;
  }
  s.latitude = l.geodetic.latitude;
  s.longitude = l.geodetic.longitude;
  return s;
}

void FlightModel::kinematics(double t, const StateVector& x, Loads& l) const {
  const Eigen::Matrix3d c_frame_body = dcm_of(x);
  l.c_frame_body = c_frame_body;
  const Eigen::Vector3d r = position(x);
  const Eigen::Vector3d v = velocity(x);
  const Eigen::Vector3d w = omega(x);
  if (earth_ == EarthModel::kFlat) {
    l.c_ned_body = c_frame_body;
    l.geodetic = Geodetic{0.0, 0.0, -r.z()};
    l.v_ned = v;
    l.omega_earth_body = w;
    l.gravity_frame = Eigen::Vector3d(0.0, 0.0, kStandardGravity);
    l.gravity = kStandardGravity;
    return;
  }
  // The NED frame in ECI axes is the ECEF one at the inertial longitude (longitude + omega_e t):
  // the Earth's turn is a rotation about z, which latitude and height do not see. So the frame
  // comes straight from the ECI position, with no ECEF rotation matrix to build or multiply.
  const GeodeticTrig place = geodetic_trig_from_ecef(r);
  l.geodetic = place.geodetic;
  l.geodetic.longitude = wrap_pi(place.geodetic.longitude - wgs84::kRotationRate * t);
  const Eigen::Matrix3d c_ned_eci = ecef_from_ned(place).transpose();
  l.c_ned_body = c_ned_eci * c_frame_body;
  const Eigen::Vector3d earth_rate_eci(0.0, 0.0, wgs84::kRotationRate);
  l.v_ned = c_ned_eci * (v - earth_rate_eci.cross(r));
  l.omega_earth_body = w - c_frame_body.transpose() * earth_rate_eci;
  l.gravity_frame = gravitation_j2(r);
  l.gravity = l.gravity_frame.norm();
}

void FlightModel::derivatives(double t, const StateVector& x, const StepInputs& in, StateVector& dx, Loads* loads) {
  Loads& l = loads ? *loads : scratch_;
  kinematics(t, x, l);
  derivatives_after_kinematics(x, in, dx, l);
}

void FlightModel::derivatives_after_kinematics(const StateVector& x, const StepInputs& in, StateVector& dx, Loads& l) {
  const Eigen::Matrix3d& c_frame_body = l.c_frame_body;
  const Eigen::Matrix3d c_body_ned = l.c_ned_body.transpose();
  const Eigen::Vector3d w = omega(x);
  const double mass = vehicle_.mass.mass;

  const AtmosphereSample air = atmosphere_(l.geodetic.altitude);
  l.density = air.density_kg_m3;
  l.speed_of_sound = air.speed_of_sound_m_s;
  l.pressure = air.pressure_Pa;
  l.temperature = air.temperature_K;

  const Eigen::Vector3d v_body = c_body_ned * l.v_ned;
  l.v_air_body = v_body - c_body_ned * in.wind_ned - in.gust_body;

  // Gear first: the retracted legs' drag share is part of the aerodynamics.
  double gear_extension = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  if (!legs_.empty()) {
    const BodyKinematics k = body_kinematics(l.c_ned_body, l.geodetic.altitude, v_body, l.omega_earth_body);
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      const GearLeg& leg = vehicle_.gear[i];
      if (leg.retractable) gear_extension += in.gear_extension[i] * retractable_share_;
      WheelLoad& wl = l.wheels[i];
      if (in.gear_extension[i] < 1.0 || std::isnan(in.terrain_height[i])) {
        wl = WheelLoad{};
        continue;
      }
      const double brake = leg.brake == BrakeSide::kLeft ? in.brake_left
                           : leg.brake == BrakeSide::kRight ? in.brake_right : 0.0;
      const double hold = i < in.brake_hold.size() ? in.brake_hold[i] : 0.0;
      wl = wheel_load(leg, legs_[i], k, in.terrain_height[i], brake, leg.steerable ? in.steering : Eigen::Vector2d::UnitX(),
                      hold);
      force += wl.force_body;
      moment += wl.moment_body;
    }
  }

  l.propulsion = PropulsionOutput{};
  if (vehicle_.powerplant) {
    const Powerplant& pp = *vehicle_.powerplant;
    PropulsionInput pin{in.throttle, in.ignition, x[state_index::kEngineSpeed], l.density,
                        l.v_air_body.dot(pp.propeller.axis)};
    l.propulsion = propulsion(pp, pin, propeller_cursors_);
    const Eigen::Vector3d thrust = l.propulsion.thrust * pp.propeller.axis;
    force += thrust;
    moment += propeller_arm_.cross(thrust) - pp.propeller.rotation * l.propulsion.engine_torque * pp.propeller.axis;
  }

  AeroInput ain{l.v_air_body, l.omega_earth_body - in.gust_rate_body, l.density, in.surfaces, gear_extension};
  // A DAVE-ML vehicle has no parametric aerodynamics: its air data come from the airframe below.
  l.aero = airframe_ && !vehicle_.aero.present ? AeroOutput{} : aerodynamic_loads(vehicle_.aero, ain, aero_cursors_);
  force += l.aero.force_body;
  if (airframe_) {
    // Rates relative to the air mass (the Earth in still air), for the damping terms and the SAS
    // alike. Measured: so fed, the bare F-16 follows NASA's reference of case 11 to 2e-5 deg of
    // pitch over 180 s; fed the NED-relative rates (less the transport rate) it drifts 0.08 deg.
    const daveml::FlightSignals signals = airframe_signals(l, ain.omega_air_body, in.hold_control_law);
    l.airframe = airframe_->evaluate(signals, in.control_law, in.hold_control_law);
    l.aero.airspeed = signals.airspeed;
    l.aero.alpha = signals.alpha;
    l.aero.beta = signals.beta;
    l.aero.dynamic_pressure = signals.dynamic_pressure;
    l.propulsion.thrust = l.airframe.thrust;
    force += l.airframe.force;
  }

  // The alpha-dot loop, solved exactly: alpha_dot = alpha_dot_0 / (1 + L_alpha_dot / (m |u,w|)).
  const Eigen::Vector3d& gravity_frame = l.gravity_frame;
  const Eigen::Vector3d gravity_body = c_frame_body.transpose() * gravity_frame;
  const Eigen::Vector3d& va = l.v_air_body;
  const Eigen::Vector3d accel_air = force / mass + gravity_body - l.omega_earth_body.cross(va + in.gust_body);
  const double v_min = vehicle_.aero.min_airspeed;
  const double uw = std::max(std::sqrt(va.x() * va.x() + va.z() * va.z()), v_min);
  const double alpha_dot0 = (va.x() * accel_air.z() - va.z() * accel_air.x()) / (uw * uw);
  l.alpha_dot = alpha_dot0 / (1.0 + l.aero.lift_per_alpha_dot / (mass * uw));
  const Eigen::Vector3d lift_lag = l.aero.lift_per_alpha_dot * l.alpha_dot * l.aero.lift_direction_body;
  l.aero_force_body = l.aero.force_body + lift_lag;
  l.aero_moment_body = l.aero.moment_body + Eigen::Vector3d(0.0, l.aero.pitch_per_alpha_dot * l.alpha_dot, 0.0) +
                       aero_arm_.cross(l.aero_force_body);
  force += lift_lag;
  moment += l.aero_moment_body;
  if (airframe_) {
    moment += l.airframe.moment;
    l.aero_force_body += l.airframe.aero_force;
    l.aero_moment_body += l.airframe.aero_moment;
  }
  l.air_acceleration_body = accel_air + lift_lag / mass;
  l.specific_force_body = force / mass;

  // Equations of motion.
  dx.segment<3>(state_index::kPosition) = velocity(x);
  dx.segment<3>(state_index::kVelocity) = c_frame_body * l.specific_force_body + gravity_frame;
  dx.segment<4>(state_index::kAttitude) = quaternion_rate(attitude(x), w);
  Eigen::Vector3d h = vehicle_.mass.inertia * w;
  if (vehicle_.powerplant) {
    const Powerplant& pp = *vehicle_.powerplant;
    h += pp.propeller.rotation * pp.engine.inertia * std::max(x[state_index::kEngineSpeed], 0.0) * pp.propeller.axis;
  }
  dx.segment<3>(state_index::kOmega) = inertia_inverse_ * (moment - w.cross(h));
  dx[state_index::kEngineSpeed] = l.propulsion.engine_acceleration;
  dx[state_index::kPropellerAngle] = std::max(x[state_index::kEngineSpeed], 0.0);
}

}  // namespace fvss::fdm
