// Route files and the budget option: what a good route gives, and one clear error naming the
// route file and the field for each way a route can be wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "runtime/flight/app_config.h"
#include "runtime/measure/headless_command.h"
#include "runtime/measure/route_file.h"
#include "tests/measure/test_databases.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;

struct RouteFiles {
  fs::path dir = scratch_dir("route_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  flight::AppConfig config = flight::load_app_config(write_test_config(dir, dir / "no-database-needed")).value();

  Result<measure::HeadlessRoute> load(const std::string& text) {
    const fs::path path = dir / "route.json";
    std::ofstream(path) << text;
    return measure::load_route(config, path);
  }
};

TEST(RouteFile, TakesTheConfigsSectionsAndItsOwnKeys) {
  RouteFiles f;
  const auto route = f.load(R"({"format": "fvss-route-1", "name": "r", "duration_s": 90,
      "terrain_following": {"height_agl_m": 300},
      "initial": {"north_m": 10, "east_m": 20, "altitude_m": 500, "heading_deg": 90, "airspeed_km_h": 200},
      "autopilot": {"engaged": true, "route": [{"north_m": 1000, "east_m": 0, "altitude_m": 600}]}})");
  ASSERT_TRUE(route) << route.error();
  EXPECT_EQ(route->name, "r");
  EXPECT_DOUBLE_EQ(*route->duration_s, 90);
  EXPECT_DOUBLE_EQ(*route->height_agl_m, 300);
  EXPECT_DOUBLE_EQ(route->config.initial.altitude_msl, 500);
  EXPECT_DOUBLE_EQ(route->config.initial.airspeed, 200 / 3.6);
  ASSERT_EQ(route->config.autopilot.route.size(), 1u);
  EXPECT_TRUE(route->config.autopilot.engaged_at_start);
  EXPECT_EQ(route->config.database, f.config.database);  // the config's, or its --database override
}

TEST(RouteFile, TrajectoryIsRelativeToTheRoute) {
  RouteFiles f;
  const auto route = f.load(R"({"format": "fvss-route-1", "trajectory_csv": "flight.csv"})");
  ASSERT_TRUE(route) << route.error();
  EXPECT_EQ(*route->trajectory_csv, (f.dir / "flight.csv").lexically_normal());
}

TEST(RouteFile, BadRoutesAreOneErrorNamingTheFileAndField) {
  RouteFiles f;
  const std::pair<std::string, std::string> cases[] = {
      {"{not json", "route.json: not valid JSON"},
      {R"({"format": "fvss-app-1", "duration_s": 10})", "route.json: format 'fvss-app-1' is not fvss-route-1"},
      {R"({"format": "fvss-route-1", "duration_s": 10, "speed": 3})", "speed"},
      {R"({"format": "fvss-route-1", "duration_s": -5})", "duration_s"},
      {R"({"format": "fvss-route-1"})", "missing field autopilot"},
      {R"({"format": "fvss-route-1", "trajectory_csv": "a.csv", "terrain_following": {"height_agl_m": 300}})",
       "terrain_following"},
      {R"({"format": "fvss-route-1", "duration_s": 10, "terrain_following": {"height_agl_m": 3}})", "height_agl_m"},
      {R"({"format": "fvss-route-1", "autopilot": {"route": [{"north_m": 0, "east_m": 0}]}})",
       "route.json: missing field autopilot.route[0].altitude_m"},
      {R"({"format": "fvss-route-1", "duration_s": 10, "initial": {"north_m": 0, "east_m": 0, "altitude_m": 500, "airspeed_km_h": -3}})",
       "route.json: initial.airspeed_km_h"},
  };
  for (const auto& [text, expected] : cases) {
    const auto route = f.load(text);
    ASSERT_FALSE(route) << text;
    EXPECT_NE(route.error().find(expected), std::string::npos) << route.error();
    EXPECT_EQ(route.error().find('\n'), std::string::npos) << route.error();
  }
  EXPECT_FALSE(measure::load_route(f.config, f.dir / "absent.json"));
}

TEST(RouteFile, BudgetAcceptsBytesAndBinarySuffixesAndRejectsNonsense) {
  EXPECT_EQ(*measure::parse_budget("536870912"), 536870912u);
  EXPECT_EQ(*measure::parse_budget("512M"), 536870912u);
  EXPECT_EQ(*measure::parse_budget("64MiB"), 67108864u);
  EXPECT_EQ(*measure::parse_budget("1.5G"), 1610612736u);
  for (const char* bad : {"", "abc", "12 M", "512MB", "-5M", "100", "inf"}) EXPECT_FALSE(measure::parse_budget(bad)) << bad;
}

}  // namespace
}  // namespace fvss::test
