// A vehicle whose aerodynamics, propulsion, mass properties and control laws are DAVE-ML models,
// wired to the flight model by the S-119 standard variable names (AIAA S-119, Annex A):
//
//   flight model -> model inputs (SI converted to each input's declared units)
//     trueAirspeed, angleOfAttack, angleOfSideslip, bodyAngularRate_Roll/_Pitch/_Yaw (relative
//     to the air mass), altitudeMsl (also altitudeMSL), mach, dynamicPressure,
//     equivalentAirspeed, eulerAngle_Roll/_Pitch/_Yaw, geLatitude, geLongitude
//   pilot and autopilot -> model inputs (ControlLawInputs below)
//     pilotControl_throttle/_long/_lat/_yaw, trimmedPilotControl_throttle/_long,
//     stabilityAugmentationOn_disc, autopilotOn_disc, equivalentAirspeedCommand,
//     altitudeMslCommand, trueBaseCourseCommand, lateralDeviationError
//   model outputs -> flight model
//     aerodynamics: aeroBodyForceCoefficient_X/_Y/_Z and aeroBodyMomentCoefficient_Roll/_Pitch/
//       _Yaw about the moment reference centre, scaled by q S and q S {b, c, b} with
//       referenceWingArea, referenceWingSpan, referenceWingChord; or totalCoefficientOfLift/_Drag
//       (stability axes) with aeroBodyForceCoefficient_Y
//     propulsion: thrustBodyForce_X/_Y/_Z, thrustBodyMoment_Roll/_Pitch/_Yaw (about the CM)
//     mass: totalMass, bodyMomentOfInertia_*, bodyProductOfInertia_* (S-119 signs: Ixz = the
//       integral of x z dm), bodyPositionOfCmWrtMrc_X/_Y/_Z
//   model outputs -> model inputs of the same name (the control law's elevatorDeflection feeds
//     the aerodynamics' elevatorDeflection, its powerLeverAngle the engine's), converted when
//     the units differ.
// Every model input must be fed by one of these, by a constant the vehicle file gives, or keep
// its initialValue; every output must be used or named unused in the vehicle file. Forces are
// moved from the moment reference centre to the centre of mass (M_cm = M_mrc - r_cm/mrc x F).
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/controls.h"
#include "runtime/fdm/daveml/model.h"

namespace fvss::fdm::daveml {

// What the flight model knows at one evaluation, SI.
struct FlightSignals {
  double airspeed = 0, alpha = 0, beta = 0;                    // m/s, rad
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();             // rad/s p, q, r relative to the air
  double altitude = 0, mach = 0, dynamic_pressure = 0;         // m MSL, -, Pa
  double equivalent_airspeed = 0;                              // m/s
  double roll = 0, pitch = 0, heading = 0;                     // rad
  double latitude = 0, longitude = 0;                          // rad
};

// The pilot's and the autopilot's inputs to a DAVE-ML control law, SI.
struct ControlLawInputs {
  double pilot_throttle = 0;  // 0..1
  double pilot_long = 0;      // -1..1, + aft (nose up)
  double pilot_lat = 0;       // -1..1, + right
  double pilot_yaw = 0;       // -1..1, + right
  double trim_throttle = 0;   // the trimmed positions the control law works about
  double trim_long = 0;
  bool stability_augmentation = false;
  bool autopilot = false;
  double airspeed_command = 0;     // m/s equivalent
  double altitude_command = 0;     // m MSL
  double course_command = 0;       // rad true
  double lateral_deviation = 0;    // m, + right of the desired track
};

struct AirframeLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, body axes
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m about the centre of mass
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero(), aero_moment = Eigen::Vector3d::Zero();  // part of the above
  SurfaceDeflections surfaces;  // rad, from the control law's outputs (0 without one)
  double thrust = 0;            // N along body x
  std::optional<double> power_lever;  // the control law's powerLeverAngle, 0..1 of its range, when it has one
};

