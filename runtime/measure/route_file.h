// A measurement route (format "fvss-route-1", data/routes/README.md): what a headless run (or
// the viewer, given --route) flies over the config's database. Its "initial" and "autopilot" sections are the config's own
// (app_config.h), parsed by the config's parser, and replace the config's; the route adds:
//   "duration_s"          simulated seconds to fly (default: until the autopilot's route is
//                         complete, at most kMaxRouteDuration_s)
//   "terrain_following"   {"height_agl_m": 300}: the autopilot's altitude target becomes the
//                         highest known ground along the next 20 s of track plus this height
//                         (app::Flight::set_terrain_following)
//   "trajectory_csv"      a recorded flight (the CSV of fvss-fly --csv) replayed instead of flown
// A bad route is one error naming the route file and the field.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "formats/result.h"
#include "runtime/flight/app_config.h"

namespace fvss::measure {

inline constexpr const char* kRouteFormat = "fvss-route-1";
inline constexpr double kMaxRouteDuration_s = 3600;

struct HeadlessRoute {
  std::string name;
  std::filesystem::path source;
  flight::AppConfig config;  // the configuration with the route's initial state and autopilot
  std::optional<double> duration_s;
  std::optional<double> height_agl_m;                 // terrain following
  std::optional<std::filesystem::path> trajectory_csv;  // resolved against the route's folder
};

// `config` is already loaded (its own errors are its own); the route's errors name the route.
Result<HeadlessRoute> load_route(const flight::AppConfig& config, const std::filesystem::path& route_path);

// The same from texts already read: `config_text` is the text `config` was parsed from.
// Reads no file (a trajectory CSV is only named here).
Result<HeadlessRoute> parse_route(const flight::AppConfig& config, const std::string& config_text,
                                  const std::string& route_text, const std::filesystem::path& route_path);

}  // namespace fvss::measure
