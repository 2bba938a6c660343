#include "runtime/flight/app_config.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "runtime/fdm_io/json_reader.h"
#include "runtime/fdm_io/vehicle_file.h"

namespace fvss::flight {
namespace {

using fdm_io::ObjectReader;
using fdm_io::Range;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKmH = 1.0 / 3.6;

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : (base / path).lexically_normal();
}

int integer(ObjectReader& r, const char* key, int fallback, int min, int max) {
  const double x = r.number_or(key, fallback, Range{static_cast<double>(min), static_cast<double>(max)});
  if (!r.failed() && x != std::floor(x)) r.fail(std::string(key) + ": expected a whole number");
  return static_cast<int>(x);
}

// Exactly one of latitude_deg/longitude_deg or north_m/east_m.
Place place(ObjectReader& r) {
  Place p;
  const bool geo = r.has("latitude_deg") || r.has("longitude_deg");
  const bool local = r.has("north_m") || r.has("east_m");
  if (geo == local) {
    r.fail(geo ? "give latitude_deg/longitude_deg or north_m/east_m, not both"
               : "missing field latitude_deg/longitude_deg (or north_m/east_m)");
    return p;
  }
  p.geographic = geo;
  if (geo) {
    p.latitude_deg = r.number("latitude_deg", Range{-85, 85});
    p.longitude_deg = r.number("longitude_deg", Range{-180, 180});
  } else {
    p.north_m = r.number("north_m", Range{-1e7, 1e7});
    p.east_m = r.number("east_m", Range{-1e7, 1e7});
  }
  return p;
}

// A speed given as <base>_km_h or <base>_m_s (not both); `fallback` < 0 makes it required.
double speed(ObjectReader& r, const std::string& base, double fallback, Range range) {
  const std::string kmh = base + "_km_h", ms = base + "_m_s";
  const bool has_kmh = r.has(kmh.c_str()), has_ms = r.has(ms.c_str());
  if (has_kmh && has_ms) {
    r.fail("give " + kmh + " or " + ms + ", not both");
    return 0;
  }
  if (has_kmh) return r.number(kmh.c_str(), Range{range.min / kKmH, range.max / kKmH}) * kKmH;
  if (has_ms) return r.number(ms.c_str(), range);
  if (fallback < 0) r.fail("missing field " + kmh + " (or " + ms + ")");
  return std::max(fallback, 0.0);
}

AircraftConfig aircraft(ObjectReader r, const std::filesystem::path& base) {
  AircraftConfig a;
  a.vehicle = resolve(base, r.text("vehicle"));
  if (r.has("model")) a.model = resolve(base, r.text("model"));
  a.pilot_eye_body = r.vector3_or("pilot_eye_m", a.pilot_eye_body);
  r.finish();
  return a;
}

InitialConfig initial(ObjectReader r) {
  InitialConfig c;
  c.place = place(r);
  c.on_ground = r.boolean_or("on_ground", false);
  c.altitude_msl = c.on_ground ? 0 : r.number("altitude_m", Range{-500, 20000});
  c.heading_true = r.number_or("heading_deg", 0, Range{-360, 360}) * kDeg;
  c.airspeed = c.on_ground ? 0 : speed(r, "airspeed", -1, Range{0, 300});
  c.trim = c.on_ground ? TrimKind::kNone : static_cast<TrimKind>(r.choice("trim", {"none", "level"}, 1));
  if (c.on_ground) c.gear_down = true;
  c.pitch = r.number_or("pitch_deg", 0, Range{-90, 90}) * kDeg;
  c.roll = r.number_or("roll_deg", 0, Range{-180, 180}) * kDeg;
  c.throttle = r.number_or("throttle", c.throttle, Range{0, 1});
  c.gear_down = r.boolean_or("gear_down", c.gear_down);
  if (!r.failed() && c.on_ground && !c.gear_down) r.fail("on_ground: a start on the ground has the gear down");
  c.flaps = r.number_or("flaps", c.flaps, Range{0, 1});
  if (!r.failed() && c.trim == TrimKind::kLevel && !(c.airspeed > 0)) r.fail("trim: level flight needs an airspeed");
  r.finish();
  return c;
}

WindowConfig window(ObjectReader r) {
  WindowConfig w;
  w.width_px = integer(r, "width_px", w.width_px, 64, 16384);
  w.height_px = integer(r, "height_px", w.height_px, 64, 16384);
  w.fullscreen = r.boolean_or("fullscreen", w.fullscreen);
  r.finish();
  return w;
}

ViewConfig view(ObjectReader r) {
  ViewConfig v;
  const int mode = r.choice("initial", {"chase", "cockpit", "tower", "free"}, 0);
  v.initial = static_cast<ViewMode>(mode);
  v.vertical_fov = r.number_or("vertical_fov_deg", v.vertical_fov / kDeg, Range{5, 120}) * kDeg;
  v.cockpit_vertical_fov = r.number_or("cockpit_vertical_fov_deg", v.cockpit_vertical_fov / kDeg, Range{5, 120}) * kDeg;
  if (auto c = r.optional_object("chase")) {
    v.chase.distance_m = c->number_or("distance_m", v.chase.distance_m, Range{1, 2000});
    v.chase.height_m = c->number_or("height_m", v.chase.height_m, Range{-500, 2000});
    c->finish();
  }
  if (auto t = r.optional_object("tower")) {
    if (t->has("latitude_deg") || t->has("longitude_deg") || t->has("north_m") || t->has("east_m"))
      v.tower.place = place(*t);
    v.tower.height_agl_m = t->number_or("height_agl_m", v.tower.height_agl_m, Range{0, 5000});
    t->finish();
  }
  r.finish();
  return v;
}

Eigen::Vector3d wind(ObjectReader r) {
  // Meteorological convention: the direction the wind blows from, clockwise from true north.
  const double from = r.number("from_deg", Range{-360, 360}) * kDeg;
  const double v = speed(r, "speed", -1, Range{0, 100});
  r.finish();
  return Eigen::Vector3d(-v * std::cos(from), -v * std::sin(from), 0);
}

WeatherConfig weather(ObjectReader r) {
  WeatherConfig w;
  w.visibility_m = r.number_or("visibility_m", w.visibility_m, Range{50, 500000});
  if (auto c = r.optional_object("clouds")) {
    CloudConfig cloud;
    cloud.base_msl_m = c->number("base_m", Range{0, 15000});
    cloud.coverage = c->number_or("coverage", cloud.coverage, Range{0, 1});
    c->finish();
    w.clouds = cloud;
  }
  w.time_iso = r.text_or("time", w.time_iso);
  if (!r.failed()) {
    auto t = parse_iso8601_utc_seconds(w.time_iso);
    if (!t) r.fail("time: " + t.error());
    else w.time_unix_s = *t;
  }
  if (auto wi = r.optional_object("wind")) w.wind_ned = wind(std::move(*wi));
  const int severity = r.choice("turbulence", {"none", "light", "moderate", "severe"}, 0);
  w.turbulence.enabled = severity > 0;
  if (severity > 0) w.turbulence.severity = static_cast<fdm::TurbulenceSeverity>(severity - 1);
  w.turbulence.seed = static_cast<std::uint64_t>(r.number_or("turbulence_seed", 1, Range{0, 9.0e15}));
  r.finish();
  return w;
}

PagingConfig paging(ObjectReader r) {
  PagingConfig p;
  const double mib = r.number_or("budget_MiB", static_cast<double>(p.budget_bytes >> 20), Range{8, 1 << 20});
  p.budget_bytes = static_cast<std::uint64_t>(mib * (1 << 20));
  p.policy = static_cast<PagingPolicy>(r.choice("policy", {"predictive", "reactive"}, 0));
  p.max_pixel_error = r.number_or("max_pixel_error", p.max_pixel_error, Range{0.25, 64});
  p.max_texel_pixels = r.number_or("max_texel_pixels", p.max_texel_pixels, Range{1, 1024});
  p.prediction_horizon_s = r.number_or("prediction_s", p.prediction_horizon_s, Range{0, 600});
  p.workers = integer(r, "workers", p.workers, 1, 64);
  r.finish();
  return p;
}

AutopilotConfig autopilot(ObjectReader r) {
  AutopilotConfig a;
  a.engaged_at_start = r.boolean_or("engaged", a.engaged_at_start);
  if (r.has("route"))
    for (ObjectReader& w : r.objects("route")) {
      RoutePoint p;
      p.place = place(w);
      p.altitude_msl = w.number("altitude_m", Range{-500, 20000});
      p.airspeed = speed(w, "airspeed", 0, Range{0, 300});
      w.finish();
      a.route.push_back(p);
    }
  if (auto t = r.optional_object("takeoff")) {
    TakeoffConfig to;
    to.rotation_speed = speed(*t, "rotation_speed", -1, Range{5, 150});
    to.climb_speed = speed(*t, "climb_speed", -1, Range{5, 300});
    to.rotation_elevator = t->number_or("rotation_elevator", to.rotation_elevator, Range{0, 1});
    to.clear_height_m = t->number_or("clear_height_m", to.clear_height_m, Range{10, 3000});
    t->finish();
    a.takeoff = to;
  }
  r.finish();
  return a;
}

}  // namespace

