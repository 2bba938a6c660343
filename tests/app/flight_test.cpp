// The flight loop's contract: fixed steps decoupled from the frame rate (the same flight
// whatever the frames), interpolation between the last two steps, a bounded catch-up after a
// stall, pause, crash and reset, and the autopilot switch.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/fdm_io/vehicle_file.h"
#include "runtime/flight/flight.h"

namespace fvss::flight {
namespace {

fdm::Vehicle kitty_hawk() {
  auto v = fdm_io::load_vehicle_file(std::string(FVSS_SOURCE_DIR) + "/data/aircraft/kitty_hawk_500.json");
  EXPECT_TRUE(v) << v.error();
  return *v;
}

FlightSetup level_at_3000m() {
  FlightSetup s;
  s.initial.altitude = 3000;
  s.initial.airspeed = 250 / 3.6;
  s.initial.heading = 1.0;
  s.initial.trim = fdm::TrimMode::kLevel;
  s.initial.controls.gear_down = false;  // the cruise configuration, as the configs start
  return s;
}

fdm::TerrainHeight flat(double height) {
  return [height](double, double) -> std::optional<double> { return height; };
}

std::unique_ptr<Flight> make(FlightSetup setup, double ground = 100) {
  auto f = Flight::create(kitty_hawk(), std::move(setup), flat(ground));
  EXPECT_TRUE(f) << f.error();
  return std::move(*f);
}

TEST(Flight, StepsAreFixedWhateverTheFrames) {
  auto a = make(level_at_3000m()), b = make(level_at_3000m());
  while (a->time() < 2.0) a->advance(1.0 / 60);
  while (b->time() < 2.0) b->advance(0.0123);  // an irregular frame rate
  ASSERT_DOUBLE_EQ(a->time(), b->time());
  // Same steps, same controls: the same state, to the bit.
  EXPECT_EQ(a->outputs().position_ned, b->outputs().position_ned);
  EXPECT_EQ(a->outputs().v_body, b->outputs().v_body);
}

TEST(Flight, PoseIsInterpolatedAtTheCarriedRemainder) {
  auto f = make(level_at_3000m());
  const double dt = f->step_size();
  f->advance(dt * 10.5);  // ten steps and half a step carried
  EXPECT_NEAR(f->time(), 10 * dt, 1e-12);
  const fdm::Pose half = f->simulation().pose_at(0.5);
  EXPECT_LT((f->pose().position_ned - half.position_ned).norm(), 1e-9);
  const Eigen::Vector3d step10 = f->outputs().position_ned;
  // Half a step further: one more step, nothing carried. What is drawn lags the model by the
  // carried fraction of a step, so with nothing carried it is the previous step's state.
  f->advance(dt * 0.5);
  EXPECT_NEAR(f->time(), 11 * dt, 1e-12);
  EXPECT_LT((f->pose().position_ned - step10).norm(), 1e-9);
  EXPECT_GT((f->outputs().position_ned - step10).norm(), 0.5);  // 69 m/s for 1/120 s
}

TEST(Flight, AStallOfTheProcessIsNotCaughtUp) {
  auto f = make(level_at_3000m());
  f->advance(10.0);  // a 10 s hiccup
  EXPECT_NEAR(f->time(), Flight::kMaxFrame_s, f->step_size());
}

TEST(Flight, PauseHoldsTheAircraft) {
  auto f = make(level_at_3000m());
  f->set_paused(true);
  f->advance(0.1);
  EXPECT_EQ(f->time(), 0);
  f->set_paused(false);
  f->advance(0.1);
  EXPECT_GT(f->time(), 0);
}

TEST(Flight, EveryStepIsReported) {
  auto f = make(level_at_3000m());
  int steps = 0;
  f->on_step([&](const fdm::Outputs&) { ++steps; });
  for (int i = 0; i < 30; ++i) f->advance(1.0 / 30);
  EXPECT_EQ(steps, static_cast<int>(std::lround(f->time() / f->step_size())));
}

TEST(Flight, ADiveIntoTheGroundCrashesAndResetStartsAgain) {
  FlightSetup s;
  s.initial.altitude = 400;
  s.initial.airspeed = 60;
  s.initial.pitch = -0.6;
  s.initial.trim = fdm::TrimMode::kNone;
  s.initial.controls.throttle = 0.8;
  auto f = make(s, 100);
  for (int i = 0; i < 60 * 30 && !f->crashed(); ++i) f->advance(1.0 / 60);
  ASSERT_TRUE(f->crashed());
  EXPECT_GT(f->time(), 3.0) << f->outputs().crash_detail;  // 300 m at some 30 m/s of sink
  EXPECT_FALSE(f->outputs().crash_detail.empty());
  const Eigen::Vector3d wreck = f->outputs().position_ned;
  EXPECT_GE(-wreck.z(), 100 - 3.0);  // at the ground, not through it (the structure's size)
  f->advance(1.0);
  EXPECT_EQ(f->outputs().position_ned, wreck);  // nothing moves after a crash
  ASSERT_TRUE(f->reset());
  EXPECT_FALSE(f->crashed());
  EXPECT_EQ(f->time(), 0);
  EXPECT_NEAR(f->outputs().altitude, 400, 1e-6);
}

TEST(Flight, AutopilotHoldsWhatIsFlownWhenSwitchedOn) {
  auto f = make(level_at_3000m());
  EXPECT_EQ(f->autopilot_summary(), "off");
  f->set_autopilot(true);
  EXPECT_TRUE(f->autopilot_engaged());
  EXPECT_NE(f->autopilot_summary().find("ALT 3000"), std::string::npos) << f->autopilot_summary();
  EXPECT_NE(f->autopilot_summary().find("SPD 250"), std::string::npos) << f->autopilot_summary();
  // A disturbed stick is overridden on the held axes: the altitude stays within 30 m.
  fdm::Controls c = f->pilot_controls();
  c.elevator += 0.2;
  f->set_pilot_controls(c);
  for (int i = 0; i < 20 * 30; ++i) f->advance(1.0 / 30);
  EXPECT_NEAR(f->outputs().altitude, 3000, 30);
  f->set_autopilot(false);
  EXPECT_EQ(f->autopilot_summary(), "off");
}

TEST(Flight, NonFiniteControlsAreIgnored) {
  auto f = make(level_at_3000m());
  fdm::Controls c = f->pilot_controls();
  const double before = c.elevator;
  c.elevator = std::nan("");
  f->set_pilot_controls(c);
  EXPECT_EQ(f->pilot_controls().elevator, before);
}

}  // namespace
}  // namespace fvss::flight
