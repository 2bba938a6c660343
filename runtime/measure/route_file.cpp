#include "runtime/measure/route_file.h"

#include <nlohmann/json.hpp>

#include "runtime/fdm_io/json_reader.h"
#include "runtime/fdm_io/vehicle_file.h"

namespace fvss::measure {
namespace {

using fdm_io::ObjectReader;
using fdm_io::Range;

// The config's file with the route's sections in place of its own, for the config's parser.
Result<flight::AppConfig> config_with(const flight::AppConfig& config, const std::string& config_text,
                                      const nlohmann::json& route, const std::string& source) {
  nlohmann::json merged = nlohmann::json::parse(config_text, nullptr, false);
  if (merged.is_discarded()) return Error{config.source.filename().string() + ": not valid JSON"};
  for (const char* section : {"initial", "autopilot", "aircraft"})
    if (route.contains(section)) merged[section] = route[section];
  auto parsed = flight::parse_app_config(merged.dump(), config.source.parent_path(), source);
  if (!parsed) return parsed.take_error();
  parsed->source = config.source;
  parsed->database = config.database;  // a --database override stays
  return parsed;
}

}  // namespace

Result<HeadlessRoute> load_route(const flight::AppConfig& config, const std::filesystem::path& route_path) {
  auto config_text = fdm_io::read_text_file(config.source);
  if (!config_text) return config_text.take_error();
  auto text = fdm_io::read_text_file(route_path);
  if (!text) return text.take_error();
  return parse_route(config, *config_text, *text, route_path);
}

Result<HeadlessRoute> parse_route(const flight::AppConfig& config, const std::string& config_text,
                                  const std::string& route_text, const std::filesystem::path& route_path) {
  const std::string source = route_path.filename().string();
  const nlohmann::json j = nlohmann::json::parse(route_text, nullptr, false);
  if (j.is_discarded()) return Error{source + ": not valid JSON"};
  auto sink = std::make_shared<fdm_io::ErrorSink>();
  ObjectReader r(j, "", sink);
  HeadlessRoute route;
  route.source = route_path;
  const std::string format = r.text("format");
  if (!r.failed() && format != kRouteFormat) sink->fail("format '" + format + "' is not " + kRouteFormat);
  route.name = r.text_or("name", route_path.stem().string());
  r.texts_or("notes");
  if (r.has("duration_s")) route.duration_s = r.number("duration_s", Range{1, kMaxRouteDuration_s});
  if (auto t = r.optional_object("terrain_following")) {
    route.height_agl_m = t->number("height_agl_m", Range{30, 5000});
    t->finish();
  }
  if (r.has("trajectory_csv")) {
    const std::filesystem::path csv(r.text("trajectory_csv"));
    route.trajectory_csv = csv.is_absolute() ? csv : (route_path.parent_path() / csv).lexically_normal();
  }
  // The config's sections are checked by the config's parser below.
  for (const char* section : {"initial", "autopilot", "aircraft"})
    if (r.has(section)) r.optional_object(section);
  r.finish();
  if (!sink->first && route.trajectory_csv && route.height_agl_m)
    sink->fail("terrain_following: a recorded trajectory flies as it was recorded");
  if (!sink->first && !route.trajectory_csv && !j.contains("autopilot") && !route.duration_s)
    sink->fail("missing field autopilot (or duration_s, or trajectory_csv)");
  if (sink->first) return Error{source + ": " + *sink->first};
  auto merged = config_with(config, config_text, j, source);
  if (!merged) return merged.take_error();
  route.config = std::move(*merged);
  return route;
}

}  // namespace fvss::measure
