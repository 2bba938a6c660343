#include "runtime/flight/flight_setup.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace fvss::flight {
namespace {

constexpr double kOutsideLimit_m = 100000;

// Distance of a point outside the data's rectangle (0 inside).
double outside_data(const formats::FramePoint& p, const formats::Manifest& m) {
  const double dx = std::max({m.data_min_x_m - p.x_m, 0.0, p.x_m - m.data_max_x_m});
  const double dy = std::max({m.data_min_y_m - p.y_m, 0.0, p.y_m - m.data_max_y_m});
  return std::hypot(dx, dy);
}

// A geographic place must be within the frame's reach before GeoFrame may project it.
Result<formats::FramePoint> checked_point(const Place& place, const formats::Manifest& m, const std::string& field) {
  if (place.geographic && std::abs(std::remainder(place.longitude_deg - m.frame.origin_longitude_deg, 360.0)) > 20)
    return Error{field + ": longitude " + std::to_string(place.longitude_deg) + " is far outside the database (its origin is at " +
                 std::to_string(m.frame.origin_longitude_deg) + ")"};
  const formats::FramePoint p = frame_point(place, formats::GeoFrame(m.frame));
  if (const double d = outside_data(p, m); d > kOutsideLimit_m) {
    char text[160];
    std::snprintf(text, sizeof text, ": lies %.0f km outside the database's data", d / 1000);
    return Error{field + text};
  }
  return p;
}

}  // namespace

formats::FramePoint frame_point(const Place& place, const formats::GeoFrame& frame) {
  if (!place.geographic) return formats::FramePoint{place.east_m, place.north_m};
  return frame.forward(formats::GeoPoint{place.latitude_deg, place.longitude_deg});
}

Result<FlightSetup> make_flight_setup(const AppConfig& config, const formats::Manifest& manifest) {
  const formats::GeoFrame frame(manifest.frame);
  const std::string source = config.source.filename().string() + ": ";
  auto start = checked_point(config.initial.place, manifest, "initial");
  if (!start) return Error{source + start.error()};
  FlightSetup s;
  s.grid_convergence = frame.convergence_rad(frame.inverse(*start));
  s.options.origin.latitude = manifest.frame.origin_latitude_deg * std::numbers::pi / 180;
  s.options.origin.longitude = manifest.frame.origin_longitude_deg * std::numbers::pi / 180;
  // A true bearing becomes a grid one by subtracting the convergence (geo_frame.h).
  const Eigen::Vector3d& w = config.weather.wind_ned;
  const double c = std::cos(-s.grid_convergence), sn = std::sin(-s.grid_convergence);
  s.options.wind_ned = Eigen::Vector3d(c * w.x() - sn * w.y(), sn * w.x() + c * w.y(), w.z());
  s.options.turbulence = config.weather.turbulence;

  const InitialConfig& in = config.initial;
  fdm::InitialCondition& ic = s.initial;
  ic.north = start->y_m;
  ic.east = start->x_m;
  ic.altitude = in.altitude_msl;
  ic.heading = in.heading_true - s.grid_convergence;
  ic.airspeed = in.airspeed;
  ic.pitch = in.pitch;
  ic.roll = in.roll;
  ic.trim = in.trim == TrimKind::kLevel ? fdm::TrimMode::kLevel : fdm::TrimMode::kNone;
  ic.controls.throttle = in.throttle;
  ic.controls.gear_down = in.gear_down;
  ic.controls.flaps = in.flaps;
  ic.on_ground = in.on_ground;
  if (in.on_ground) {  // at rest: idle, brakes on
    ic.controls.throttle = 0;
    ic.controls.brake_left = ic.controls.brake_right = 1;
  }

  for (std::size_t i = 0; i < config.autopilot.route.size(); ++i) {
    const RoutePoint& r = config.autopilot.route[i];
    auto p = checked_point(r.place, manifest, "autopilot.route[" + std::to_string(i) + "]");
    if (!p) return Error{source + p.error()};
    s.route.push_back(fdm::Waypoint{p->y_m, p->x_m, r.altitude_msl, r.airspeed});
  }
  s.autopilot_at_start = config.autopilot.engaged_at_start;
  if (const auto& t = config.autopilot.takeoff) {
    if (!in.on_ground) return Error{source + "autopilot.takeoff: the flight must start on the ground (initial.on_ground)"};
    s.takeoff = fdm::TakeoffPlan{ic.north, ic.east, ic.heading, t->rotation_speed, t->climb_speed, t->rotation_elevator,
                                 t->clear_height_m};
  }
  return s;
}

}  // namespace fvss::flight
