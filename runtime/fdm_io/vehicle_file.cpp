#include "runtime/fdm_io/vehicle_file.h"

#include <map>
#include <memory>
#include <numbers>
#include <set>

#include "formats/file_read.h"
#include "runtime/fdm/daveml/airframe.h"
#include "runtime/fdm_io/daveml_file.h"
#include "runtime/fdm_io/json_reader.h"

namespace fvss::fdm_io {
namespace {

using fdm::Table1D;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRpm = 2 * std::numbers::pi / 60.0;

// A table given as two arrays of the same object: x (converted by x_scale) and y.
Table1D table(ObjectReader& r, const char* x_key, double x_scale, const char* y_key) {
  Table1D t;
  t.x = r.numbers(x_key, 2);
  t.y = r.numbers(y_key, 2);
  if (r.failed()) return {};
  if (t.x.size() != t.y.size()) {
    r.fail(std::string(x_key) + " and " + y_key + " must have the same length");
    return {};
  }
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    t.x[i] *= x_scale;
    if (i > 0 && !(t.x[i] > t.x[i - 1])) {
      r.fail(std::string(x_key) + " must be strictly increasing");
      return {};
    }
  }
  return t;
}

Table1D optional_table(ObjectReader& r, const char* x_key, double x_scale, const char* y_key) {
  if (!r.has(x_key) && !r.has(y_key)) {
    r.number_or(x_key, 0);  // marks both as known keys
    r.number_or(y_key, 0);
    return {};
  }
  return table(r, x_key, x_scale, y_key);
}

fdm::MassProperties mass(ObjectReader r) {
  fdm::MassProperties m;
  m.mass = r.number("mass_kg", kPositive);
  ObjectReader i = r.object("inertia_kg_m2");
  const double xx = i.number("xx", kPositive), yy = i.number("yy", kPositive), zz = i.number("zz", kPositive);
  const double xy = i.number_or("xy", 0), xz = i.number_or("xz", 0), yz = i.number_or("yz", 0);
  i.finish();
  m.inertia << xx, -xy, -xz, -xy, yy, -yz, -xz, -yz, zz;
  m.cg = r.vector3_or("cg_m", Eigen::Vector3d::Zero());
  r.finish();
  return m;
}

fdm::LateralCoefficients lateral(ObjectReader r) {
  fdm::LateralCoefficients c;
  c.beta = r.number_or("beta", 0);
  c.p = r.number_or("p", 0);
  c.r = r.number_or("r", 0);
  c.aileron = r.number_or("aileron", 0);
  c.rudder = r.number_or("rudder", 0);
  r.finish();
  return c;
}

fdm::Aerodynamics aerodynamics(ObjectReader r) {
  fdm::Aerodynamics a;
  a.present = true;
  ObjectReader ref = r.object("reference");
  a.reference.wing_area = ref.number("wing_area_m2", kPositive);
  a.reference.span = ref.number("span_m", kPositive);
  a.reference.chord = ref.number("chord_m", kPositive);
  a.reference.aero_reference_point = ref.vector3_or("reference_point_m", Eigen::Vector3d::Zero());
  ref.finish();
  if (auto l = r.optional_object("lift")) {
    a.lift.alpha = optional_table(*l, "alpha_deg", kDeg, "cl");
    a.lift.q = l->number_or("q", 0);
    a.lift.alpha_dot = l->number_or("alpha_dot", 0);
    a.lift.elevator = l->number_or("elevator", 0);
    a.lift.flaps = l->number_or("flaps", 0);
    l->finish();
  }
  if (auto d = r.optional_object("drag")) {
    a.drag.cd0 = d->number_or("cd0", 0);
    a.drag.induced = d->number_or("induced", 0, kNonNegative);
    a.drag.alpha = optional_table(*d, "alpha_deg", kDeg, "cd_extra");
    a.drag.flaps = d->number_or("flaps", 0);
    a.drag.gear = d->number_or("gear", 0);
    d->finish();
  }
  if (auto s = r.optional_object("side_force")) a.side = lateral(*s);
  if (auto s = r.optional_object("roll")) a.roll = lateral(*s);
  if (auto s = r.optional_object("yaw")) a.yaw = lateral(*s);
  if (auto p = r.optional_object("pitch")) {
    a.pitch.cm0 = p->number_or("cm0", 0);
    a.pitch.alpha = p->number_or("alpha", 0);
    a.pitch.alpha_table = optional_table(*p, "alpha_deg", kDeg, "cm");
    a.pitch.q = p->number_or("q", 0);
    a.pitch.alpha_dot = p->number_or("alpha_dot", 0);
    a.pitch.elevator = p->number_or("elevator", 0);
    a.pitch.flaps = p->number_or("flaps", 0);
    p->finish();
  }
  a.min_airspeed = r.number_or("min_airspeed_m_s", a.min_airspeed, kPositive);
  r.finish();
  return a;
}

fdm::ControlSurfaces surfaces(ObjectReader r) {
  constexpr Range kLimit{0, 89};
  fdm::ControlSurfaces c;
  c.elevator_up = r.number_or("elevator_up_deg", 0, kLimit) * kDeg;
  c.elevator_down = r.number_or("elevator_down_deg", 0, kLimit) * kDeg;
  c.aileron = r.number_or("aileron_deg", 0, kLimit) * kDeg;
  c.rudder = r.number_or("rudder_deg", 0, kLimit) * kDeg;
  c.flaps_full = r.number_or("flaps_full_deg", 0, kLimit) * kDeg;
  c.flap_time = r.number_or("flap_time_s", 1, kPositive);
  c.steering = r.number_or("steering_deg", 0, kLimit) * kDeg;
  r.finish();
  return c;
}

fdm::Powerplant powerplant(ObjectReader r) {
  fdm::Powerplant p;
  ObjectReader e = r.object("engine");
  p.engine.max_power = e.number("max_power_kW", kPositive) * 1000.0;
  p.engine.rated_speed = e.number("rated_rpm", kPositive) * kRpm;
  p.engine.friction_fraction = e.number_or("friction_fraction", p.engine.friction_fraction, {0, 0.99});
  p.engine.idle_fraction = e.number_or("idle_fraction", p.engine.idle_fraction, {0, 0.99});
  p.engine.inertia = e.number("inertia_kg_m2", kPositive);
  e.finish();
  ObjectReader pr = r.object("propeller");
  p.propeller.diameter = pr.number("diameter_m", kPositive);
  p.propeller.thrust_coefficient = table(pr, "advance_ratio", 1.0, "ct");
  p.propeller.power_coefficient = table(pr, "advance_ratio", 1.0, "cp");
  p.propeller.position = pr.vector3_or("position_m", Eigen::Vector3d::Zero());
  const Eigen::Vector3d axis = pr.vector3_or("axis", Eigen::Vector3d::UnitX());
  if (!(axis.norm() > 0)) pr.fail("axis must not be zero");
  p.propeller.axis = axis.normalized();
  p.propeller.rotation = pr.choice("rotation", {"clockwise", "anticlockwise"}, 0) == 0 ? 1.0 : -1.0;
  pr.finish();
  r.finish();
  return p;
}

fdm::GearLeg leg(ObjectReader r) {
  fdm::GearLeg g;
  g.name = r.text("name");
  g.position = r.vector3("position_m");
  g.spring = r.number("spring_N_m", kPositive);
  g.damping = r.number("damping_N_s_m", kNonNegative);
  g.stroke = r.number("stroke_m", kPositive);
  g.rolling_friction = r.number_or("rolling_friction", 0.02, {0, 5});
  g.side_friction = r.number_or("side_friction", 0.8, {0, 5});
  g.brake_friction = r.number_or("brake_friction", 0.0, {0, 5});
  g.brake = static_cast<fdm::BrakeSide>(r.choice("brake", {"none", "left", "right"}, 0));
  g.steerable = r.boolean_or("steerable", false);
  g.retractable = r.boolean_or("retractable", false);
  r.finish();
  return g;
}

void gear(ObjectReader r, fdm::Vehicle& v) {
  v.gear_times.door = r.number_or("door_time_s", v.gear_times.door, kPositive);
  v.gear_times.travel = r.number_or("travel_time_s", v.gear_times.travel, kPositive);
  for (ObjectReader& l : r.objects("legs")) v.gear.push_back(leg(std::move(l)));
  r.finish();
}

fdm::Limits limits(ObjectReader r) {
  fdm::Limits l;
  l.max_sink_rate = r.number_or("max_sink_rate_m_s", l.max_sink_rate, kPositive);
  l.max_load_factor = r.number_or("max_load_factor", l.max_load_factor, {1, 100});
  l.min_load_factor = r.number_or("min_load_factor", l.min_load_factor, {-100, 0});
  l.max_airspeed = r.number_or("max_airspeed_m_s", l.max_airspeed, kNonNegative);
  r.finish();
  return l;
}

fdm::AutopilotGains autopilot(ObjectReader r) {
  fdm::AutopilotGains g;
  g.reference_dynamic_pressure = r.number_or("reference_dynamic_pressure_Pa", g.reference_dynamic_pressure, kPositive);
  g.altitude_to_climb = r.number_or("altitude_to_climb", g.altitude_to_climb, kNonNegative);
  g.max_climb_rate = r.number_or("max_climb_rate_m_s", g.max_climb_rate, kPositive);
  g.climb_to_pitch_integral = r.number_or("climb_to_pitch_integral", g.climb_to_pitch_integral, kNonNegative);
  g.pitch = r.number_or("pitch", g.pitch, kNonNegative);
  g.pitch_integral = r.number_or("pitch_integral", g.pitch_integral, kNonNegative);
  g.pitch_rate = r.number_or("pitch_rate", g.pitch_rate, kNonNegative);
  g.heading_to_roll = r.number_or("heading_to_roll", g.heading_to_roll, kNonNegative);
  g.max_roll = r.number_or("max_roll_deg", g.max_roll / kDeg, {0, 80}) * kDeg;
  g.roll = r.number_or("roll", g.roll, kNonNegative);
  g.roll_integral = r.number_or("roll_integral", g.roll_integral, kNonNegative);
  g.roll_rate = r.number_or("roll_rate", g.roll_rate, kNonNegative);
  g.sideslip = r.number_or("sideslip", g.sideslip, kNonNegative);
  g.yaw_rate = r.number_or("yaw_rate", g.yaw_rate, kNonNegative);
  g.airspeed = r.number_or("airspeed", g.airspeed, kNonNegative);
  g.airspeed_integral = r.number_or("airspeed_integral", g.airspeed_integral, kNonNegative);
  g.route_lookahead = r.number_or("route_lookahead_m", g.route_lookahead, kPositive);
  g.waypoint_radius = r.number_or("waypoint_radius_m", g.waypoint_radius, kPositive);
  r.finish();
  return g;
}

// The "daveml" section: model files (relative to the vehicle file), constant inputs in each
// input's own units, and the outputs deliberately left unconnected.
struct DaveMlSection {
  std::map<std::string, std::filesystem::path> files;  // role -> path
  std::map<std::string, double> constants;
  std::set<std::string> unused;
  double min_airspeed = 0;
};

DaveMlSection daveml_section(ObjectReader r, const std::filesystem::path& base) {
  DaveMlSection d;
  for (const char* role : {"aerodynamics", "propulsion", "mass", "control"}) {
    const std::string file = r.text_or(role, "");
    if (!file.empty()) d.files[role] = base / file;
  }
  if (auto c = r.optional_object("inputs")) {
    for (const std::string& key : c->keys()) d.constants[key] = c->number(key.c_str());
    c->finish();
  }
  for (const std::string& name : r.texts_or("unused_outputs")) d.unused.insert(name);
  d.min_airspeed = r.number_or("min_airspeed_m_s", 0, kNonNegative);
  r.finish();
  if (!r.failed() && d.files.empty()) r.fail("names no model (aerodynamics, propulsion, mass or control)");
  return d;
}

Result<std::shared_ptr<const fdm::daveml::Airframe>> load_airframe(const DaveMlSection& d) {
  fdm::daveml::AirframeModels models;
  for (const auto& [role, path] : d.files) {
    auto model = load_daveml_model(path);
    if (!model) return Error{"daveml." + role + ": " + model.error()};
    if (role == "aerodynamics") models.aero = std::move(*model);
    else if (role == "propulsion") models.propulsion = std::move(*model);
    else if (role == "mass") models.mass = std::move(*model);
    else models.control = std::move(*model);
  }
  models.constants = d.constants;
  models.unused_outputs = d.unused;
  models.min_airspeed = d.min_airspeed;
  auto airframe = fdm::daveml::Airframe::create(std::move(models));
  if (!airframe) return Error{"daveml: " + airframe.error()};
  return std::make_shared<const fdm::daveml::Airframe>(std::move(*airframe));
}

}  // namespace

