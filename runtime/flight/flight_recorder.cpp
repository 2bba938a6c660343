#include "runtime/flight/flight_recorder.h"

#include <cmath>
#include <numbers>

#include "runtime/fdm/rotation.h"

namespace fvss::flight {
namespace {

using fdm::Outputs;
constexpr double kDeg = 180 / std::numbers::pi;
constexpr double kFoot = 0.3048;
constexpr double kSlugPerFt3 = 515.378818;       // kg/m^3 per slug/ft^3
constexpr double kPsf = 47.880258;                // Pa per lbf/ft^2
constexpr double kPound = 4.4482216152605;        // N per lbf
constexpr double kKnot = 1852.0 / 3600.0;          // m/s per knot

template <class C>
std::vector<C> fvss_columns(BodyAxes axes, bool round_earth) {
  std::vector<C> c = {
      {"time_s", [](const Outputs& o) { return o.time; }},
      {"north_m", [](const Outputs& o) { return o.position_ned.x(); }},
      {"east_m", [](const Outputs& o) { return o.position_ned.y(); }},
      {"altitude_m", [](const Outputs& o) { return o.altitude; }},
  };
  if (round_earth) {
    c.push_back({"latitude_deg", [](const Outputs& o) { return o.geodetic.latitude * kDeg; }});
    c.push_back({"longitude_deg", [](const Outputs& o) { return o.geodetic.longitude * kDeg; }});
  }
  const std::vector<C> air = {
      {"airspeed_m_s", [](const Outputs& o) { return o.airspeed; }},
      {"mach", [](const Outputs& o) { return o.mach; }},
      {"dynamic_pressure_Pa", [](const Outputs& o) { return o.dynamic_pressure; }},
  };
  c.insert(c.end(), air.begin(), air.end());
  if (axes == BodyAxes::kModel) {
    const std::vector<C> body = {
        {"u_m_s", [](const Outputs& o) { return o.v_body.x(); }},
        {"v_m_s", [](const Outputs& o) { return o.v_body.y(); }},
        {"w_m_s", [](const Outputs& o) { return o.v_body.z(); }},
        {"p_deg_s", [](const Outputs& o) { return o.omega_body.x() * kDeg; }},
        {"q_deg_s", [](const Outputs& o) { return o.omega_body.y() * kDeg; }},
        {"r_deg_s", [](const Outputs& o) { return o.omega_body.z() * kDeg; }},
        {"yaw_deg", [](const Outputs& o) { return o.euler.yaw * kDeg; }},
    };
    c.insert(c.end(), body.begin(), body.end());
  } else {  // the seed's axes: x forward, y up, z right; its yaw turns about y up (nose left +)
    const std::vector<C> body = {
        {"u_m_s", [](const Outputs& o) { return fdm::to_seed_axes(o.v_body).x(); }},
        {"v_m_s", [](const Outputs& o) { return fdm::to_seed_axes(o.v_body).y(); }},
        {"w_m_s", [](const Outputs& o) { return fdm::to_seed_axes(o.v_body).z(); }},
        {"omega_x_deg_s", [](const Outputs& o) { return fdm::to_seed_axes(o.omega_body).x() * kDeg; }},
        {"omega_y_deg_s", [](const Outputs& o) { return fdm::to_seed_axes(o.omega_body).y() * kDeg; }},
        {"omega_z_deg_s", [](const Outputs& o) { return fdm::to_seed_axes(o.omega_body).z() * kDeg; }},
        {"yaw_deg", [](const Outputs& o) { return fdm::to_seed_euler(o.euler).yaw * kDeg; }},
    };
    c.insert(c.end(), body.begin(), body.end());
  }
  const std::vector<C> rest = {
      {"pitch_deg", [](const Outputs& o) { return o.euler.pitch * kDeg; }},
      {"roll_deg", [](const Outputs& o) { return o.euler.roll * kDeg; }},
      {"alpha_deg", [](const Outputs& o) { return o.alpha * kDeg; }},
      {"beta_deg", [](const Outputs& o) { return o.beta * kDeg; }},
      {"airspeed_rate_m_s2", [](const Outputs& o) { return o.airspeed_rate; }},
      {"alpha_dot_deg_s", [](const Outputs& o) { return o.alpha_dot * kDeg; }},
      {"beta_dot_deg_s", [](const Outputs& o) { return o.beta_dot * kDeg; }},
      {"vertical_speed_m_s", [](const Outputs& o) { return o.vertical_speed; }},
      {"load_factor_g", [](const Outputs& o) { return o.load_factor; }},
      {"elevator_deg", [](const Outputs& o) { return o.surfaces.elevator * kDeg; }},
      {"aileron_deg", [](const Outputs& o) { return o.surfaces.aileron * kDeg; }},
      {"rudder_deg", [](const Outputs& o) { return o.surfaces.rudder * kDeg; }},
      {"flaps_deg", [](const Outputs& o) { return o.surfaces.flaps * kDeg; }},
      {"throttle", [](const Outputs& o) { return o.controls.throttle; }},
      {"engine_rpm", [](const Outputs& o) { return o.engine_rpm; }},
      {"thrust_N", [](const Outputs& o) { return o.thrust; }},
      {"engine_power_kW", [](const Outputs& o) { return o.engine_power / 1000; }},
      {"height_agl_m", [](const Outputs& o) { return o.height_agl ? *o.height_agl : std::nan(""); }},
      {"on_ground", [](const Outputs& o) { return o.on_ground ? 1.0 : 0.0; }},
  };
  c.insert(c.end(), rest.begin(), rest.end());
  return c;
}

template <class C>
std::vector<C> nasa_columns() {
  return {
      {"time", [](const Outputs& o) { return o.time; }},
      {"altitudeMsl_ft", [](const Outputs& o) { return o.altitude / kFoot; }},
      {"longitude_deg", [](const Outputs& o) { return o.geodetic.longitude * kDeg; }},
      {"latitude_deg", [](const Outputs& o) { return o.geodetic.latitude * kDeg; }},
      {"feVelocity_ft_s_X", [](const Outputs& o) { return o.v_ned.x() / kFoot; }},
      {"feVelocity_ft_s_Y", [](const Outputs& o) { return o.v_ned.y() / kFoot; }},
      {"feVelocity_ft_s_Z", [](const Outputs& o) { return o.v_ned.z() / kFoot; }},
      {"localGravity_ft_s2", [](const Outputs& o) { return o.gravity / kFoot; }},
      {"eulerAngle_deg_Yaw", [](const Outputs& o) { return o.euler.yaw * kDeg; }},
      {"eulerAngle_deg_Pitch", [](const Outputs& o) { return o.euler.pitch * kDeg; }},
      {"eulerAngle_deg_Roll", [](const Outputs& o) { return o.euler.roll * kDeg; }},
      {"bodyAngularRateWrtEi_deg_s_Roll", [](const Outputs& o) { return o.omega_body_inertial.x() * kDeg; }},
      {"bodyAngularRateWrtEi_deg_s_Pitch", [](const Outputs& o) { return o.omega_body_inertial.y() * kDeg; }},
      {"bodyAngularRateWrtEi_deg_s_Yaw", [](const Outputs& o) { return o.omega_body_inertial.z() * kDeg; }},
      {"altitudeRateWrtMsl_ft_min", [](const Outputs& o) { return o.vertical_speed / kFoot * 60; }},
      {"speedOfSound_ft_s", [](const Outputs& o) { return o.speed_of_sound / kFoot; }},
      {"airDensity_slug_ft3", [](const Outputs& o) { return o.air_density / kSlugPerFt3; }},
      {"ambientPressure_lbf_ft2", [](const Outputs& o) { return o.air_pressure / kPsf; }},
      {"ambientTemperature_dgR", [](const Outputs& o) { return o.air_temperature * 1.8; }},
      {"aero_bodyForce_lbf_X", [](const Outputs& o) { return o.aero_force_body.x() / kPound; }},
      {"aero_bodyForce_lbf_Y", [](const Outputs& o) { return o.aero_force_body.y() / kPound; }},
      {"aero_bodyForce_lbf_Z", [](const Outputs& o) { return o.aero_force_body.z() / kPound; }},
      {"aero_bodyMoment_ftlbf_L", [](const Outputs& o) { return o.aero_moment_body.x() / (kPound * kFoot); }},
      {"aero_bodyMoment_ftlbf_M", [](const Outputs& o) { return o.aero_moment_body.y() / (kPound * kFoot); }},
      {"aero_bodyMoment_ftlbf_N", [](const Outputs& o) { return o.aero_moment_body.z() / (kPound * kFoot); }},
      {"mach", [](const Outputs& o) { return o.mach; }},
      {"dynamicPressure_lbf_ft2", [](const Outputs& o) { return o.dynamic_pressure / kPsf; }},
      {"trueAirspeed_nmi_h", [](const Outputs& o) { return o.airspeed / kKnot; }},
  };
}

template <class C>
std::vector<std::string> names(const std::vector<C>& columns) {
  std::vector<std::string> n;
  for (const C& c : columns) n.push_back(c.name);
  return n;
}

}  // namespace

FlightRecorder::FlightRecorder(CsvStyle style, BodyAxes axes, bool round_earth)
    : columns_(style == CsvStyle::kNasa ? nasa_columns<Column>() : fvss_columns<Column>(axes, round_earth)),
      table_(names(columns_)) {
  row_.resize(columns_.size());
}

void FlightRecorder::record(const fdm::Outputs& o) {
  for (std::size_t i = 0; i < columns_.size(); ++i) row_[i] = columns_[i].value(o);
  table_.add_row(row_);
}

}  // namespace fvss::flight
