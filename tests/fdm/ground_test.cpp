// The Kitty Hawk 500 on its gear: at rest it settles at the height the static loads on its
// springs give, without jitter or sinking; dropped gently it touches down and settles;
// dropped hard it is a crash with a reason; with full throttle it rolls, reaches rotation
// speed and lifts off; a gear-up landing scrapes the belly.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

namespace {

constexpr double kGround = 120.0;  // m MSL, a flat field

SimulationOptions on_field() {
  SimulationOptions o;
  o.terrain = [](double, double) -> std::optional<double> { return kGround; };
  return o;
}

// The static solution of the shipped gear by hand: loads from the moment balance about the
// centre of mass (nose 1.9 m ahead, mains 0.45 m behind), deflections F/k, the CG 1.25 m above
// the uncompressed contact points; the CG's height above the line through the deflected
// wheels. Small-angle: the resulting pitch is 0.03 deg.
double static_cg_height() {
  const double weight = 1000 * kStandardGravity;
  const double nose = weight * 0.45 / 2.35, main = (weight - nose) / 2;
  const double d_nose = nose / 24000, d_main = main / 50000;
  return 1.25 - (d_main + (d_nose - d_main) * 0.45 / 2.35);
}

}  // namespace

TEST(Ground, AtRestSettlesAtTheStaticHeightWithoutJitterOrSinking) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.on_ground = true;
  ic.heading = 0.7;
  ic.controls.ignition = false;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  EXPECT_TRUE(sim->outputs().on_ground);
  const double expected = kGround + static_cg_height();
  double highest = -1e9, lowest = 1e9, fastest = 0;
  Eigen::Vector3d at_10s = Eigen::Vector3d::Zero();
  for (int i = 0; i < 120 * 60; ++i) {
    sim->step();
    const Outputs& o = sim->outputs();
    if (i == 120 * 10) at_10s = o.position_ned;
    if (i < 120 * 10) continue;
    highest = std::max(highest, o.altitude);
    lowest = std::min(lowest, o.altitude);
    fastest = std::max(fastest, o.v_ned.norm());
  }
  const Outputs& o = sim->outputs();
  EXPECT_FALSE(o.crashed) << o.crash_detail;
  EXPECT_FALSE(o.touchdown);
  // The linear small-angle static solution vs the simulation's exact geometry: 1 mm.
  EXPECT_NEAR(o.altitude, expected, 1e-3);
  // No jitter, no sinking, no creeping over the last 50 s.
  EXPECT_LT(highest - lowest, 1e-6);
  EXPECT_LT(fastest, 1e-6);
  EXPECT_LT((o.position_ned - at_10s).norm(), 1e-5);
  for (const GearLegOutput& g : o.gear) {
    EXPECT_TRUE(g.in_contact);
    EXPECT_GT(g.compression, 0.07);
    EXPECT_LT(g.compression, 0.09);
  }
  EXPECT_NEAR(o.gear[0].normal_force + o.gear[1].normal_force + o.gear[2].normal_force, 1000 * kStandardGravity, 1e-3);
}

TEST(Ground, GentleDropTouchesDownAndSettles) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.altitude = kGround + 1.25 + 0.2;  // wheels 20 cm above the field, level, at rest
  ic.controls.ignition = false;
  ASSERT_TRUE(sim->reset(ic).ok());
  bool touched = false;
  for (int i = 0; i < 120 * 10; ++i) {
    sim->step();
    touched = touched || sim->outputs().touchdown;
  }
  const Outputs& o = sim->outputs();
  ASSERT_TRUE(touched);
  ASSERT_TRUE(o.last_touchdown.has_value());
  // Free fall of 0.2 m: 1.98 m/s (drag at 2 m/s takes 0.5% of it).
  EXPECT_NEAR(o.last_touchdown->sink_rate, std::sqrt(2 * kStandardGravity * 0.2), 0.02);
  EXPECT_FALSE(o.crashed) << o.crash_detail;
  EXPECT_TRUE(o.on_ground);
  EXPECT_NEAR(o.altitude, kGround + static_cg_height(), 0.01);
}

