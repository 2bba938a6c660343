// The pilot's controls as trim plus stick (runtime/flight/pilot_controls.h): what the flight
// model is commanded with the hands off, with the stick, at the ends of travel, and after
// "trim to current".
#include <gtest/gtest.h>

#include "runtime/flight/pilot_controls.h"

namespace fvss::flight {
namespace {

fdm::Controls level_trim() {
  fdm::Controls c;
  c.elevator = 0.12;
  c.aileron = -0.03;
  c.rudder = 0.02;
  c.throttle = 0.87;
  c.gear_down = false;
  return c;
}

TEST(PilotControls, HandsOffCommandsTheTrim) {
  const PilotControls p = PilotControls::trimmed_at(level_trim());
  const fdm::Controls c = p.commanded();
  EXPECT_EQ(c.elevator, 0.12);
  EXPECT_EQ(c.aileron, -0.03);
  EXPECT_EQ(c.rudder, 0.02);
  EXPECT_EQ(c.steering, 0.02) << "the nose wheel follows the rudder";
  EXPECT_EQ(c.throttle, 0.87);
  EXPECT_FALSE(c.gear_down);
}

TEST(PilotControls, TheStickMovesTheSurfacesFromTheTrimWithinTheirTravel) {
  PilotControls p = PilotControls::trimmed_at(level_trim());
  p.stick = {0.5, 0.25, -0.5};
  fdm::Controls c = p.commanded();
  EXPECT_DOUBLE_EQ(c.elevator, 0.62);
  EXPECT_DOUBLE_EQ(c.aileron, 0.22);
  EXPECT_DOUBLE_EQ(c.rudder, -0.48);
  p.stick = {1.0, -1.0, 1.0};  // full deflection past a trim stops at the end of travel
  c = p.commanded();
  EXPECT_EQ(c.elevator, 1.0);
  EXPECT_EQ(c.aileron, -1.0);
  EXPECT_EQ(c.rudder, 1.0);
}

TEST(PilotControls, TrimToCurrentKeepsTheSurfacesAndCentresTheStick) {
  PilotControls p = PilotControls::trimmed_at(level_trim());
  p.stick = {0.2, -0.1, 0.05};
  const fdm::Controls before = p.commanded();
  p.trim_to_current();
  EXPECT_EQ(p.stick.elevator, 0.0);
  EXPECT_EQ(p.stick.aileron, 0.0);
  EXPECT_EQ(p.stick.rudder, 0.0);
  const fdm::Controls after = p.commanded();
  EXPECT_EQ(after.elevator, before.elevator);
  EXPECT_EQ(after.aileron, before.aileron);
  EXPECT_EQ(after.rudder, before.rudder);
}

TEST(PilotControls, TrimsStayWithinTheTravel) {
  PilotControls p = PilotControls::trimmed_at(level_trim());
  p.trim_elevator(2.0);
  p.trim_aileron(-3.0);
  p.trim_rudder(0.5);
  EXPECT_EQ(p.hands_off.elevator, 1.0);
  EXPECT_EQ(p.hands_off.aileron, -1.0);
  EXPECT_DOUBLE_EQ(p.hands_off.rudder, 0.52);
}

}  // namespace
}  // namespace fvss::flight