Result<std::string> read_text_file(const std::filesystem::path& path) {
  return formats::read_text_file(path, kMaxDefinitionFileBytes);
}

Result<fdm::Vehicle> parse_vehicle(const std::string& text, const std::string& source, const std::filesystem::path& base) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{source + ": not valid JSON"};
  auto sink = std::make_shared<ErrorSink>();
  ObjectReader r(j, "", sink);
  fdm::Vehicle v;
  const std::string format = r.text("format");
  if (!r.failed() && format != kVehicleFormat)
    r.fail("format '" + format + "' is not " + kVehicleFormat);
  v.name = r.text("name");
  r.texts_or("notes");
  std::optional<DaveMlSection> dml;
  if (auto d = r.optional_object("daveml")) dml = daveml_section(std::move(*d), base);
  if (!dml || !dml->files.count("mass") || r.has("mass")) v.mass = mass(r.object("mass"));
  if (auto a = r.optional_object("aerodynamics")) v.aero = aerodynamics(std::move(*a));
  if (auto c = r.optional_object("controls")) v.surfaces = surfaces(std::move(*c));
  if (auto p = r.optional_object("powerplant")) v.powerplant = powerplant(std::move(*p));
  if (auto g = r.optional_object("gear")) gear(std::move(*g), v);
  if (r.has("structure_points"))
    for (ObjectReader& p : r.objects("structure_points")) {
      fdm::StructurePoint s{p.text("name"), p.vector3("position_m")};
      p.finish();
      v.structure.push_back(s);
    }
  else
    r.number_or("structure_points", 0);
  if (auto l = r.optional_object("limits")) v.limits = limits(std::move(*l));
  if (auto a = r.optional_object("autopilot")) v.autopilot = autopilot(std::move(*a));
  r.finish();
  if (sink->first) return Error{source + ": " + *sink->first};
  if (dml) {
    if (v.aero.present || v.powerplant) return Error{source + ": a DAVE-ML vehicle takes no aerodynamics or powerplant section"};
    auto airframe = load_airframe(*dml);
    if (!airframe) return Error{source + ": " + airframe.error()};
    v.daveml = *airframe;
    if (dml->files.count("mass")) {
      v.mass.mass = v.daveml->mass().mass;
      v.mass.inertia = v.daveml->mass().inertia;
      v.mass.cg = Eigen::Vector3d::Zero();  // the models' loads are about the centre of mass
    }
  }
  if (auto s = fdm::validate(v); !s) return Error{source + ": " + s.error()};
  return v;
}

Result<fdm::Vehicle> load_vehicle_file(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.take_error();
  return parse_vehicle(*text, path.string(), path.parent_path());
}

}  // namespace fvss::fdm_io