struct MassFromModel {
  double mass = 0;  // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, tensor (products negated off the diagonal)
  Eigen::Vector3d cm_from_mrc = Eigen::Vector3d::Zero();  // m, body axes
};

// The models of one vehicle, as the vehicle file names them.
struct AirframeModels {
  std::optional<Model> aero, propulsion, mass, control;
  std::map<std::string, double> constants;  // input name -> value in the input's own units
  std::set<std::string> unused_outputs;     // outputs deliberately not connected
  // The models read trueAirspeed as at least this (m/s): a model that divides by it (p b / 2V)
  // stays finite from rest, while q = rho V^2 / 2 takes the true speed so the loads go to 0.
  double min_airspeed = 0;
};

class Airframe {
 public:
  // Wires the models; the error names the model file and the variable that cannot be wired.
  static Result<Airframe> create(AirframeModels models);

  const MassFromModel& mass() const { return mass_; }
  bool has_control_law() const { return models_[kControl].has_value(); }
  bool has_aerodynamics() const { return models_[kAero].has_value(); }

  // Control law first, then aerodynamics and propulsion. Copies evaluate independently.
  // `hold_control_law`: the law is not run again; its outputs are those of the last evaluation
  // (a sampled flight control computer: StepInputs::hold_control_law says when).
  AirframeLoads evaluate(const FlightSignals& s, const ControlLawInputs& c, bool hold_control_law = false);
  // Whether the control law reads trimmedPilotControl_throttle: then, as in F16_control.dml,
  // its pilotControl_throttle is the pilot's increment over that trimmed position.
  bool law_trims_throttle() const { return law_trims_throttle_; }
  // Whether an evaluation so held reads the Euler angles: the caller skips finding them if not.
  bool reads_attitude(bool hold_control_law) const {
    return reads_attitude_[kAero] || reads_attitude_[kPropulsion] || (!hold_control_law && reads_attitude_[kControl]);
  }

  // Instructions and table look-ups per evaluation, for the benchmark's report.
  std::size_t instruction_count() const;
  std::size_t lookup_count() const;

  // One input of a model and where its value comes from: a signal (flight or control law,
  // index into signals_) or another model's output.
  struct Feed {
    int slot = 0;
    int signal = -1;  // -1: from another model
    int from_model = 0, from_slot = 0;
    double factor = 1;  // to this input's units
  };

 private:
  enum Stage { kControl, kAero, kPropulsion, kStages };
  using Consumed = std::set<std::pair<int, int>>;  // (stage, slot) of outputs something reads
  Status wire(int stage, const AirframeModels& all, Consumed& consumed);
  Status take_outputs(const std::set<std::string>& unused, Consumed& consumed);
  double output(int stage, int slot, double factor) const;

  std::array<std::optional<Model>, kStages> models_;
  std::array<std::vector<Feed>, kStages> feeds_;
  std::array<bool, kStages> reads_attitude_{};  // a stage reads eulerAngle_Roll, _Pitch or _Yaw
  bool law_trims_throttle_ = false;
  MassFromModel mass_;
  // Output slots (-1: absent) and their factors to SI.
  std::array<int, 6> coefficient_{-1, -1, -1, -1, -1, -1};  // CX CY CZ Cl Cm Cn
  int lift_ = -1, drag_ = -1;
  int area_ = -1, span_ = -1, chord_ = -1;
  double area_factor_ = 1, span_factor_ = 1, chord_factor_ = 1;
  std::array<int, 6> thrust_{-1, -1, -1, -1, -1, -1};  // FX FY FZ, L M N
  std::array<double, 6> thrust_factor_{};
  std::array<int, 3> surface_{-1, -1, -1};  // elevator, aileron, rudder (control law outputs)
  std::array<double, 3> surface_factor_{};
  int power_lever_ = -1;  // control law output slot
  double power_lever_factor_ = 1;
  std::vector<double> signals_;
  double min_airspeed_ = 0;
};

}  // namespace fvss::fdm::daveml
