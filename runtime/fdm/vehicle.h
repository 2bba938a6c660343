// The typed definition of a rigid vehicle, in SI units (angles in radians), body axes
// x forward, y right, z down. Positions are in the vehicle's reference frame (same axes, any
// origin); the model works relative to the centre of mass. Files in data/aircraft/ are parsed
// into this by runtime/fdm_io/vehicle_file.h; validate() checks it is physically meaningful.
//
// Aerodynamic coefficients follow the seed's equations (1), (2): forces q S C and moments
// q S b C (roll, yaw) and q S c C (pitch) about the aerodynamic reference point, with
// stability and control derivatives per radian and rates non-dimensionalised as p b/2V,
// q c/2V, r b/2V, alpha_dot c/2V. Control deflections use the aerodynamic sign convention:
// elevator trailing edge down, aileron right trailing edge down, rudder trailing edge left.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/table.h"

namespace fvss::fdm {

namespace daveml {
class Airframe;
}

struct MassProperties {
  double mass = 0;  // kg
  // Full inertia tensor about the centre of mass in body axes, kg m^2:
  // [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]] with Ixz = integral of x z dm.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();  // m, reference frame
};

struct ReferenceGeometry {
  double wing_area = 0;  // S, m^2
  double span = 0;       // b, m
  double chord = 0;      // mean aerodynamic chord c, m
  Eigen::Vector3d aero_reference_point = Eigen::Vector3d::Zero();  // m, reference frame
};

struct LiftCoefficients {
  Table1D alpha;  // CL(alpha): the lift curve with its stall; alpha in rad
  double q = 0, alpha_dot = 0, elevator = 0, flaps = 0;
};
struct DragCoefficients {
  double cd0 = 0;      // drag at zero lift
  double induced = 0;  // K of CD = cd0 + K CL^2 (drag due to lift)
  Table1D alpha;       // additional drag by alpha (separated flow past the stall); may be empty
  double flaps = 0, gear = 0;  // per rad of flap, per unit of gear extension
};
struct LateralCoefficients {  // side force CY, rolling Cl or yawing Cn
  double beta = 0, p = 0, r = 0, aileron = 0, rudder = 0;
};
struct PitchCoefficients {
  double cm0 = 0, alpha = 0;  // used when alpha_table is empty
  Table1D alpha_table;        // Cm(alpha), replaces cm0 + alpha * Cm_alpha when present
  double q = 0, alpha_dot = 0, elevator = 0, flaps = 0;
};

struct Aerodynamics {
  bool present = false;  // a vehicle without aerodynamics (NASA's dragless sphere) feels none
  ReferenceGeometry reference;
  LiftCoefficients lift;
  DragCoefficients drag;
  LateralCoefficients side;
  PitchCoefficients pitch;
  LateralCoefficients roll, yaw;
  // Rates are non-dimensionalised by max(V, this): NASA's models guard V = 0 with 0.5 ft/s.
  double min_airspeed = 0.1524;  // m/s
};

struct ControlSurfaces {
  double elevator_up = 0, elevator_down = 0;  // rad, full stick back / forward
  double aileron = 0, rudder = 0;             // rad, full deflection either way
  double flaps_full = 0;                      // rad
  double flap_time = 1;                       // s, from up to full
  double steering = 0;                        // rad, nose-wheel at full command
};

struct Engine {  // a piston engine: power falls with density altitude (Gagg-Ferrar)
  double max_power = 0;       // W, shaft power at sea level, full throttle, rated speed
  double rated_speed = 0;     // rad/s
  double friction_fraction = 0.1;  // friction power at rated speed, fraction of max_power
  double idle_fraction = 0.08;     // fraction of full-throttle indicated power at closed throttle
  double inertia = 0;         // kg m^2, engine and propeller about the shaft
};
struct Propeller {
  double diameter = 0;  // m
  Table1D thrust_coefficient;  // CT(J), thrust = CT rho n^2 D^4, J = V/(n D)
  Table1D power_coefficient;   // CP(J), power = CP rho n^3 D^5
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // hub, reference frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();     // thrust direction, unit, body
  double rotation = 1;  // +1: clockwise seen from the cockpit (right-handed about axis), -1
};
struct Powerplant {
  Engine engine;
  Propeller propeller;
};

enum class BrakeSide { kNone, kLeft, kRight };

struct GearLeg {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // wheel contact point, leg extended, uncompressed
  double spring = 0;            // N/m
  double damping = 0;           // N s/m
  double stroke = 0;            // m of travel before the leg bottoms out (a crash)
  double rolling_friction = 0;  // coefficient, free rolling
  double side_friction = 0;     // coefficient, sideways
  double brake_friction = 0;    // coefficient added at full brake
  BrakeSide brake = BrakeSide::kNone;
  bool steerable = false;
  bool retractable = false;
};

// A point of the structure (wing tip, tail, belly, propeller tip): touching the ground is a crash.
struct StructurePoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct Limits {
  double max_sink_rate = 3.0;     // m/s at touchdown before the gear fails
  double max_load_factor = 5.7;   // g, ultimate, positive
  double min_load_factor = -3.0;  // g, ultimate, negative
  double max_airspeed = 0;        // m/s true airspeed of structural failure; 0: none
};

struct GearTimes {
  double door = 1.0;    // s for a door to open or close
  double travel = 6.0;  // s for a leg to extend or retract
};

// Gains of the autopilot (autopilot.h), per vehicle. Elevator and aileron gains are per unit of
// normalised control at the reference dynamic pressure and scheduled as q_ref / q.
struct AutopilotGains {
  double reference_dynamic_pressure = 2192;  // Pa (250 km/h at 3000 m)
  double altitude_to_climb = 0.15;       // (m/s) per m
  double max_climb_rate = 5.0;           // m/s
  double climb_to_pitch_integral = 0.02; // rad per (m/s s)
  double pitch = 2.0;                    // elevator per rad of pitch error
  double pitch_integral = 0.5;           // elevator per rad s
  double pitch_rate = 0.6;               // elevator per rad/s
  double heading_to_roll = 1.2;          // rad of roll per rad of heading error
  double max_roll = 0.44;                // rad (25 deg)
  double roll = 1.5;                     // aileron per rad of roll error
  double roll_integral = 0.3;            // aileron per rad s (trims out the propeller's torque)
  double roll_rate = 0.3;                // aileron per rad/s
  double sideslip = 2.0;                 // rudder per rad of sideslip
  double yaw_rate = 0.3;                 // rudder per rad/s of yaw rate beyond the turn's
  double airspeed = 0.08;                // throttle per m/s
  double airspeed_integral = 0.02;       // throttle per m
  double route_lookahead = 600;          // m: the cross-track correction's distance
  double waypoint_radius = 250;          // m: a waypoint is reached within it
};

struct Vehicle {
  std::string name;
  MassProperties mass;
  Aerodynamics aero;
  ControlSurfaces surfaces;
  std::optional<Powerplant> powerplant;
  std::vector<GearLeg> gear;
  GearTimes gear_times;
  std::vector<StructurePoint> structure;
  Limits limits;
  AutopilotGains autopilot;
  // Aerodynamics, propulsion and control laws as DAVE-ML models (daveml/airframe.h), in place of
  // `aero` and `powerplant` (then absent); `mass` is then the mass model's.
  std::shared_ptr<const daveml::Airframe> daveml;
};

// Physical sanity: positive mass, a positive definite inertia obeying the triangle
// inequalities, positive reference lengths when aerodynamic, monotonic tables, finite numbers.
// The message names the quantity at fault.
Status validate(const Vehicle& v);

}  // namespace fvss::fdm
