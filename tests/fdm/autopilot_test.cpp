// The autopilot flies the Kitty Hawk 500 hands-off: it captures and holds a new altitude,
// heading and airspeed, and follows a route of waypoints, staying near the route between them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/fdm/rotation.h"
#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;
using fvss::test::make_simulation;
using fvss::test::paper_condition;
using fvss::test::shipped_vehicle;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}
}  // namespace

TEST(Autopilot, CapturesAndHoldsAltitudeHeadingAndAirspeed) {
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"));
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  sim->autopilot().hold_altitude(3150);
  sim->autopilot().hold_heading(90 * kDeg);
  sim->autopilot().hold_airspeed(65);
  double worst_roll = 0;
  for (int i = 0; i < 120 * 150; ++i) {
    sim->step();
    worst_roll = std::max(worst_roll, std::abs(sim->outputs().euler.roll));
    ASSERT_FALSE(sim->outputs().crashed) << sim->outputs().crash_detail;
  }
  const Outputs& o = sim->outputs();
  std::printf("after 150 s: altitude %.2f m, heading %.2f deg, airspeed %.2f m/s, max roll %.1f deg\n", o.altitude,
              o.euler.yaw / kDeg, o.airspeed, worst_roll / kDeg);
  // Settled in calm air: within 2 m, 0.5 deg and 0.5 m/s, and banking no more than its limit.
  EXPECT_NEAR(o.altitude, 3150, 2.0);
  EXPECT_NEAR(wrap_pi(o.euler.yaw - 90 * kDeg), 0, 0.5 * kDeg);
  EXPECT_NEAR(o.airspeed, 65, 0.5);
  EXPECT_LT(worst_roll, 26 * kDeg);
  EXPECT_LT(std::abs(o.vertical_speed), 0.2);
}

TEST(Autopilot, FollowsARouteOfWaypoints) {
  SimulationOptions options;
  options.wind_ned = {0, -6, 0};  // a crosswind from the east on the first leg
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"), options);
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  const std::vector<Waypoint> route = {
      {6000, 0, 3000, 0}, {6000, 6000, 3100, 0}, {0, 6000, 3100, 60}, {0, 0, 3000, 0}};
  sim->autopilot().follow_route(route);
  std::vector<Eigen::Vector2d> corners = {{0, 0}};
  for (const Waypoint& w : route) corners.emplace_back(w.north, w.east);
  double worst_off_route = 0;
  int last_waypoint = 0;
  for (int i = 0; i < 120 * 600 && !sim->autopilot().status().route_complete; ++i) {
    sim->step();
    const Outputs& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    const AutopilotStatus& s = sim->autopilot().status();
    ASSERT_GE(s.waypoint, last_waypoint);  // in order, never back
    last_waypoint = s.waypoint;
    const Eigen::Vector2d p = o.position_ned.head<2>();
    double off = 1e9;
    for (std::size_t k = 0; k + 1 < corners.size(); ++k) off = std::min(off, distance_to_segment(p, corners[k], corners[k + 1]));
    worst_off_route = std::max(worst_off_route, off);
  }
  const Outputs& o = sim->outputs();
  std::printf("route: complete %d at %.0f s, worst distance from the route %.0f m, end altitude %.1f m\n",
              sim->autopilot().status().route_complete, o.time, worst_off_route, o.altitude);
  EXPECT_TRUE(sim->autopilot().status().route_complete);
  EXPECT_EQ(sim->autopilot().status().waypoint, 3);
  // Turns at 25 deg of bank have a 1 km radius: started a lead distance early, the arc cuts
  // the corner by R (sqrt 2 - 1) at most; 500 m bounds that and the crosswind's drift.
  EXPECT_LT(worst_off_route, 500);
  EXPECT_NEAR(o.altitude, 3000, 15);
  EXPECT_LT(o.position_ned.head<2>().norm(), 1500);
}
