#include "runtime/fdm_io/initial_state_file.h"

#include <numbers>
#include <utility>
#include <vector>

#include "runtime/fdm_io/json_reader.h"
#include "runtime/fdm_io/vehicle_file.h"

namespace fvss::fdm_io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFoot = 0.3048;

using Units = std::vector<std::pair<std::string, double>>;  // key suffix, factor to SI

// The quantity `base`, given under exactly one of base_<unit> keys.
template <class T, class Read>
T one_of(ObjectReader& r, const std::string& base, const Units& units, T fallback, bool required, Read read) {
  const std::string* found = nullptr;
  double factor = 1;
  std::string names;
  for (const auto& [suffix, f] : units) {
    const std::string key = base + "_" + suffix;
    names += (names.empty() ? "" : " or ") + key;
    if (r.has(key.c_str())) {
      if (found) r.fail("give " + base + " once, as " + names);
      found = &suffix;
      factor = f;
    }
  }
  if (!found) {
    if (required) r.fail("missing field " + names);
    for (const auto& u : units) r.number_or((base + "_" + u.first).c_str(), 0);  // known keys
    return fallback;
  }
  for (const auto& u : units)
    if (&u.first != found) r.number_or((base + "_" + u.first).c_str(), 0);
  return read((base + "_" + *found).c_str()) * factor;
}

fdm::Controls controls(ObjectReader r) {
  fdm::Controls c;
  c.elevator = r.number_or("elevator", c.elevator, {-1, 1});
  c.aileron = r.number_or("aileron", c.aileron, {-1, 1});
  c.rudder = r.number_or("rudder", c.rudder, {-1, 1});
  c.throttle = r.number_or("throttle", c.throttle, {0, 1});
  c.flaps = r.number_or("flaps", c.flaps, {0, 1});
  c.gear_down = r.boolean_or("gear_down", c.gear_down);
  c.brake_left = r.number_or("brake_left", c.brake_left, {0, 1});
  c.brake_right = r.number_or("brake_right", c.brake_right, {0, 1});
  c.steering = r.number_or("steering", c.steering, {-1, 1});
  c.ignition = r.boolean_or("ignition", c.ignition);
  r.finish();
  return c;
}

}  // namespace

Result<fdm::InitialState> parse_initial_state(const std::string& text, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{source + ": not valid JSON"};
  auto sink = std::make_shared<ErrorSink>();
  ObjectReader r(j, "", sink);
  const std::string format = r.text("format");
  if (!r.failed() && format != kInitialStateFormat) r.fail("format '" + format + "' is not " + kInitialStateFormat);
  r.texts_or("notes");
  fdm::InitialState s;
  s.position.latitude = r.number_or("latitude_deg", 0, {-90, 90}) * kDeg;
  s.position.longitude = r.number_or("longitude_deg", 0, {-360, 360}) * kDeg;
  s.north = r.number_or("north_m", 0);
  s.east = r.number_or("east_m", 0);
  auto number = [&](const char* key) { return r.number(key); };
  auto vector = [&](const char* key) { return r.vector3(key); };
  s.position.altitude = one_of(r, "altitude", {{"m", 1.0}, {"ft", kFoot}}, 0.0, true, number);
  s.attitude.yaw = r.number_or("yaw_deg", 0, {-360, 360}) * kDeg;
  s.attitude.pitch = r.number_or("pitch_deg", 0, {-90, 90}) * kDeg;
  s.attitude.roll = r.number_or("roll_deg", 0, {-360, 360}) * kDeg;
  s.v_body = one_of(r, "velocity_body", {{"m_s", 1.0}, {"ft_s", kFoot}}, Eigen::Vector3d::Zero().eval(), false, vector);
  s.omega_body = one_of(r, "omega_body", {{"rad_s", 1.0}, {"deg_s", kDeg}}, Eigen::Vector3d::Zero().eval(), false, vector);
  s.engine_rpm = r.number_or("engine_rpm", 0, {0, 20000});
  if (auto c = r.optional_object("controls")) s.controls = controls(std::move(*c));
  r.finish();
  if (sink->first) return Error{source + ": " + *sink->first};
  return s;
}

Result<fdm::InitialState> load_initial_state_file(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.take_error();
  return parse_initial_state(*text, path.string());
}

}  // namespace fvss::fdm_io
