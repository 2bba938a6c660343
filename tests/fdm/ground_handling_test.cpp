// The Kitty Hawk 500 taxiing: the brakes stop it at the deceleration their friction allows
// (less the load the braking moves onto the unbraked nose wheel) and then hold it against the
// idling engine; one brake alone and the nose-wheel steering turn it the way a pilot expects,
// the steering on the circle the wheel geometry gives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

namespace {

constexpr double kGround = 40.0;  // m MSL, a flat field
// The shipped gear (data/aircraft/kitty_hawk_500.json): nose 1.9 m ahead of the centre of
// mass, mains 0.45 m behind, contact points 1.25 m below it (less ~8 cm of static compression).
constexpr double kWheelbase = 2.35, kMainsBehind = 0.45, kCgHeight = 1.17;

std::unique_ptr<Simulation> on_field() {
  SimulationOptions o;
  o.terrain = [](double, double) -> std::optional<double> { return kGround; };
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), o);
  InitialCondition ic;
  ic.on_ground = true;
  EXPECT_TRUE(sim->reset(ic).ok());
  return sim;
}

// Rolls with `throttle` until the ground speed reaches `speed`, then sets `after`.
void roll_to(Simulation& sim, double throttle, double speed, const Controls& after) {
  Controls c = sim.controls();
  c.throttle = throttle;
  ASSERT_TRUE(sim.set_controls(c).ok());
  for (int i = 0; i < 120 * 60 && sim.outputs().ground_speed < speed; ++i) sim.step();
  ASSERT_GE(sim.outputs().ground_speed, speed);
  ASSERT_TRUE(sim.set_controls(after).ok());
}

}  // namespace

TEST(GroundHandling, BrakesStopItAtTheDecelerationTheirFrictionAllows) {
  auto sim = on_field();
  Controls braking;
  braking.brake_left = braking.brake_right = 1;
  roll_to(*sim, 0.6, 15.0, braking);
  const Snapshot at_15 = sim->save();
  const Eigen::Vector3d start = sim->outputs().position_ned;
  double t0 = sim->time();
  while (sim->outputs().ground_speed > 0.05 && sim->time() < t0 + 30) sim->step();
  const double stop_time = sim->time() - t0;
  const double stop_distance = (sim->outputs().position_ned - start).norm();
  const double mean_deceleration_g = 15.0 / stop_time / kStandardGravity;
  // Braked with the engine idling it stands: the stopped tyres hold it (gear.h's brake hold)
  // instead of creeping through the viscous band. The idle thrust (~200 N) pushes the patches
  // by T / k = 200 N / (2 x 0.6 x 4 kN / 5 cm) = 2 mm once the engine has spun down (10 s).
  for (int i = 0; i < 120 * 10; ++i) sim->step();
  Eigen::Vector3d stopped = sim->outputs().position_ned;
  for (int i = 0; i < 120 * 10; ++i) sim->step();
  const double idle_creep = (sim->outputs().position_ned - stopped).norm() / 10;
  // Engine off, brakes on: once the propeller has stopped it stays where it is.
  Controls off = braking;
  off.ignition = false;
  ASSERT_TRUE(sim->set_controls(off).ok());
  for (int i = 0; i < 120 * 60 && sim->outputs().engine_rpm > 1; ++i) sim->step();
  ASSERT_LE(sim->outputs().engine_rpm, 1.0);
  // The idle thrust gone, the tyres give back their 2 mm (the hold's time constant is 0.26 s).
  for (int i = 0; i < 120 * 5; ++i) sim->step();
  stopped = sim->outputs().position_ned;
  for (int i = 0; i < 120 * 5; ++i) sim->step();
  const double creep = (sim->outputs().position_ned - stopped).norm();

  // The same roll without brakes: rolling friction and drag only.
  sim->restore(at_15);
  ASSERT_TRUE(sim->set_controls(Controls{}).ok());
  for (int i = 0; i < std::lround(stop_time * 120); ++i) sim->step();
  const double coasting_speed = sim->outputs().ground_speed;
  std::printf("braking from 15 m/s: stopped in %.2f s over %.1f m (%.3f g); unbraked still at %.1f m/s; braked at idle creeps %.1e m/s, engine off %.1e m in 5 s\n",
              stop_time, stop_distance, mean_deceleration_g, coasting_speed, idle_creep, creep);

  // At deceleration a the nose wheel takes m a h / L more of the weight from the mains:
  // a/g = mu_b (W_main/W - (a/g) h/L) + mu_roll, W_main/W = 1.9/2.35, mu_b = 0.6, mu_roll = 0.02,
  // so a/g = 0.38. The idle propeller's thrust, the wing's lift at 15 m/s (unloading the
  // wheels by ~8%) and the spring-damper pitch transient take a few hundredths off: 0.30..0.40 g.
  EXPECT_GT(mean_deceleration_g, 0.30);
  EXPECT_LT(mean_deceleration_g, 0.40);
  EXPECT_NEAR(stop_distance, 15.0 * stop_time / 2, 0.15 * stop_distance);  // nearly uniform deceleration
  EXPECT_LT(creep, 1e-4);
  // Without the hold it crept at T v_slip / (mu N) = 8 mm/s; held, the patches settle (the
  // hold's slow mode has a time constant c/k = 0.26 s): under 0.1 mm in 10 s.
  EXPECT_LT(idle_creep, 1e-5);
  EXPECT_GT(coasting_speed, 10.0);  // 2% rolling friction barely slows it
  EXPECT_FALSE(sim->outputs().crashed);
}

