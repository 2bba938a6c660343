#include "runtime/fdm/daveml/airframe.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "runtime/fdm/daveml/units.h"

namespace fvss::fdm::daveml {
namespace {

// The signals the flight model and the pilot/autopilot offer, by S-119 name, with their SI unit.
struct SignalDef {
  std::string_view name, units;
};
enum Signal {
  kAirspeed, kAlpha, kBeta, kRollRate, kPitchRate, kYawRate, kAltitude, kAltitudeMSL, kMach, kDynamicPressure,
  kEquivalentAirspeed, kRoll, kPitch, kHeading, kLatitude, kLongitude,
  kPilotThrottle, kPilotLong, kPilotLat, kPilotYaw, kTrimThrottle, kTrimLong, kSas, kAutopilot,
  kAirspeedCommand, kAltitudeCommand, kCourseCommand, kLateralDeviation, kSignalCount
};
constexpr SignalDef kSignals[kSignalCount] = {
    {"trueAirspeed", "m_s"}, {"angleOfAttack", "rad"}, {"angleOfSideslip", "rad"},
    {"bodyAngularRate_Roll", "rad_s"}, {"bodyAngularRate_Pitch", "rad_s"}, {"bodyAngularRate_Yaw", "rad_s"},
    {"altitudeMsl", "m"}, {"altitudeMSL", "m"}, {"mach", "nd"}, {"dynamicPressure", "Pa"},
    {"equivalentAirspeed", "m_s"}, {"eulerAngle_Roll", "rad"}, {"eulerAngle_Pitch", "rad"}, {"eulerAngle_Yaw", "rad"},
    {"geLatitude", "rad"}, {"geLongitude", "rad"},
    {"pilotControl_throttle", "nd"}, {"pilotControl_long", "nd"}, {"pilotControl_lat", "nd"}, {"pilotControl_yaw", "nd"},
    {"trimmedPilotControl_throttle", "nd"}, {"trimmedPilotControl_long", "nd"},
    {"stabilityAugmentationOn_disc", "nd"}, {"autopilotOn_disc", "nd"},
    {"equivalentAirspeedCommand", "m_s"}, {"altitudeMslCommand", "m"}, {"trueBaseCourseCommand", "rad"},
    {"lateralDeviationError", "m"},
};

constexpr std::string_view kCoefficients[6] = {"aeroBodyForceCoefficient_X", "aeroBodyForceCoefficient_Y",
                                               "aeroBodyForceCoefficient_Z", "aeroBodyMomentCoefficient_Roll",
                                               "aeroBodyMomentCoefficient_Pitch", "aeroBodyMomentCoefficient_Yaw"};
constexpr std::string_view kThrust[6] = {"thrustBodyForce_X", "thrustBodyForce_Y", "thrustBodyForce_Z",
                                         "thrustBodyMoment_Roll", "thrustBodyMoment_Pitch", "thrustBodyMoment_Yaw"};
constexpr std::string_view kSurfaces[3] = {"elevatorDeflection", "aileronDeflection", "rudderDeflection"};
constexpr const char* kStageNames[3] = {"control", "aerodynamics", "propulsion"};

std::string label(const Model& m, int slot) {
  const Variable& v = m.variable(slot);
  return m.file() + ": '" + (v.name.empty() ? v.id : v.name) + "' (line " + std::to_string(v.line) + ")";
}

// The factor from `from` units to `to` units, when both measure the same quantity.
std::optional<double> conversion(std::string_view from, std::string_view to) {
  if (from == to) return 1.0;
  const auto a = si_factor(from), b = si_factor(to);
  if (!a || !b || !same_quantity(from, to)) return std::nullopt;
  return *a / *b;
}

// An output of `m` by name: its slot and factor to `si_units`, or an error when the units are unknown.
Result<int> si_output(const Model& m, std::string_view name, std::string_view si_units, double& factor) {
  const auto slot = m.find(name);
  if (!slot || !m.variable(*slot).is_output) return -1;
  const auto f = conversion(m.variable(*slot).units, si_units);
  if (!f) return Error{label(m, *slot) + ": units '" + m.variable(*slot).units + "' cannot be converted to " + std::string(si_units)};
  factor = *f;
  return *slot;
}

// Sets the vehicle file's constants on a model's inputs of those names.
void apply_constants(Model& m, const std::map<std::string, double>& constants) {
  for (const auto& [name, value] : constants)
    if (const auto slot = m.find(name); slot && m.variable(*slot).is_input) m.set(*slot, value);
}

// The mass model, evaluated once: its inputs must all be constants.
Result<MassFromModel> mass_of(Model& m, const AirframeModels& models) {
  apply_constants(m, models.constants);
  for (int slot : m.inputs())
    if (!models.constants.count(m.variable(slot).name) && std::isnan(m.get(slot)))
      return Error{label(m, slot) + ": the mass model is evaluated once, so this input needs a constant in the vehicle file"};
  m.evaluate();
  std::set<int> used;
  auto take = [&](std::string_view name, std::string_view units, bool required) -> Result<double> {
    double f = 1;
    auto slot = si_output(m, name, units, f);
    if (!slot) return slot.take_error();
    if (*slot < 0) {
      if (required) return Error{m.file() + ": the mass model has no output " + std::string(name)};
      return 0.0;
    }
    used.insert(*slot);
    return m.get(*slot) * f;
  };
  const char* inertia_names[6] = {"bodyMomentOfInertia_Roll", "bodyMomentOfInertia_Pitch", "bodyMomentOfInertia_Yaw",
                                  "bodyProductOfInertia_XY", "bodyProductOfInertia_ZX", "bodyProductOfInertia_YZ"};
  double i[6];
  for (int k = 0; k < 6; ++k) {
    auto v = take(inertia_names[k], "kgm2", k < 3);
    if (!v) return v.take_error();
    i[k] = *v;
  }
  MassFromModel out;
  auto mass = take("totalMass", "kg", true);
  if (!mass) return mass.take_error();
  out.mass = *mass;
  // S-119 products of inertia are the integrals (Ixz = int x z dm); the tensor holds them negated.
  out.inertia << i[0], -i[3], -i[4], -i[3], i[1], -i[5], -i[4], -i[5], i[2];
  const char* cm_names[3] = {"bodyPositionOfCmWrtMrc_X", "bodyPositionOfCmWrtMrc_Y", "bodyPositionOfCmWrtMrc_Z"};
  for (int k = 0; k < 3; ++k) {
    auto v = take(cm_names[k], "m", false);
    if (!v) return v.take_error();
    out.cm_from_mrc[k] = *v;
  }
  for (int slot : m.outputs())
    if (!used.count(slot) && !models.unused_outputs.count(m.variable(slot).name))
      return Error{label(m, slot) + ": output is not connected to the flight model (name it in daveml.unused_outputs to leave it)"};
  return out;
}

}  // namespace

Result<Airframe> Airframe::create(AirframeModels models) {
  Airframe a;
  a.signals_.assign(kSignalCount, 0.0);
  a.min_airspeed_ = models.min_airspeed;
  a.models_[kControl] = std::move(models.control);
  a.models_[kAero] = std::move(models.aero);
  a.models_[kPropulsion] = std::move(models.propulsion);
  if (!a.models_[kAero] && !a.models_[kPropulsion] && !models.mass)
    return Error{"a DAVE-ML vehicle needs at least one model"};
  // Constants first: they are set once and never fed.
  for (auto& m : a.models_)
    if (m) apply_constants(*m, models.constants);
  if (models.mass) {
    auto mass = mass_of(*models.mass, models);
    if (!mass) return mass.take_error();
    a.mass_ = *mass;
  }
  Consumed consumed;
  for (int stage = 0; stage < kStages; ++stage)
    if (a.models_[stage])
      if (auto st = a.wire(stage, models, consumed); !st) return st.take_error();
  if (auto st = a.take_outputs(models.unused_outputs, consumed); !st) return st.take_error();
  return a;
}

Status Airframe::wire(int stage, const AirframeModels& all, Consumed& consumed) {
  Model& m = *models_[stage];
  for (int slot : m.inputs()) {
    const Variable& v = m.variable(slot);
    if (all.constants.count(v.name)) continue;
    Feed feed;
    feed.slot = slot;
    bool fed = false;
    for (int earlier = 0; earlier < stage && !fed; ++earlier) {
      if (!models_[earlier]) continue;
      const Model& from = *models_[earlier];
      const auto out = from.find(v.name);
      if (!out || !from.variable(*out).is_output) continue;
      const auto f = conversion(from.variable(*out).units, v.units);
      if (!f)
        return Error{label(m, slot) + " in '" + v.units + "' cannot take " + label(from, *out) + " in '" +
                     from.variable(*out).units + "'"};
      feed.from_model = earlier;
      feed.from_slot = *out;
      feed.factor = *f;
      consumed.insert({earlier, *out});
      fed = true;
    }
    for (int s = 0; s < kSignalCount && !fed; ++s) {
      if (kSignals[s].name != v.name) continue;
      const auto f = conversion(kSignals[s].units, v.units);
      if (!f)
        return Error{label(m, slot) + ": units '" + v.units + "' cannot take the flight model's " +
                     std::string(kSignals[s].name) + " (" + std::string(kSignals[s].units) + ")"};
      feed.signal = s;
      feed.factor = *f;
      fed = true;
      if (s == kRoll || s == kPitch || s == kHeading) reads_attitude_[stage] = true;
      if (s == kTrimThrottle && stage == kControl) law_trims_throttle_ = true;
    }
    if (fed) {
      feeds_[stage].push_back(feed);
    } else if (std::isnan(m.get(slot))) {
      return Error{label(m, slot) + ": input is fed by nothing (not a flight-model signal, another model's output or a "
                                    "constant of the vehicle file) and has no initialValue"};
    }
  }
  return Ok{};
}

Status Airframe::take_outputs(const std::set<std::string>& unused, Consumed& consumed) {
  if (models_[kAero]) {
    const Model& m = *models_[kAero];
    for (int k = 0; k < 6; ++k) {
      double f = 1;
      auto slot = si_output(m, kCoefficients[k], "nd", f);
      if (!slot) return slot.take_error();
      coefficient_[k] = unused.count(std::string(kCoefficients[k])) ? -1 : *slot;
    }
    double f = 1;
    auto lift = si_output(m, "totalCoefficientOfLift", "nd", f);
    auto drag = si_output(m, "totalCoefficientOfDrag", "nd", f);
    if (!lift) return lift.take_error();
    if (!drag) return drag.take_error();
    lift_ = unused.count("totalCoefficientOfLift") ? -1 : *lift;
    drag_ = unused.count("totalCoefficientOfDrag") ? -1 : *drag;
    if ((lift_ >= 0 || drag_ >= 0) && (coefficient_[0] >= 0 || coefficient_[2] >= 0))
      return Error{m.file() + ": gives both body-axis X/Z and lift/drag coefficients; name one pair in daveml.unused_outputs"};
    auto area = si_output(m, "referenceWingArea", "m2", area_factor_);
    auto span = si_output(m, "referenceWingSpan", "m", span_factor_);
    auto chord = si_output(m, "referenceWingChord", "m", chord_factor_);
    if (!area) return area.take_error();
    if (!span) return span.take_error();
    if (!chord) return chord.take_error();
    area_ = *area, span_ = *span, chord_ = *chord;
    if (area_ < 0 || span_ < 0 || chord_ < 0)
      return Error{m.file() + ": an aerodynamic model needs the outputs referenceWingArea, referenceWingSpan and referenceWingChord"};
    for (int s : {coefficient_[0], coefficient_[1], coefficient_[2], coefficient_[3], coefficient_[4], coefficient_[5],
                  lift_, drag_, area_, span_, chord_})
      if (s >= 0) consumed.insert({kAero, s});
  }
  if (models_[kPropulsion]) {
    const Model& m = *models_[kPropulsion];
    for (int k = 0; k < 6; ++k) {
      auto slot = si_output(m, kThrust[k], k < 3 ? "N" : "Nm", thrust_factor_[k]);
      if (!slot) return slot.take_error();
      thrust_[k] = *slot;
      if (*slot >= 0) consumed.insert({kPropulsion, *slot});
    }
  }
  if (models_[kControl]) {
    const Model& m = *models_[kControl];
    for (int k = 0; k < 3; ++k) {
      auto slot = si_output(m, kSurfaces[k], "rad", surface_factor_[k]);
      if (!slot) return slot.take_error();
      surface_[k] = *slot;  // shown as the surfaces' deflections; consumed only if a model reads it
    }
    auto pla = si_output(m, "powerLeverAngle", "frac", power_lever_factor_);
    if (!pla) return pla.take_error();
    power_lever_ = *pla;
  }
  for (int stage = 0; stage < kStages; ++stage) {
    if (!models_[stage]) continue;
    const Model& m = *models_[stage];
    for (int slot : m.outputs())
      if (!consumed.count({stage, slot}) && !unused.count(m.variable(slot).name))
        return Error{label(m, slot) + ": the " + kStageNames[stage] +
                     " model's output is not connected to the flight model or another model (name it in "
                     "daveml.unused_outputs to leave it)"};
  }
  return Ok{};
}

double Airframe::output(int stage, int slot, double factor) const {
  return slot < 0 ? 0.0 : models_[stage]->get(slot) * factor;
}

AirframeLoads Airframe::evaluate(const FlightSignals& s, const ControlLawInputs& c, bool hold_control_law) {
  double* v = signals_.data();
  v[kAirspeed] = std::max(s.airspeed, min_airspeed_);
  v[kAlpha] = s.alpha;
  v[kBeta] = s.beta;
  v[kRollRate] = s.rates.x();
  v[kPitchRate] = s.rates.y();
  v[kYawRate] = s.rates.z();
  v[kAltitude] = v[kAltitudeMSL] = s.altitude;
  v[kMach] = s.mach;
  v[kDynamicPressure] = s.dynamic_pressure;
  v[kEquivalentAirspeed] = s.equivalent_airspeed;
  v[kRoll] = s.roll;
  v[kPitch] = s.pitch;
  v[kHeading] = s.heading;
  v[kLatitude] = s.latitude;
  v[kLongitude] = s.longitude;
  v[kPilotThrottle] = c.pilot_throttle;
  v[kPilotLong] = c.pilot_long;
  v[kPilotLat] = c.pilot_lat;
  v[kPilotYaw] = c.pilot_yaw;
  v[kTrimThrottle] = c.trim_throttle;
  v[kTrimLong] = c.trim_long;
  v[kSas] = c.stability_augmentation ? 1.0 : 0.0;
  v[kAutopilot] = c.autopilot ? 1.0 : 0.0;
  v[kAirspeedCommand] = c.airspeed_command;
  v[kAltitudeCommand] = c.altitude_command;
  v[kCourseCommand] = c.course_command;
  v[kLateralDeviation] = c.lateral_deviation;

  for (int stage = 0; stage < kStages; ++stage) {
    if (!models_[stage] || (hold_control_law && stage == kControl)) continue;
    Model& m = *models_[stage];
    for (const Feed& f : feeds_[stage])
      m.set(f.slot, (f.signal >= 0 ? v[f.signal] : models_[f.from_model]->get(f.from_slot)) * f.factor);
    m.evaluate();
  }

  AirframeLoads out;
  if (models_[kAero]) {
    const double qs = s.dynamic_pressure * output(kAero, area_, area_factor_);
    const double span = output(kAero, span_, span_factor_), chord = output(kAero, chord_, chord_factor_);
    Eigen::Vector3d force(output(kAero, coefficient_[0], 1), output(kAero, coefficient_[1], 1),
                          output(kAero, coefficient_[2], 1));
    if (lift_ >= 0 || drag_ >= 0) {  // stability axes: drag against the air in the x-z plane
      const double cl = output(kAero, lift_, 1), cd = output(kAero, drag_, 1);
      const double ca = std::cos(s.alpha), sa = std::sin(s.alpha);
      force.x() = -cd * ca + cl * sa;
      force.z() = -cd * sa - cl * ca;
    }
    out.aero_force = qs * force;
    const Eigen::Vector3d moment_mrc(qs * span * output(kAero, coefficient_[3], 1),
                                     qs * chord * output(kAero, coefficient_[4], 1),
                                     qs * span * output(kAero, coefficient_[5], 1));
    out.aero_moment = moment_mrc - mass_.cm_from_mrc.cross(out.aero_force);
  }
  out.force = out.aero_force;
  out.moment = out.aero_moment;
  if (models_[kPropulsion]) {
    const Eigen::Vector3d thrust(output(kPropulsion, thrust_[0], thrust_factor_[0]),
                                 output(kPropulsion, thrust_[1], thrust_factor_[1]),
                                 output(kPropulsion, thrust_[2], thrust_factor_[2]));
    out.force += thrust;
    out.moment += Eigen::Vector3d(output(kPropulsion, thrust_[3], thrust_factor_[3]),
                                  output(kPropulsion, thrust_[4], thrust_factor_[4]),
                                  output(kPropulsion, thrust_[5], thrust_factor_[5]));
    out.thrust = thrust.x();
  }
  if (models_[kControl]) {
    out.surfaces.elevator = output(kControl, surface_[0], surface_factor_[0]);
    out.surfaces.aileron = output(kControl, surface_[1], surface_factor_[1]);
    out.surfaces.rudder = output(kControl, surface_[2], surface_factor_[2]);
    if (power_lever_ >= 0) out.power_lever = output(kControl, power_lever_, power_lever_factor_);
  }
  return out;
}

std::size_t Airframe::instruction_count() const {
  std::size_t n = 0;
  for (const auto& m : models_)
    if (m) n += m->instruction_count();
  return n;
}

std::size_t Airframe::lookup_count() const {
  std::size_t n = 0;
  for (const auto& m : models_)
    if (m) n += m->lookup_count();
  return n;
}

}  // namespace fvss::fdm::daveml
