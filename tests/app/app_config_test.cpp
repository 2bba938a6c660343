// The application configuration: the shipped Shenyang file reads as the paper's experiment, and
// every kind of mistake is one error naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "runtime/flight/app_config.h"

namespace fvss::flight {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

const char* kMinimal = R"({
  "format": "fvss-app-1",
  "database": "db",
  "aircraft": {"vehicle": "plane.json"},
  "initial": {"north_m": 10, "east_m": -20, "altitude_m": 1500, "airspeed_m_s": 60}
})";

std::string with(const std::string& base, const std::string& key_value) {
  // Inserts key_value as the first member of the top-level object.
  return "{" + key_value + "," + base.substr(base.find('{') + 1);
}

TEST(AppConfig, ShippedShenyangConfigIsThePapersExperiment) {
  auto c = load_app_config(std::string(FVSS_SOURCE_DIR) + "/data/configs/shenyang.json");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->database, std::filesystem::path(FVSS_SOURCE_DIR) / "out/db/shenyang");
  EXPECT_EQ(c->aircraft.vehicle, std::filesystem::path(FVSS_SOURCE_DIR) / "data/aircraft/kitty_hawk_500.json");
  EXPECT_TRUE(c->initial.place.geographic);
  EXPECT_NEAR(c->initial.place.latitude_deg, 41.8, 0.1);  // Shenyang, 41.8 N 123.4 E
  EXPECT_NEAR(c->initial.place.longitude_deg, 123.4, 0.3);
  EXPECT_DOUBLE_EQ(c->initial.altitude_msl, 3000);
  EXPECT_DOUBLE_EQ(c->initial.airspeed, 250 / 3.6);
  EXPECT_EQ(c->initial.trim, TrimKind::kLevel);
  EXPECT_EQ(c->window.width_px, 1280);
  EXPECT_EQ(c->window.height_px, 720);
  EXPECT_TRUE(c->autopilot.engaged_at_start);
  EXPECT_GE(c->autopilot.route.size(), 2u);
  EXPECT_TRUE(c->weather.clouds.has_value());
  // 2024-06-21T10:30:00+08:00 is 02:30 UTC.
  EXPECT_DOUBLE_EQ(c->weather.time_unix_s, 1718937000.0);
}

TEST(AppConfig, ShippedF16ConfigFliesTheDaveMlF16At500KmH) {
  auto c = load_app_config(std::string(FVSS_SOURCE_DIR) + "/data/configs/shenyang_f16.json");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->aircraft.vehicle, std::filesystem::path(FVSS_SOURCE_DIR) / "data/aircraft/nasa_f16_s119.json");
  EXPECT_EQ(c->aircraft.model.value_or(""), std::filesystem::path(FVSS_SOURCE_DIR) / "out/db/f16.fvm");
  EXPECT_DOUBLE_EQ(c->initial.altitude_msl, 2000);
  EXPECT_DOUBLE_EQ(c->initial.airspeed, 500 / 3.6);
  EXPECT_TRUE(c->autopilot.engaged_at_start);
  EXPECT_EQ(c->autopilot.route.size(), 5u);
}

// make demo's flight: at rest on Taoxian's runway 24, then the autopilot's take-off.
TEST(AppConfig, ShippedTakeOffConfigStartsOnRunway24AndTakesOff) {
  auto c = load_app_config(std::string(FVSS_SOURCE_DIR) + "/data/configs/shenyang_takeoff.json");
  ASSERT_TRUE(c) << c.error();
  EXPECT_TRUE(c->initial.on_ground);
  EXPECT_TRUE(c->initial.gear_down);
  EXPECT_EQ(c->initial.trim, TrimKind::kNone);
  EXPECT_NEAR(c->initial.heading_true, 228.96 * kDeg, 1e-9);  // threshold 24 to threshold 06
  // 40 m in from OurAirports' threshold 24 (41.649300 N, 123.498001 E).
  EXPECT_NEAR(c->initial.place.latitude_deg, 41.6493, 0.0005);
  EXPECT_NEAR(c->initial.place.longitude_deg, 123.498, 0.0005);
  ASSERT_TRUE(c->autopilot.takeoff.has_value());
  EXPECT_DOUBLE_EQ(c->autopilot.takeoff->rotation_speed, 110 / 3.6);
  EXPECT_DOUBLE_EQ(c->autopilot.takeoff->climb_speed, 140 / 3.6);
  EXPECT_TRUE(c->autopilot.engaged_at_start);
  EXPECT_DOUBLE_EQ(c->autopilot.route.front().altitude_msl, 3000);
}

