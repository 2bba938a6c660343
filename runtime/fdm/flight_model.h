// The equations of motion: given the state and the inputs held over a step, the state's rate
// of change. This is the function the integrators, the trim and the linearisation call.
//   translation (3): m dv/dt = C_frame_body F_body + m g(r)     (the seed's eq. (3) in vector form)
//   rotation (4)/(5): I domega/dt = M - omega x (I omega + h_rotor)  (full tensor, products included)
//   attitude (9):    dq/dt = 1/2 q (x) omega
//   engine:          I_e dOmega/dt = Q_engine - Q_propeller
// On the flat Earth the frame is NED and inertial; on WGS-84 it is ECI and the Earth-relative
// quantities (air data, gear, Euler angles) are formed from the rotating Earth.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "runtime/fdm/aerodynamics.h"
#include "runtime/fdm/atmosphere.h"
#include "runtime/fdm/daveml/airframe.h"
#include "runtime/fdm/earth.h"
#include "runtime/fdm/gear.h"
#include "runtime/fdm/propulsion.h"
#include "runtime/fdm/state.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

// Held constant over one step (zero-order hold), filled by the Simulation before the step.
struct StepInputs {
  SurfaceDeflections surfaces;
  double throttle = 0;
  bool ignition = true;
  double brake_left = 0, brake_right = 0;  // 0..1
  Eigen::Vector2d steering = Eigen::Vector2d::UnitX();  // (cos, sin) of the nose wheel's angle
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();        // m/s, velocity of the air mass
  Eigen::Vector3d gust_body = Eigen::Vector3d::Zero();       // m/s, turbulence, body axes
  Eigen::Vector3d gust_rate_body = Eigen::Vector3d::Zero();  // rad/s, turbulence rotation
  std::vector<double> gear_extension;  // per leg, 0..1; a leg bears load only when fully down
  std::vector<double> terrain_height;  // per leg, m MSL under the wheel; NaN: unknown (no contact)
  std::vector<double> brake_hold;      // per leg, m: a stopped braked wheel's patch travel (gear.h); may be empty
  daveml::ControlLawInputs control_law;  // pilot and autopilot inputs of a DAVE-ML control law
  // The DAVE-ML control law keeps the outputs of its last evaluation instead of running again.
  // The simulation sets it for a step's later integration stages: the law runs once a step, at
  // its start, as a flight control computer samples its inputs once a frame, and holds its
  // commands through the step (the aerodynamics still see every stage's state).
  bool hold_control_law = false;
};

// The intermediate quantities of one evaluation, for outputs and event detection.
struct Loads {
  Geodetic geodetic;  // latitude/longitude only on WGS-84; altitude always
  Eigen::Matrix3d c_ned_body = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d c_frame_body = Eigen::Matrix3d::Identity();  // integration frame (NED or ECI) from body
  Eigen::Vector3d gravity_frame = Eigen::Vector3d::Zero();     // m/s^2, gravitation in the integration frame
  Eigen::Vector3d v_ned = Eigen::Vector3d::Zero();      // Earth-relative
  Eigen::Vector3d v_air_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_earth_body = Eigen::Vector3d::Zero();
  double gravity = 0;  // m/s^2, magnitude
  double density = 0, speed_of_sound = 0, pressure = 0, temperature = 0;
  AeroOutput aero;
  double alpha_dot = 0;
  Eigen::Vector3d air_acceleration_body = Eigen::Vector3d::Zero();  // m/s^2, d(v_air_body)/dt (steady wind)
  PropulsionOutput propulsion;
  std::vector<WheelLoad> wheels;                                   // per leg
  Eigen::Vector3d aero_force_body = Eigen::Vector3d::Zero();       // N, alpha-dot part included
  Eigen::Vector3d aero_moment_body = Eigen::Vector3d::Zero();      // N m about the centre of mass
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();   // m/s^2, all but gravity
  daveml::AirframeLoads airframe;  // a DAVE-ML vehicle's loads (zero otherwise), part of the above
};

class FlightModel {
 public:
  FlightModel(const Vehicle& vehicle, EarthModel earth);

  const Vehicle& vehicle() const { return vehicle_; }
  EarthModel earth() const { return earth_; }
  int leg_count() const { return static_cast<int>(vehicle_.gear.size()); }
  // Positions relative to the centre of mass, body axes.
  const Eigen::Vector3d& leg_position(int i) const { return legs_[i]; }
  const std::vector<Eigen::Vector3d>& structure_positions() const { return structure_; }

  // dx/dt at time t (t matters on the rotating Earth only). `loads` may be null.
  void derivatives(double t, const StateVector& x, const StepInputs& in, StateVector& dx, Loads* loads);
  // The same when `loads` already holds kinematics(t, x): a step's first stage, whose kinematics
  // the autopilot's sensors read before it (on WGS-84 the geometry is a fifth of an evaluation).
  void derivatives_after_kinematics(const StateVector& x, const StepInputs& in, StateVector& dx, Loads& loads);

  // The Earth-relative frame quantities alone (no forces): for outputs and placement.
  void kinematics(double t, const StateVector& x, Loads& loads) const;
  // The tabulated US76 atmosphere the model flies in.
  AtmosphereSample air(double altitude) const { return atmosphere_(altitude); }
  bool has_control_law() const { return airframe_ && airframe_->has_control_law(); }
  bool law_trims_throttle() const { return airframe_ && airframe_->law_trims_throttle(); }

 private:
  daveml::FlightSignals airframe_signals(const Loads& l, const Eigen::Vector3d& rates, bool hold_control_law) const;

  Vehicle vehicle_;
  EarthModel earth_;
  Eigen::Matrix3d inertia_inverse_;
  Eigen::Vector3d aero_arm_ = Eigen::Vector3d::Zero();       // reference point - cg
  Eigen::Vector3d propeller_arm_ = Eigen::Vector3d::Zero();  // hub - cg
  std::vector<Eigen::Vector3d> legs_;
  std::vector<Eigen::Vector3d> structure_;
  double retractable_share_ = 0;  // 1 / number of retractable legs (0: none)
  AtmosphereTable atmosphere_;
  AeroCursors aero_cursors_;
  PropellerCursors propeller_cursors_;
  std::optional<daveml::Airframe> airframe_;  // this model's own copy: evaluation writes its slots
  double sea_level_density_ = 0;
  Loads scratch_;  // used when the caller wants no loads, so evaluation never allocates
};

}  // namespace fvss::fdm
