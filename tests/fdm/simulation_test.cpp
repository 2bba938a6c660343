// The facade's contract: bad input is an error, never a crash or a NaN; save/restore returns
// the flight exactly (bit for bit: the integration is deterministic); the pose interpolates
// between the last two steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;
using fvss::test::make_simulation;
using fvss::test::paper_condition;
using fvss::test::shipped_vehicle;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TEST(Simulation, RejectsNonFiniteAndAbsurdInput) {
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"));
  InitialCondition ic = paper_condition();
  ic.altitude = kNaN;
  EXPECT_FALSE(sim->reset(ic).ok());
  ic = paper_condition();
  ic.altitude = 1e7;
  EXPECT_FALSE(sim->reset(ic).ok());
  ic = paper_condition();
  ic.airspeed = -5;
  EXPECT_FALSE(sim->reset(ic).ok());
  ic = paper_condition();
  ic.omega_body.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(sim->reset(ic).ok());

  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  Controls c;
  c.elevator = kNaN;
  const fvss::Status s = sim->set_controls(c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("finite"), std::string::npos);
  c.elevator = 7;  // out of range: clamped
  ASSERT_TRUE(sim->set_controls(c).ok());
  EXPECT_EQ(sim->controls().elevator, 1.0);

  SimulationOptions bad;
  bad.step_rate = 0;
  EXPECT_FALSE(Simulation::create(shipped_vehicle("kitty_hawk_500.json"), bad).ok());
  Vehicle broken = shipped_vehicle("kitty_hawk_500.json");
  broken.mass.mass = kNaN;
  const auto r = Simulation::create(broken, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("mass"), std::string::npos) << r.error();
}

TEST(Simulation, AbsurdControlsNeverProduceNaN) {
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"));
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  Controls c;
  c.elevator = 1;
  c.aileron = 1;
  c.rudder = -1;
  c.throttle = 1;
  ASSERT_TRUE(sim->set_controls(c).ok());
  for (int i = 0; i < 120 * 120 && !sim->outputs().crashed; ++i) sim->step();
  const Outputs& o = sim->outputs();
  EXPECT_TRUE(o.position_ned.allFinite());
  EXPECT_TRUE(std::isfinite(o.airspeed) && std::isfinite(o.alpha) && std::isfinite(o.euler.roll));
}

TEST(Simulation, SaveRestoreRepeatsTheFlightExactly) {
  SimulationOptions o;
  o.turbulence.enabled = true;
  o.turbulence.severity = TurbulenceSeverity::kModerate;
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"), o);
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  for (int i = 0; i < 600; ++i) sim->step();
  const Snapshot snap = sim->save();
  Controls c = sim->controls();
  c.aileron = 0.2;
  ASSERT_TRUE(sim->set_controls(c).ok());
  for (int i = 0; i < 600; ++i) sim->step();
  const Outputs first = sim->outputs();
  sim->restore(snap);
  EXPECT_EQ(sim->time(), snap.time());
  ASSERT_TRUE(sim->set_controls(c).ok());
  for (int i = 0; i < 600; ++i) sim->step();
  const Outputs& second = sim->outputs();
  EXPECT_EQ(first.position_ned, second.position_ned);
  EXPECT_EQ(first.q_body_to_ned.coeffs(), second.q_body_to_ned.coeffs());
  EXPECT_EQ(first.airspeed, second.airspeed);
  EXPECT_NE(first.euler.roll, 0.0);
}

TEST(Simulation, AdvanceKeepsTheRemainderAndInterpolates) {
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"));
  ASSERT_TRUE(sim->reset(paper_condition()).ok());
  const double dt = sim->step_size();
  EXPECT_NEAR(dt, 1.0 / 120, 1e-15);
  EXPECT_EQ(sim->advance(2.5 * dt), 2);
  const Pose a = sim->pose_at(0), b = sim->pose_at(1), mid = sim->interpolated();
  EXPECT_NEAR((mid.position_ned - (a.position_ned + 0.5 * (b.position_ned - a.position_ned))).norm(), 0, 1e-9);
  EXPECT_NEAR(b.position_ned.x() - a.position_ned.x(), 250 / 3.6 * dt, 1e-6);
  EXPECT_EQ(sim->advance(0.5 * dt), 1);  // the carried half step completes one more
}

TEST(Simulation, AirDataRatesAreTheDerivativesOfTheAirData) {
  // An untrimmed start (alpha 6 deg, beta 4 deg, rolling and yawing) with the controls held, so
  // V, alpha and beta move smoothly through the short period and the Dutch roll.
  SimulationOptions options;
  options.wind_ned = {3, -4, 0};  // steady wind: the rates are of the air-relative velocity
  auto sim = make_simulation(shipped_vehicle("kitty_hawk_500.json"), options);
  InitialCondition ic;
  ic.altitude = 2000;
  ic.airspeed = 60;
  ic.alpha = 6 * std::numbers::pi / 180;
  ic.beta = 4 * std::numbers::pi / 180;
  ic.omega_body = {0.2, 0.05, -0.1};
  ic.controls.throttle = 0.7;
  ic.controls.gear_down = false;
  ASSERT_TRUE(sim->reset(ic).ok());
  const double dt = sim->step_size();
  std::vector<Outputs> history;
  for (int i = 0; i < 120 * 5; ++i) {
    history.push_back(sim->outputs());
    sim->step();
  }
  double worst_v = 0, worst_alpha = 0, worst_beta = 0, largest_beta_dot = 0;
  for (std::size_t i = 1; i + 1 < history.size(); ++i) {
    const Outputs &before = history[i - 1], &o = history[i], &after = history[i + 1];
    worst_v = std::max(worst_v, std::abs((after.airspeed - before.airspeed) / (2 * dt) - o.airspeed_rate));
    worst_alpha = std::max(worst_alpha, std::abs((after.alpha - before.alpha) / (2 * dt) - o.alpha_dot));
    worst_beta = std::max(worst_beta, std::abs((after.beta - before.beta) / (2 * dt) - o.beta_dot));
    largest_beta_dot = std::max(largest_beta_dot, std::abs(o.beta_dot));
  }
  std::printf("air-data rates vs central differences: V' %.2e m/s^2, alpha' %.2e, beta' %.2e rad/s (|beta'| up to %.3f)\n",
              worst_v, worst_alpha, worst_beta, largest_beta_dot);
  // A central difference is off by h^2 f'''/6: at 120 Hz the worst is ~2e-4 (m/s^2 or rad/s),
  // and it falls 14-16 times at 480 Hz (measured), so it is the difference's error, not the
  // model's; 2e-3 leaves a factor of 10 and still catches a missing term (the steady wind's
  // omega x v_wind alone is ~0.2 * 5 = 1 m/s^2).
  EXPECT_GT(largest_beta_dot, 0.05);  // the sideslip really moves
  EXPECT_LT(worst_v, 2e-3);
  EXPECT_LT(worst_alpha, 2e-3);
  EXPECT_LT(worst_beta, 2e-3);
}
