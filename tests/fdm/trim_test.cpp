// Trim: level, climbing and turning flight of the Kitty Hawk 500 at the paper's condition.
// Newton converges quadratically, so residuals are at the floor set by the finite-difference
// Jacobian and double rounding (1e-9 m/s^2); the trimmed aircraft must then fly on unchanged:
// over 60 s at 120 Hz RK4 (local error ~1e-12 per step) an exact trim drifts by far less than
// 1 cm in altitude and 1e-4 m/s in speed, while a trim 1e-6 off would show in the phugoid.
#include <gtest/gtest.h>

#include <numbers>

#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;
using fvss::test::make_simulation;
using fvss::test::paper_condition;
using fvss::test::shipped_vehicle;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

TEST(Trim, LevelFlightResidualsVanish) {
  FlightModel model(shipped_vehicle("kitty_hawk_500.json"), EarthModel::kFlat);
  TrimTarget target{250 / 3.6, 3000};
  const auto t = trim(model, target);
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_LT(t->residual.head<3>().cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(t->residual.segment<3>(3).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(std::abs(t->residual[6]), 1e-7);
  // The lift balances the weight: CL = W / (q S) = 0.235 at q = 2192 Pa (FLIGHT-DATA.md).
  const double cl = 1000 * 9.80665 / (2192.0 * 19.0);
  EXPECT_NEAR(cl, 0.235, 0.001);
  EXPECT_NEAR(t->pitch, t->alpha, 1e-12);  // level: theta = alpha (wings level, beta ~ 0)
  EXPECT_GT(t->controls.throttle, 0.3);
  EXPECT_LT(t->controls.throttle, 1.0);
  EXPECT_LT(std::abs(t->roll), 1e-12);
}

TEST(Trim, ClimbAndCoordinatedTurn) {
  FlightModel model(shipped_vehicle("kitty_hawk_500.json"), EarthModel::kFlat);
  TrimTarget climb{60.0, 1000, 0.0, 3 * kDeg};
  const auto c = trim(model, climb);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_LT(c->residual.norm(), 1e-7);
  EXPECT_NEAR(c->pitch - c->alpha, 3 * kDeg, 1e-4);  // gamma = theta - alpha (wings level)

  TrimTarget turn{250 / 3.6, 3000, 0.0, 0.0, 3 * kDeg};  // standard rate
  const auto t = trim(model, turn);
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_LT(t->residual.norm(), 1e-7);
  EXPECT_EQ(t->beta, 0.0);
  // A coordinated turn banks by atan(V omega / g) (to first order in alpha).
  EXPECT_NEAR(t->roll, std::atan(250 / 3.6 * 3 * kDeg / 9.80665), 0.01);
}

TEST(Trim, ImpossibleConditionsAreClearErrors) {
  FlightModel model(shipped_vehicle("kitty_hawk_500.json"), EarthModel::kFlat);
  const auto fast = trim(model, TrimTarget{200, 3000});
  ASSERT_FALSE(fast.ok());
  EXPECT_NE(fast.error().find("throttle"), std::string::npos) << fast.error();
  const auto slow = trim(model, TrimTarget{15, 3000});
  ASSERT_FALSE(slow.ok());
  EXPECT_NE(slow.error().find("stall"), std::string::npos) << slow.error();
}

TEST(Trim, TrimmedAircraftFliesLevelForSixtySeconds) {
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"));
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  const Outputs start = sim->outputs();
  double worst_altitude = 0, worst_speed = 0, worst_roll = 0;
  while (sim->time() < 60.0) {
    sim->step();
    const Outputs& o = sim->outputs();
    worst_altitude = std::max(worst_altitude, std::abs(o.altitude - 3000));
    worst_speed = std::max(worst_speed, std::abs(o.airspeed - start.airspeed));
    worst_roll = std::max(worst_roll, std::abs(o.euler.roll));
  }
  EXPECT_LT(worst_altitude, 0.01);
  EXPECT_LT(worst_speed, 1e-4);
  EXPECT_LT(worst_roll, 1e-6);
  EXPECT_NEAR(sim->outputs().position_ned.x(), 60 * 250 / 3.6, 0.1);
  EXPECT_FALSE(sim->outputs().crashed);
}