TEST(Ground, HardDropIsACrashWithItsReason) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.altitude = kGround + 1.25 + 1.0;  // 1 m: 4.4 m/s at contact, the gear takes 3.05
  ASSERT_TRUE(sim->reset(ic).ok());
  for (int i = 0; i < 120 * 5 && !sim->outputs().crashed; ++i) sim->step();
  const Outputs& o = sim->outputs();
  ASSERT_TRUE(o.crashed);
  EXPECT_EQ(o.crash_reason, CrashReason::kHardLanding);
  ASSERT_TRUE(o.last_touchdown.has_value());
  EXPECT_NEAR(o.last_touchdown->sink_rate, std::sqrt(2 * kStandardGravity * 1.0), 0.06);  // drag: -1%
  EXPECT_NE(o.crash_detail.find("beyond the gear's 3.05 m/s"), std::string::npos) << o.crash_detail;
  // Frozen, finite, and stays so.
  const Eigen::Vector3d p = o.position_ned;
  for (int i = 0; i < 100; ++i) sim->step();
  EXPECT_EQ(sim->outputs().position_ned, p);
  EXPECT_TRUE(p.allFinite());
}

TEST(Ground, GearUpLandingStrikesThePropeller) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.altitude = kGround + 3;
  ic.controls.gear_down = false;
  ASSERT_TRUE(sim->reset(ic).ok());
  for (int i = 0; i < 120 * 5 && !sim->outputs().crashed; ++i) sim->step();
  const Outputs& o = sim->outputs();
  ASSERT_TRUE(o.crashed);
  EXPECT_EQ(o.crash_reason, CrashReason::kStructureContact);
  // The disc hangs 6.5 cm below the belly: as on the real aircraft, the propeller strikes first.
  EXPECT_NE(o.crash_detail.find("propeller tip"), std::string::npos) << o.crash_detail;
}

TEST(Ground, TakeOffRunReachesRotationSpeedAndLiftsOff) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.on_ground = true;
  ic.controls.throttle = 1;
  ic.controls.flaps = 1.0 / 3;  // 10 deg
  ASSERT_TRUE(sim->reset(ic).ok());
  // Stall speed at the field with 10 deg of flap: sqrt(2 W / (rho S CLmax)).
  const double rho = sim->outputs().air_density;
  const double stall = std::sqrt(2 * 1000 * kStandardGravity / (rho * 19.0 * (1.42 + 0.9 * 10 * M_PI / 180)));
  const double rotation = 1.15 * stall;
  double rotation_distance = -1, liftoff_distance = -1, worst_lateral = 0;
  Controls c = sim->controls();
  for (int i = 0; i < 120 * 40; ++i) {
    const Outputs& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    if (rotation_distance < 0 && o.airspeed >= rotation) {
      rotation_distance = o.position_ned.x();
      c.elevator = 0.35;  // rotate
      ASSERT_TRUE(sim->set_controls(c).ok());
    }
    if (rotation_distance > 0 && liftoff_distance < 0 && !o.on_ground) {
      liftoff_distance = o.position_ned.x();
      // Airborne, the propeller's torque rolls the aircraft left: the autopilot holds the wings
      // level on the runway heading and climbs out.
      sim->autopilot().hold_heading(0);
      sim->autopilot().hold_altitude(kGround + 300);
    }
    if (o.on_ground) worst_lateral = std::max(worst_lateral, std::abs(o.position_ned.y()));
    sim->step();
  }
  const Outputs& o = sim->outputs();
  std::printf("take-off: stall %.1f m/s, rotation at %.1f m/s after %.0f m, lift-off after %.0f m, %.0f m AGL at 40 s\n",
              stall, rotation, rotation_distance, liftoff_distance, *o.height_agl);
  // 250 hp on 1000 kg: the ground roll of a light single, a few hundred metres.
  EXPECT_GT(rotation_distance, 100);
  EXPECT_LT(rotation_distance, 600);
  EXPECT_GT(liftoff_distance, rotation_distance);
  EXPECT_LT(liftoff_distance, rotation_distance + 300);
  EXPECT_GT(*o.height_agl, 50);
  EXPECT_GT(o.vertical_speed, 1);
  EXPECT_LT(worst_lateral, 3.0);  // the propeller's torque does not push it off the runway
}

