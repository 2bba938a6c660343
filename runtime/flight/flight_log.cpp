#include "runtime/flight/flight_log.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace fvss::flight {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

std::vector<std::string> columns() {
  return {"time_s", "east_m", "north_m", "altitude_m", "latitude_deg", "longitude_deg", "terrain_m", "height_agl_m",
          "airspeed_m_s", "airspeed_km_h", "equivalent_airspeed_m_s", "mach", "dynamic_pressure_pa",
          "u_m_s", "v_m_s", "w_m_s", "yaw_deg", "pitch_deg", "roll_deg", "heading_true_deg",
          "alpha_deg", "beta_deg", "vertical_speed_m_s", "load_factor",
          "elevator", "aileron", "rudder", "throttle", "engine_rpm", "thrust_n",
          "on_ground", "crashed", "waypoint", "cross_track_m"};
}

}  // namespace

FlightLog::FlightLog(const formats::GeoFrame& frame, double grid_convergence)
    : frame_(frame), grid_convergence_(grid_convergence), table_(columns()) {}

void FlightLog::record(const fdm::Outputs& o, const fdm::AutopilotStatus& ap) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double east = o.position_ned.y(), north = o.position_ned.x();
  const formats::GeoPoint geo = frame_.inverse(formats::FramePoint{east, north});
  const double agl = o.height_agl ? *o.height_agl : nan;
  const double heading_true = std::fmod((o.euler.yaw + grid_convergence_) * kDeg + 720.0, 360.0);
  const double row[] = {o.time, east, north, o.altitude, geo.latitude_deg, geo.longitude_deg,
                        o.height_agl ? o.altitude - agl : nan, agl,
                        o.airspeed, o.airspeed * 3.6, o.equivalent_airspeed, o.mach, o.dynamic_pressure,
                        o.v_body.x(), o.v_body.y(), o.v_body.z(), o.euler.yaw * kDeg, o.euler.pitch * kDeg,
                        o.euler.roll * kDeg, heading_true, o.alpha * kDeg, o.beta * kDeg, o.vertical_speed,
                        o.load_factor, o.controls.elevator, o.controls.aileron, o.controls.rudder, o.controls.throttle,
                        o.engine_rpm, o.thrust, o.on_ground ? 1.0 : 0.0, o.crashed ? 1.0 : 0.0,
                        ap.route ? static_cast<double>(ap.waypoint) : -1.0, ap.route ? ap.cross_track_error : 0.0};
  table_.add_row(row);
}

}  // namespace fvss::flight
