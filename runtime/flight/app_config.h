// The application configuration (the role of the paper's Vega Prime .acf): one JSON file
// (format "fvss-app-1", data/configs/README.md) naming the database, the aircraft, where and how
// the flight starts, the window and view, the weather, the paging budget and an optional
// autopilot route. Parsed once at the edge into these typed structs, SI inside (angles in
// radians, speeds m/s, heights m) whatever unit a key names; paths are resolved against the
// config file's folder. A bad config is one error naming the file and the field:
//   "shenyang.json: initial.airspeed_km_h: -3 is not positive".
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/turbulence.h"

namespace fvss::flight {

inline constexpr const char* kAppConfigFormat = "fvss-app-1";

// A horizontal position given either way; resolved into the database frame once the database's
// frame is known (place.h).
struct Place {
  bool geographic = false;
  double latitude_deg = 0, longitude_deg = 0;  // when geographic, WGS-84
  double north_m = 0, east_m = 0;              // database frame, when not geographic
};

struct AircraftConfig {
  std::filesystem::path vehicle;               // data/aircraft/*.json (fvss-vehicle-1)
  std::optional<std::filesystem::path> model;  // the visual model (.fvm), optional
  // The pilot's eye relative to the vehicle's reference point, body axes (x fwd, y right, z down).
  Eigen::Vector3d pilot_eye_body{0.4, -0.3, -0.9};
};

enum class TrimKind { kNone, kLevel };

struct InitialConfig {
  Place place;
  double altitude_msl = 0;   // m
  double heading_true = 0;   // rad, from true north clockwise
  double airspeed = 0;       // m/s true
  TrimKind trim = TrimKind::kLevel;
  double pitch = 0, roll = 0;  // rad, untrimmed starts only
  double throttle = 0.6;       // untrimmed starts only, 0..1
  bool gear_down = false;
  double flaps = 0;            // 0..1 of full flap
  // At rest on the terrain at the place, gear down and brakes on (altitude, airspeed and trim
  // are then not given): a take-off's start.
  bool on_ground = false;
};

struct WindowConfig {
  int width_px = 1280, height_px = 720;
  bool fullscreen = false;
};

enum class ViewMode { kChase, kCockpit, kTower, kFree };
inline constexpr int kViewModeCount = 4;
const char* view_mode_name(ViewMode mode);
std::optional<ViewMode> view_mode_from_name(const std::string& name);

struct ChaseConfig {
  double distance_m = 22;  // behind the aircraft along its heading
  double height_m = 5;     // above it
};

struct TowerConfig {
  std::optional<Place> place;   // absent: beside the start, 1.5 km to the right of the heading
  double height_agl_m = 40;     // eye above the ground there
};

struct ViewConfig {
  ViewMode initial = ViewMode::kChase;
  double vertical_fov = std::numbers::pi / 4;          // rad (45 deg): chase, tower and free views
  double cockpit_vertical_fov = std::numbers::pi / 3;  // rad (60 deg): the pilot sees wider
  ChaseConfig chase;
  TowerConfig tower;
};

struct CloudConfig {
  double base_msl_m = 0;
  double coverage = 0.4;  // fraction of the sky covered, 0..1
};

struct WeatherConfig {
  double visibility_m = 30000;  // meteorological optical range (5 % contrast, WMO)
  std::optional<CloudConfig> clouds;
  // Time of day as an ISO 8601 date-time with its UTC offset: "2024-06-21T10:00:00+08:00".
  std::string time_iso = "2024-06-21T10:00:00+08:00";
  double time_unix_s = 0;        // the same instant, seconds since 1970-01-01T00:00:00Z
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();  // m/s, the air's velocity, true north
  fdm::TurbulenceOptions turbulence;
};

enum class PagingPolicy { kPredictive, kReactive };

struct PagingConfig {
  std::uint64_t budget_bytes = std::uint64_t{512} << 20;
  PagingPolicy policy = PagingPolicy::kPredictive;
  double max_pixel_error = 2.0;
  // A texel wider than this many pixels looks blurred: the next level is read. 6 keeps the
  // demo's frame time at the texture-less figure (4 cost llvmpipe a third more triangles).
  double max_texel_pixels = 6.0;
  double prediction_horizon_s = 20;
  int workers = 2;
};

struct RoutePoint {
  Place place;
  double altitude_msl = 0;  // m
  double airspeed = 0;      // m/s; 0 keeps the previous target
};

// A hands-off take-off from the initial place (on the ground) along its heading, then the route.
struct TakeoffConfig {
  double rotation_speed = 0;     // m/s true
  double climb_speed = 0;        // m/s true
  double rotation_elevator = 0.35;
  double clear_height_m = 150;
};

struct AutopilotConfig {
  bool engaged_at_start = false;
  std::vector<RoutePoint> route;  // empty: the autopilot holds altitude, heading and airspeed
  std::optional<TakeoffConfig> takeoff;
};

struct AppConfig {
  std::string name;
  std::filesystem::path source;    // the config file
  std::filesystem::path database;  // the database directory
  AircraftConfig aircraft;
  InitialConfig initial;
  WindowConfig window;
  ViewConfig view;
  WeatherConfig weather;
  PagingConfig paging;
  AutopilotConfig autopilot;
};

// `base_dir` resolves relative paths; `source_name` prefixes every error.
Result<AppConfig> parse_app_config(const std::string& json_text, const std::filesystem::path& base_dir,
                                   const std::string& source_name);
Result<AppConfig> load_app_config(const std::filesystem::path& path);

// "2024-06-21T10:00:00+08:00" (or "...Z") as seconds since the Unix epoch; fails on anything else.
Result<double> parse_iso8601_utc_seconds(const std::string& text);

}  // namespace fvss::flight