TEST(AppConfig, DefaultsAndUnitsOfAMinimalConfig) {
  auto c = parse_app_config(kMinimal, "/cfg", "m.json");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->database, std::filesystem::path("/cfg/db"));
  EXPECT_FALSE(c->initial.place.geographic);
  EXPECT_DOUBLE_EQ(c->initial.place.north_m, 10);
  EXPECT_DOUBLE_EQ(c->initial.place.east_m, -20);
  EXPECT_DOUBLE_EQ(c->initial.airspeed, 60);
  EXPECT_EQ(c->view.initial, ViewMode::kChase);
  EXPECT_NEAR(c->view.vertical_fov, 45 * kDeg, 1e-12);
  EXPECT_EQ(c->paging.policy, PagingPolicy::kPredictive);
  EXPECT_EQ(c->paging.budget_bytes, std::uint64_t{512} << 20);
  EXPECT_FALSE(c->weather.turbulence.enabled);
}

TEST(AppConfig, WindIsTheDirectionItBlowsFrom) {
  auto c = parse_app_config(with(kMinimal, R"("weather": {"wind": {"from_deg": 270, "speed_km_h": 36}})"), "/", "w.json");
  ASSERT_TRUE(c) << c.error();
  // A west wind moves the air east at 10 m/s.
  EXPECT_NEAR(c->weather.wind_ned.x(), 0, 1e-9);
  EXPECT_NEAR(c->weather.wind_ned.y(), 10, 1e-9);
}

struct BadCase {
  const char* what;
  std::string json;
  const char* expected;  // the part of the message that names the field or the problem
};

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, IsOneErrorNamingTheField) {
  auto c = parse_app_config(GetParam().json, "/", "bad.json");
  ASSERT_FALSE(c) << GetParam().what;
  EXPECT_EQ(c.error().rfind("bad.json: ", 0), 0u) << c.error();
  EXPECT_NE(c.error().find(GetParam().expected), std::string::npos) << c.error();
  EXPECT_EQ(c.error().find('\n'), std::string::npos) << c.error();
}

