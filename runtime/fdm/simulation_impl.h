// Private to the Simulation's implementation files: what a Snapshot holds, and the Impl.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/fdm/actuators.h"
#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/simulation.h"
#include "runtime/fdm/trim_control_law.h"

namespace fvss::fdm {

struct EventState {
  bool on_ground = false;
  // While airborne: the lowest wheel's height above the terrain and the sink rate, so the sink
  // at the instant of contact can be extrapolated (the step that sees contact has already
  // been slowed by the gear).
  double wheel_gap = -1;  // m; < 0: unknown (terrain not sampled)
  double sink = 0;        // m/s down
  double sink_rate_change = 0;  // m/s^2 down
  bool touchdown = false;  // during the last step
  std::optional<Touchdown> last_touchdown;
  bool crashed = false;
  CrashReason reason = CrashReason::kNone;
  std::string detail;
};

struct Snapshot::Data {
  const void* owner_vehicle = nullptr;  // identity check for restore()
  StateVector x = StateVector::Zero();
  StateVector x_previous = StateVector::Zero();
  long long steps = 0;  // time = steps * dt, so a long flight accumulates no rounding
  double time = 0;
  double remainder = 0;  // s of elapsed time not yet stepped
  Controls pilot, applied;
  daveml::ControlLawInputs law;  // a DAVE-ML control law's modes and commands (pilot fields from `applied`)
  bool law_flown_by_autopilot = false;  // the autopilot below engaged the law's own autopilot
  Actuators actuators;
  std::vector<GearActuator> gear_previous;
  SurfaceDeflections surfaces, surfaces_previous;
  DrydenTurbulence turbulence{TurbulenceOptions{}, 1.0};
  Autopilot autopilot;
  EventState events;
  // Last known terrain height under the centre of mass, each leg and each structure point.
  std::vector<double> terrain_known;
  // Per leg: how far a stopped braked wheel's contact patch has been pushed (gear.h), m.
  std::vector<double> brake_hold;
};

struct Simulation::Impl {
  Impl(const Vehicle& v, const SimulationOptions& o);

  // Terrain height at a local north/east, falling back to (and refreshing) the cache slot.
  double terrain_at(double north, double east, std::size_t slot);
  void sample_terrain(const Loads& kin);
  Eigen::Vector2d north_east(const StateVector& x, const Loads& kin) const;
  AutopilotSensors sensors(const Loads& kin, double density) const;
  void fill_inputs();
  void steer_control_law(const AutopilotSensors& sensed);
  void detect_events(const Loads& loads);
  void update_brake_hold(const Loads& loads);
  void crash(CrashReason reason, std::string detail);
  void start(const StateVector& x, const Controls& c);
  StateVector state_from(const InitialState& s) const;
  Pose pose_of(const StateVector& x, double t, const std::vector<GearActuator>& gear,
               const SurfaceDeflections& surfaces) const;
  void compute_outputs();

  Vehicle vehicle;
  SimulationOptions options;
  FlightModel model;
  LocalMap map;
  double dt;
  double contact_radius = 0;  // m: the farthest contact point from the centre of mass
  Snapshot::Data s;
  StepInputs inputs;
  Loads loads;      // at the start of the last step
  Loads kin;        // scratch for kinematics
  std::vector<double> structure_terrain;
  Outputs out;
  bool outputs_valid = false;
  std::optional<TrimResult> trim;
  std::optional<ControlLawTrim> control_law_trim;
};

}  // namespace fvss::fdm
