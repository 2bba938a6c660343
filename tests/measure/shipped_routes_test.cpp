// The shipped routes (data/routes) over a coarse build of their region, the Shenyang demo area
// from ETOPO5 at 240 m posts (the demo database's 30 m would take minutes to build): in
// deterministic mode, predictive paging is never later than reactive paging on any of them, and
// each route is flown to its end with every tile of its last view loaded.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/flight/app_config.h"
#include "runtime/measure/headless_run.h"
#include "tests/measure/test_databases.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;

measure::HeadlessResult fly(const measure::HeadlessRoute& route, paging::PagerPolicy policy) {
  measure::HeadlessOptions o;
  o.deterministic = true;
  o.policy = policy;
  o.frame_step_s = 0.1;  // the FDM steps at its own rate; 10 paging frames a second keep the test short
  o.warn = [](const std::string& line) { ADD_FAILURE() << line; };
  return measure::run_headless(route, o).value();
}

TEST(ShippedRoutes, PredictiveIsNeverLaterThanReactive) {
  const fs::path dir = scratch_dir("shipped_routes");
  const fs::path database = build_coarse_shenyang_database(dir);
  flight::AppConfig config = flight::load_app_config(fs::path(FVSS_SOURCE_DIR) / "data/configs/shenyang.json").value();
  config.database = database;
  int routes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(FVSS_SOURCE_DIR) / "data/routes")) {
    if (entry.path().extension() != ".json") continue;
    ++routes;
    // The F-16 route flies NASA's DAVE-ML models, which are in ../shared.
    if (entry.path().filename() == "fast_500kmh_f16.json" &&
        !shared_file("checkcases/models/F16_S119_source/F16_aero.dml")) {
      std::printf("fast_500kmh_f16.json: not flown: ../shared/data/checkcases (the F-16's models) is absent\n");
      continue;
    }
    const auto route = measure::load_route(config, entry.path());
    ASSERT_TRUE(route) << route.error();
    const auto predictive = fly(*route, paging::PagerPolicy::kPredictive);
    const auto reactive = fly(*route, paging::PagerPolicy::kReactive);
    const auto& p = predictive.flight->pager().stats();
    const auto& r = reactive.flight->pager().stats();
    const std::string name = entry.path().filename().string();
    EXPECT_LE(p.late_episodes, r.late_episodes) << name;
    EXPECT_LE(p.late_time_total_s, r.late_time_total_s + 1e-9) << name;
    EXPECT_TRUE(predictive.problem.empty()) << name << ": " << predictive.problem;
    EXPECT_TRUE(predictive.end_complete && reactive.end_complete) << name;
    EXPECT_GT(predictive.route_s, 120) << name << ": flown to its end";
    if (route->height_agl_m) {
      // Terrain following holds the height over the highest ground ahead: never much below it
      // (the autopilot's altitude loop lags by some tens of metres on a climb), above it where
      // the ground falls away.
      double lowest = 1e9;
      for (const measure::FrameRecord& f : predictive.flight->records())
        if (std::isfinite(f.height_agl_m)) lowest = std::min(lowest, f.height_agl_m);
      EXPECT_GT(lowest, 0.75 * *route->height_agl_m) << name;
      std::printf("%s: lowest %.0f m above the ground\n", name.c_str(), lowest);
    }
    std::printf("%s: late tiles predictive %llu (%.3f s), reactive %llu (%.3f s)\n", name.c_str(),
                static_cast<unsigned long long>(p.late_episodes), p.late_time_total_s,
                static_cast<unsigned long long>(r.late_episodes), r.late_time_total_s);
  }
  EXPECT_EQ(routes, 5);
}

}  // namespace
}  // namespace fvss::test