TEST(GroundHandling, OneBrakeTurnsItThatWay) {
  auto turn_with = [](double brake_left, double brake_right) {
    auto sim = on_field();
    Controls c;
    c.throttle = 0.2;
    c.brake_left = brake_left;
    c.brake_right = brake_right;
    roll_to(*sim, 0.6, 8.0, c);
    const double heading0 = sim->outputs().euler.yaw;
    for (int i = 0; i < 120 * 3; ++i) sim->step();
    EXPECT_FALSE(sim->outputs().crashed);
    return wrap_pi(sim->outputs().euler.yaw - heading0);
  };
  const double straight = turn_with(0, 0), left = turn_with(1, 0), right = turn_with(0, 1);
  std::printf("heading change in 3 s: no brake %.2f deg, left brake %.1f deg, right brake %.1f deg\n",
              straight * 180 / M_PI, left * 180 / M_PI, right * 180 / M_PI);
  // The nose wheel is held straight (not castering), so its side friction fights the yaw the
  // brake's moment arm (1.5 m) makes: a few degrees a second, not a pivot. 3 deg in 3 s is a
  // clear turn; the unbraked roll stays within 1 deg (the propeller's slipstream and torque).
  EXPECT_LT(std::abs(straight), 1 * M_PI / 180);
  EXPECT_LT(left, -3 * M_PI / 180);
  EXPECT_GT(right, 3 * M_PI / 180);
}

TEST(GroundHandling, NoseWheelSteersOnTheCircleOfTheGearGeometry) {
  for (const double side : {-1.0, 1.0}) {
    auto sim = on_field();
    Controls c;
    c.throttle = 0.12;
    c.steering = side;  // full: 30 deg
    roll_to(*sim, 0.4, 4.0, c);
    for (int i = 0; i < 120 * 4; ++i) sim->step();  // into the steady turn
    double radius_sum = 0;
    int n = 0;
    for (int i = 0; i < 120 * 4; ++i, ++n) {
      sim->step();
      const Outputs& o = sim->outputs();
      radius_sum += o.ground_speed / (side * o.omega_body.z());
    }
    const double radius = radius_sum / n;
    // The turn's centre is on the main axle's line, L / tan(30 deg) beside the axle's middle;
    // the centre of mass is 0.45 m ahead of the axle.
    const double expected = std::hypot(kWheelbase / std::tan(30 * M_PI / 180), kMainsBehind);
    std::printf("steering %+.0f: speed %.1f m/s, radius %.2f m (geometry %.2f m)\n", side, sim->outputs().ground_speed,
                radius, expected);
    // At ~4 m/s the lateral acceleration is ~0.4 g, well under the side friction's 0.8: the
    // tyres slip sideways only by the viscous band (0.2 m/s at full side force), a few degrees
    // of slip angle on each wheel, so the circle is within 15% of the geometry's.
    EXPECT_NEAR(radius / expected, 1.0, 0.15);
    EXPECT_FALSE(sim->outputs().crashed);
  }
}
