// The joystick through Linux's joystick interface: its events (here a recorded event file read
// as the device) move the controls; a missing device is no error.
#include <gtest/gtest.h>

#include <linux/joystick.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "runtime/app/joystick.h"
#include "tests/support/shared_data.h"

namespace fvss::app {
namespace {

std::string record(const std::vector<js_event>& events) {
  const auto path = test::scratch_dir("joystick") / "js0.events";
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(events.data()), static_cast<std::streamsize>(events.size() * sizeof(js_event)));
  return path.string();
}

js_event axis(int number, int value, bool init = false) {
  return js_event{0, static_cast<__s16>(value), static_cast<__u8>(JS_EVENT_AXIS | (init ? JS_EVENT_INIT : 0)),
                  static_cast<__u8>(number)};
}

js_event button(int number, int value) {
  return js_event{0, static_cast<__s16>(value), JS_EVENT_BUTTON, static_cast<__u8>(number)};
}

TEST(Joystick, AbsentDeviceIsNotAnError) { EXPECT_FALSE(Joystick::open("/dev/input/no-such-js").has_value()); }

TEST(Joystick, AxesAndButtonsMoveTheControls) {
  auto js = Joystick::open(record({axis(0, 32767, true), axis(1, -16384), axis(2, -32767), axis(3, 1000),
                                   button(0, 1), button(1, 1), button(1, 0)}));
  ASSERT_TRUE(js.has_value());
  fdm::Controls c;
  c.gear_down = true;
  EXPECT_TRUE(js->poll(c));
  EXPECT_DOUBLE_EQ(c.aileron, 1.0);                     // full right
  EXPECT_NEAR(c.elevator, joystick_axis_value(-16384), 1e-12);
  EXPECT_LT(c.elevator, -0.4);                          // stick forward: nose down
  EXPECT_DOUBLE_EQ(c.throttle, 1.0);                    // throttle lever fully forward
  EXPECT_DOUBLE_EQ(c.rudder, 0.0);                      // inside the dead zone
  EXPECT_DOUBLE_EQ(c.brake_left, 1.0);
  EXPECT_FALSE(c.gear_down);                            // toggled once: a press, not a release
}

TEST(Joystick, DeadZoneAndFullScale) {
  EXPECT_EQ(joystick_axis_value(0), 0.0);
  EXPECT_EQ(joystick_axis_value(1500), 0.0);  // under 5 %
  EXPECT_DOUBLE_EQ(joystick_axis_value(32767), 1.0);
  EXPECT_DOUBLE_EQ(joystick_axis_value(-32767), -1.0);
  EXPECT_NEAR(joystick_axis_value(16384), (0.5 - 0.05) / 0.95, 1e-4);
}

}  // namespace
}  // namespace fvss::app
