// The flight model as the viewer and the tools use it: one vehicle flying at a fixed step.
//
//   auto vehicle = fvss::fdm_io::load_vehicle_file("data/aircraft/kitty_hawk_500.json");
//   SimulationOptions options;                 // 120 Hz RK4, flat Earth, calm air
//   options.terrain = [&](double n, double e) { return db.height(n, e); };  // optional
//   auto sim = Simulation::create(*vehicle, options);
//   InitialCondition ic;                        // local NED position, altitude MSL, heading,
//   ic.altitude = 3000; ic.airspeed = 250 / 3.6; ic.trim = TrimMode::kLevel;
//   if (auto s = sim->reset(ic); !s) ...        // errors name the cause
//   each frame: sim->set_controls(c); sim->advance(frame_seconds);
//               draw sim->interpolated() (between the last two steps, at the leftover time)
//
// The FDM steps at its own fixed rate, independent of the frame rate. Positions are local
// North-East-Down metres from the database origin (sea level below it); altitude is MSL.
// Angles are radians, speeds m/s, SI throughout. A crash freezes the vehicle and is reported
// with a reason; the model never produces NaN (non-finite input is rejected with an error).
// Earth-fixed: on WGS-84 the local frame is the tangent plane at the origin.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/autopilot.h"
#include "runtime/fdm/controls.h"
#include "runtime/fdm/daveml/airframe.h"
#include "runtime/fdm/earth.h"
#include "runtime/fdm/integrator.h"
#include "runtime/fdm/rotation.h"
#include "runtime/fdm/trim.h"
#include "runtime/fdm/initial_state.h"
#include "runtime/fdm/trim_control_law.h"
#include "runtime/fdm/turbulence.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

// Height of the terrain above MSL (m) at local north/east (m), or nullopt where unknown (not
// loaded). Called once per step under the centre of mass and, near the ground, under each
// wheel and structure point. Where it is unknown the last known height there is kept.
using TerrainHeight = std::function<std::optional<double>(double north, double east)>;

struct SimulationOptions {
  double step_rate = 120.0;  // Hz, >= 120 recommended; fixed, independent of the frame rate
  Integrator integrator = Integrator::kRk4;
  EarthModel earth = EarthModel::kFlat;
  Geodetic origin;  // the local frame's origin (latitude/longitude matter on WGS-84 only)
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();  // m/s, velocity of the air mass
  TurbulenceOptions turbulence;
  TerrainHeight terrain;  // empty: no ground anywhere (free flight)
};

enum class TrimMode { kNone, kLevel, kClimb, kTurn };

// Where and how a flight starts. Without trim the body velocity is (airspeed, 0, 0) rotated by
// the given alpha/beta, relative to the air, and the controls are as given.
struct InitialCondition {
  double north = 0, east = 0;  // m, local frame
  double altitude = 0;         // m MSL; ignored when on_ground
  double heading = 0;          // rad, true
  double pitch = 0, roll = 0;  // rad; replaced by the trim's when trimmed
  double airspeed = 0;         // m/s, true airspeed
  double alpha = 0, beta = 0;  // rad, used when not trimmed
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  // rad/s, w.r.t. the inertial frame
  double engine_rpm = -1;      // < 0: idle (ground) or the trim's
  TrimMode trim = TrimMode::kNone;
  double flight_path_angle = 0;  // rad, for kClimb
  double turn_rate = 0;          // rad/s, for kTurn, positive to the right
  bool on_ground = false;        // at rest on the terrain at (north, east), gear compressed
  Controls controls;             // initial pilot controls (the trim replaces its own axes)
};

enum class CrashReason {
  kNone,
  kHardLanding,         // sink rate at touchdown beyond the gear's limit
  kGearBottomed,        // a leg compressed beyond its stroke
  kStructureContact,    // a wing tip, tail, belly, propeller... touched the ground
  kTerrainImpact,       // the centre of mass went below the terrain (no gear there)
  kOverload,            // load factor beyond the ultimate limits
  kOverspeed,           // beyond the structural airspeed
  kNumericalFailure,    // the state stopped being finite (a safety net; should never fire)
};
const char* crash_reason_name(CrashReason r);

struct Touchdown {
  double time = 0;        // s
  double sink_rate = 0;   // m/s, downward, at first contact
  double airspeed = 0;    // m/s
  double ground_speed = 0;
};

struct GearLegOutput {
  double extension = 0;    // 0 up .. 1 down and locked
  double door = 0;         // 0 closed .. 1 open
  double compression = 0;  // m
  double normal_force = 0; // N
  bool in_contact = false;
};