// The autopilot's take-off (autopilot.h) from rest with the brakes on: it releases them, rolls
// on the centreline with the nose wheel, rotates at the rotation speed, climbs out on the
// runway heading and hands over to the route once clear; the whole roll stays on a 45 m runway
// (within 3 m of its centreline) and the wheels leave well within a 3,200 m one.
TEST(Ground, TheAutopilotTakesOffFromRestOnTheCentrelineAndJoinsTheRoute) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.on_ground = true;
  ic.heading = 4.2;  // runway 24's direction, near enough
  ic.controls.flaps = 1.0 / 3;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  const double rho = sim->outputs().air_density;
  const double stall = std::sqrt(2 * 1000 * kStandardGravity / (rho * 19.0 * (1.42 + 0.9 * 10 * M_PI / 180)));
  const TakeoffPlan plan{0, 0, ic.heading, 1.15 * stall, 1.3 * stall, 0.35, 150};
  const Waypoint far{20000 * std::cos(ic.heading), 20000 * std::sin(ic.heading), kGround + 1000, 0};
  sim->autopilot().take_off(plan, {far});
  double liftoff = -1, worst_offset = 0;
  bool joined_route = false;
  for (int i = 0; i < 120 * 120; ++i) {
    sim->step();
    const Outputs& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    const double along = o.position_ned.x() * std::cos(ic.heading) + o.position_ned.y() * std::sin(ic.heading);
    const double offset = -o.position_ned.x() * std::sin(ic.heading) + o.position_ned.y() * std::cos(ic.heading);
    if (o.on_ground) worst_offset = std::max(worst_offset, std::abs(offset));
    if (liftoff < 0 && !o.on_ground && *o.height_agl > 2) liftoff = along;
    joined_route = joined_route || (sim->autopilot().status().route && sim->autopilot().status().takeoff == TakeoffPhase::kNone);
  }
  const Outputs& o = sim->outputs();
  std::printf("autopilot take-off: lift-off %.0f m from the start, worst offset on the ground %.2f m, %.0f m AGL at 120 s\n",
              liftoff, worst_offset, *o.height_agl);
  EXPECT_GT(liftoff, 100);
  EXPECT_LT(liftoff, 900);
  EXPECT_LT(worst_offset, 3.0);
  EXPECT_TRUE(joined_route);
  EXPECT_GT(*o.height_agl, 250);
  EXPECT_NEAR(wrap_pi(o.euler.yaw - ic.heading), 0, 0.1) << "still on the runway heading, towards the waypoint";
}

// The demo's flight (data/configs/shenyang_takeoff.json) as the flight model alone: from rest to
// the paper's 3000 m on the route, at the climb speed, the airspeed never bled towards the stall
// (the pitch axis' speed protection), then the route's 250 km/h at its altitude.
TEST(Ground, AfterTheTakeOffItClimbsTo3000mAtTheClimbSpeedWithoutStalling) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), on_field());
  InitialCondition ic;
  ic.on_ground = true;
  ic.heading = 4.0;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  const double rho = sim->outputs().air_density;
  const double stall = std::sqrt(2 * 1000 * kStandardGravity / (rho * 19.0 * 1.42));  // clean, at the field
  const Waypoint far{40000 * std::cos(0.5), 40000 * std::sin(0.5), 3000, 250 / 3.6};
  sim->autopilot().take_off({0, 0, ic.heading, 110 / 3.6, 140 / 3.6, 0.35, 150}, {far});
  double slowest = 1e9, highest_alpha = -1e9, reached = -1;
  for (int i = 0; i < 120 * 1800; ++i) {
    sim->step();
    const Outputs& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    if (*o.height_agl > 50) {
      slowest = std::min(slowest, o.airspeed);
      highest_alpha = std::max(highest_alpha, o.alpha);
    }
    if (reached < 0 && o.altitude > 2950) reached = o.time;
  }
  const Outputs& o = sim->outputs();
  std::printf("climb to 3000 m: reached at %.0f s, slowest %.1f km/h (clean stall at the field %.1f), highest alpha %.1f deg, "
              "%.0f km/h at %.0f m at 1800 s\n",
              reached, slowest * 3.6, stall * 3.6, highest_alpha * 180 / M_PI, o.airspeed * 3.6, o.altitude);
  EXPECT_GT(reached, 0) << "it reached 3000 m";
  EXPECT_GT(slowest, 1.2 * stall) << "never slower than 1.2 times the stall speed in the climb";
  EXPECT_LT(highest_alpha, 10 * M_PI / 180);
  EXPECT_NEAR(o.altitude, 3000, 30);
  EXPECT_NEAR(o.airspeed, 250 / 3.6, 2) << "cruising at the route's speed, gear up";
  EXPECT_FALSE(o.controls.gear_down);
}