const std::string kNoInitial = R"({"format": "fvss-app-1", "database": "db", "aircraft": {"vehicle": "v.json"}})";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfig,
    ::testing::Values(
        BadCase{"not JSON", "{ nope", "not valid JSON"},
        BadCase{"wrong format", R"({"format": "acf"})", "format 'acf' is not fvss-app-1"},
        BadCase{"no initial state", kNoInitial, "missing field initial"},
        BadCase{"negative speed", with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "altitude_m": 100, "airspeed_km_h": -3})"),
                "initial.airspeed_km_h"},
        BadCase{"speed twice", with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "altitude_m": 100, "airspeed_km_h": 3, "airspeed_m_s": 1})"),
                "airspeed_km_h or airspeed_m_s, not both"},
        BadCase{"both place forms", with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "latitude_deg": 41, "longitude_deg": 123, "altitude_m": 100, "airspeed_m_s": 50})"),
                "initial: give latitude_deg/longitude_deg or north_m/east_m"},
        BadCase{"no place", with(kNoInitial, R"("initial": {"altitude_m": 100, "airspeed_m_s": 50})"),
                "initial: missing field latitude_deg"},
        BadCase{"altitude as text", with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "altitude_m": "high", "airspeed_m_s": 50})"),
                "initial.altitude_m: expected a number"},
        BadCase{"unknown key", with(kMinimal, R"("windw": {})"), "unknown field windw"},
        BadCase{"unknown nested key", with(kMinimal, R"("window": {"width": 800})"), "unknown field window.width"},
        BadCase{"fractional pixels", with(kMinimal, R"("window": {"width_px": 800.5})"), "window: width_px: expected a whole number"},
        BadCase{"bad view", with(kMinimal, R"("view": {"initial": "wing"})"), "view.initial: 'wing' is not one of chase, cockpit, tower, free"},
        BadCase{"time without zone", with(kMinimal, R"("weather": {"time": "2024-06-21T10:30:00"})"), "weather: time: "},
        BadCase{"impossible date", with(kMinimal, R"("weather": {"time": "2024-02-30T10:30:00Z"})"), "not a valid date"},
        BadCase{"visibility too small", with(kMinimal, R"("weather": {"visibility_m": 1})"), "weather.visibility_m"},
        BadCase{"cloud cover above 1", with(kMinimal, R"("weather": {"clouds": {"base_m": 2000, "coverage": 1.5}})"), "weather.clouds.coverage"},
        BadCase{"bad turbulence", with(kMinimal, R"("weather": {"turbulence": "extreme"})"), "weather.turbulence: 'extreme'"},
        BadCase{"bad policy", with(kMinimal, R"("paging": {"policy": "lazy"})"), "paging.policy"},
        BadCase{"tiny budget", with(kMinimal, R"("paging": {"budget_MiB": 1})"), "paging.budget_MiB"},
        BadCase{"route point without altitude", with(kMinimal, R"("autopilot": {"route": [{"north_m": 0, "east_m": 0}]})"),
                "missing field autopilot.route[0].altitude_m"},
        BadCase{"on the ground with the gear up",
                with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "on_ground": true, "gear_down": false})"),
                "a start on the ground has the gear down"},
        BadCase{"take-off without speeds", with(kMinimal, R"("autopilot": {"takeoff": {"climb_speed_km_h": 140}})"),
                "missing field rotation_speed_km_h"},
        BadCase{"trim without speed", with(kNoInitial, R"("initial": {"north_m": 0, "east_m": 0, "altitude_m": 100, "airspeed_m_s": 0})"),
                "level flight needs an airspeed"}),
    [](const auto& param_info) {
      std::string name = param_info.param.what;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(AppConfig, MissingFileIsAnErrorNamingIt) {
  auto c = load_app_config("/nonexistent/flight.json");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().find("/nonexistent/flight.json"), std::string::npos) << c.error();
}

TEST(Iso8601, InstantsWithTheirOffsets) {
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc_seconds("1970-01-01T00:00:00Z"), 0);
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc_seconds("2000-01-01T12:00:00Z"), 946728000);  // J2000.0 (UTC)
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc_seconds("2024-06-21T10:30:00+08:00"), 1718937000);
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc_seconds("2024-06-20T21:30-05:00"), 1718937000);  // seconds optional
  EXPECT_DOUBLE_EQ(*parse_iso8601_utc_seconds("2024-02-29T00:00:00Z"), 1709164800);    // a leap day
  EXPECT_FALSE(parse_iso8601_utc_seconds("2023-02-29T00:00:00Z"));
  EXPECT_FALSE(parse_iso8601_utc_seconds("2024-06-21T24:00:00Z"));
  EXPECT_FALSE(parse_iso8601_utc_seconds("2024-06-21T10:30:00"));
  EXPECT_FALSE(parse_iso8601_utc_seconds("2024-06-21T10:30:00+08:00 trailing"));
  EXPECT_FALSE(parse_iso8601_utc_seconds("yesterday"));
}

}  // namespace
}  // namespace fvss::flight