const char* view_mode_name(ViewMode mode) {
  switch (mode) {
    case ViewMode::kChase: return "chase";
    case ViewMode::kCockpit: return "cockpit";
    case ViewMode::kTower: return "tower";
    case ViewMode::kFree: return "free";
  }
  return "?";
}

std::optional<ViewMode> view_mode_from_name(const std::string& name) {
  for (int i = 0; i < kViewModeCount; ++i)
    if (name == view_mode_name(static_cast<ViewMode>(i))) return static_cast<ViewMode>(i);
  return std::nullopt;
}

Result<AppConfig> parse_app_config(const std::string& text, const std::filesystem::path& base_dir,
                                   const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{source + ": not valid JSON"};
  auto sink = std::make_shared<fdm_io::ErrorSink>();
  ObjectReader r(j, "", sink);
  AppConfig c;
  const std::string format = r.text("format");
  if (!r.failed() && format != kAppConfigFormat) sink->fail("format '" + format + "' is not " + kAppConfigFormat);
  c.name = r.text_or("name", "");
  r.texts_or("notes");
  c.database = resolve(base_dir, r.text("database"));
  c.aircraft = aircraft(r.object("aircraft"), base_dir);
  c.initial = initial(r.object("initial"));
  if (auto w = r.optional_object("window")) c.window = window(std::move(*w));
  if (auto v = r.optional_object("view")) c.view = view(std::move(*v));
  if (auto w = r.optional_object("weather")) c.weather = weather(std::move(*w));
  else c.weather.time_unix_s = *parse_iso8601_utc_seconds(c.weather.time_iso);
  if (auto p = r.optional_object("paging")) c.paging = paging(std::move(*p));
  if (auto a = r.optional_object("autopilot")) c.autopilot = autopilot(std::move(*a));
  r.finish();
  if (sink->first) return Error{source + ": " + *sink->first};
  return c;
}

Result<AppConfig> load_app_config(const std::filesystem::path& path) {
  auto text = fdm_io::read_text_file(path);
  if (!text) return text.take_error();
  auto config = parse_app_config(*text, path.parent_path(), path.filename().string());
  if (config) config->source = path;
  return config;
}

}  // namespace fvss::flight