// Everything a viewer shows, at one instant.
struct Outputs {
  double time = 0;  // s since reset
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();  // m, local frame, D = -altitude on flat Earth
  Geodetic geodetic;          // on WGS-84; on the flat Earth only altitude is meaningful
  double altitude = 0;        // m MSL
  std::optional<double> height_agl;  // m above the terrain under the centre of mass
  Eigen::Quaterniond q_body_to_ned = Eigen::Quaterniond::Identity();  // v_ned = q * v_body
  EulerAngles euler;          // yaw (heading), pitch, roll, rad
  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();       // m/s, Earth-relative, body axes
  Eigen::Vector3d v_ned = Eigen::Vector3d::Zero();        // m/s, Earth-relative
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();   // rad/s p, q, r (w.r.t. the Earth)
  Eigen::Vector3d omega_body_inertial = Eigen::Vector3d::Zero();  // rad/s (NASA's bodyAngularRateWrtEi)
  double gravity = 0;             // m/s^2, local gravitation (J2 on WGS-84)
  double airspeed = 0;            // m/s true
  double equivalent_airspeed = 0; // m/s (what an airspeed indicator shows, near enough)
  double alpha = 0, beta = 0;     // rad
  double alpha_dot = 0;           // rad/s
  double airspeed_rate = 0;       // m/s^2, dV/dt (eq. 12; the gusts' own rates excluded)
  double beta_dot = 0;            // rad/s
  double mach = 0;
  double dynamic_pressure = 0;    // Pa
  double vertical_speed = 0;      // m/s, positive up
  double ground_speed = 0;        // m/s
  double course = 0;              // rad, direction of the ground track
  double load_factor = 0;         // g along -z body (1 in level flight)
  Eigen::Vector3d aero_force_body = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d aero_moment_body = Eigen::Vector3d::Zero();  // N m about the centre of mass
  double air_density = 0, air_pressure = 0, air_temperature = 0, speed_of_sound = 0;
  double engine_rpm = 0;
  double engine_power = 0;        // W, shaft
  double thrust = 0;              // N
  double propeller_angle = 0;     // rad, [0, 2 pi): spin the propeller model with it
  double advance_ratio = 0;
  SurfaceDeflections surfaces;    // rad, aerodynamic convention (controls.h)
  Controls controls;              // what is applied (pilot or autopilot), clamped; with a DAVE-ML
                                  // control law, throttle is its power lever (0..1 of its range)
  std::vector<GearLegOutput> gear;  // per leg, in the vehicle's order
  bool on_ground = false;         // some wheel bears load
  bool touchdown = false;         // a touchdown happened during the last step
  std::optional<Touchdown> last_touchdown;
  bool crashed = false;
  CrashReason crash_reason = CrashReason::kNone;
  std::string crash_detail;       // one line: what touched, how fast, which limit
};

// The pose a renderer needs, interpolated between two steps.
struct Pose {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_body_to_ned = Eigen::Quaterniond::Identity();
  double propeller_angle = 0;
  std::vector<double> gear_extension;
  SurfaceDeflections surfaces;
};

// An immutable copy of everything that evolves (state, actuators, turbulence and its random
// generator, autopilot, events); restore() returns the simulation to it exactly. Cheap to copy.
class Snapshot {
 public:
  struct Data;
  explicit Snapshot(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  const Data& data() const { return *data_; }
  double time() const;

 private:
  std::shared_ptr<const Data> data_;
};

class Simulation {
 public:
  // Checks the vehicle (validate()) and the options; the error names what is wrong.
  static Result<std::unique_ptr<Simulation>> create(const Vehicle& vehicle, const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Starts a flight. Rejects non-finite or absurd values, positions under the terrain, and a
  // trim that does not converge or needs a control beyond its limit.
  Status reset(const InitialCondition& ic);
  Status reset(const InitialState& s);
  // The trim of the last reset (when it trimmed).
  const std::optional<TrimResult>& trim_result() const;
  // The trim of the last reset of a vehicle with a DAVE-ML control law (trim_control_law.h).
  const std::optional<ControlLawTrim>& control_law_trim() const;

  // Rejects NaN/inf; clamps values to their ranges. Axes the autopilot holds are overridden.
  Status set_controls(const Controls& c);
  const Controls& controls() const;
  // A DAVE-ML vehicle's control law: its modes (augmentation, autopilot), commands and trimmed
  // positions. The pilot_* fields are ignored: they come from set_controls(). Held until changed.
  Status set_control_law_inputs(const daveml::ControlLawInputs& inputs);
  const daveml::ControlLawInputs& control_law_inputs() const;

  void step();                        // one fixed step (nothing moves after a crash)
  int advance(double elapsed);        // as many steps as fit in elapsed + the carried remainder
  double step_size() const;           // s
  double time() const;                // s since reset

  const Outputs& outputs();           // at the current step (computed on demand)
  Pose interpolated() const;          // between the last two steps at the carried remainder
  Pose pose_at(double fraction) const;  // fraction 0 = previous step, 1 = current

  Autopilot& autopilot();

  Snapshot save() const;
  // Only a snapshot of a simulation of the same vehicle and options (asserted).
  void restore(const Snapshot& s);

  const Vehicle& vehicle() const;
  // Whether the vehicle flies through a DAVE-ML control law (its augmentation and autopilot).
  bool has_control_law() const;
  const SimulationOptions& options() const;

 private:
  struct Impl;
  explicit Simulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fvss::fdm
