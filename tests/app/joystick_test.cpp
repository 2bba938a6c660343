// The joystick through Linux's joystick interface, with a fake device: a recorded file of
// js_event records, or a FIFO the test writes events into as a stick would. Events move the
// controls in the pilot's sense; an event split across reads still counts once; a missing
// device is one clear line naming it; the FIFO's writer closing is an unplugged stick, said once.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "runtime/app/joystick.h"
#include "runtime/flight/pilot_controls.h"
#include "tests/support/shared_data.h"

namespace fvss::app {
namespace {

std::string record(const std::vector<js_event>& events) {
  const auto path = test::scratch_dir("joystick") / "js0.events";
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(events.data()), static_cast<std::streamsize>(events.size() * sizeof(js_event)));
  return path.string();
}

// Polls as the viewer does, and gives what the flight model is then commanded.
Status poll(Joystick& js, flight::PilotControls& p, fdm::Controls& c, double dt = 0) {
  Status status = js.poll(dt, p);
  c = p.commanded();
  return status;
}

js_event axis(int number, int value, bool init = false) {
  return js_event{0, static_cast<__s16>(value), static_cast<__u8>(JS_EVENT_AXIS | (init ? JS_EVENT_INIT : 0)),
                  static_cast<__u8>(number)};
}

js_event button(int number, int value, bool init = false) {
  return js_event{0, static_cast<__s16>(value), static_cast<__u8>(JS_EVENT_BUTTON | (init ? JS_EVENT_INIT : 0)),
                  static_cast<__u8>(number)};
}

// A FIFO standing in for /dev/input/jsN: the joystick opens it, then the test's writer does.
class FakeStick {
 public:
  // Each test its own (ctest runs them in parallel).
  FakeStick()
      : path_((test::scratch_dir(std::string("joystick_") +
                                 ::testing::UnitTest::GetInstance()->current_test_info()->name()) / "js0").string()) {
    ::unlink(path_.c_str());
    EXPECT_EQ(::mkfifo(path_.c_str(), 0600), 0);
  }
  ~FakeStick() {
    unplug();
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // After the joystick has opened the FIFO (a writer cannot open one without a reader).
  void plug() { fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK); ASSERT_GE(fd_, 0); }
  void send(const std::vector<js_event>& events) { write_bytes(events.data(), events.size() * sizeof(js_event)); }
  void write_bytes(const void* data, std::size_t bytes) {
    ASSERT_EQ(::write(fd_, data, bytes), static_cast<ssize_t>(bytes));
  }
  void unplug() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

TEST(Joystick, AMissingDeviceIsOneLineNamingIt) {
  const auto js = Joystick::open("/dev/input/no-such-js");
  ASSERT_FALSE(js.ok());
  EXPECT_EQ(js.error(), "joystick /dev/input/no-such-js: No such file or directory");
}

TEST(Joystick, AxesAndButtonsMoveTheControls) {
  auto js = Joystick::open(record({axis(0, 32767, true), axis(1, -16384), axis(2, -32767), axis(3, 1000),
                                   button(0, 1), button(1, 1), button(1, 0)}));
  ASSERT_TRUE(js.ok()) << js.error();
  flight::PilotControls p;
  p.hands_off.gear_down = true;
  fdm::Controls c;
  EXPECT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.aileron, 1.0);                     // full right
  EXPECT_NEAR(c.elevator, joystick_axis_value(-16384), 1e-12);
  EXPECT_LT(c.elevator, -0.4);                          // stick forward: nose down
  EXPECT_DOUBLE_EQ(c.throttle, 1.0);                    // throttle lever fully forward
  EXPECT_DOUBLE_EQ(c.rudder, 0.0);                      // inside the dead zone
  EXPECT_DOUBLE_EQ(c.brake_left, 1.0);
  EXPECT_FALSE(c.gear_down);                            // toggled once: a press, not a release
  // The end of a recorded file is the end of its events, not an unplugging.
  EXPECT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.aileron, 1.0);
}

TEST(Joystick, AStickFollowsItsEventsFrameByFrame) {
  FakeStick stick;
  auto js = Joystick::open(stick.path());
  ASSERT_TRUE(js.ok()) << js.error();
  stick.plug();
  flight::PilotControls p;
  p.hands_off.gear_down = true;
  fdm::Controls c;
  // The driver's initial state on opening: centred, throttle back, the gear button released.
  stick.send({axis(0, 0, true), axis(1, 0, true), axis(2, 32767, true), axis(3, 0, true), button(1, 0, true)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.throttle, 0.0);  // lever pulled back
  EXPECT_TRUE(c.gear_down);           // an initial button state is not a press
  EXPECT_TRUE(poll(*js, p, c).ok());      // nothing waiting is fine

  stick.send({axis(1, 32767), axis(0, -32767), axis(3, 32767), axis(2, 0)});  // back, left, right pedal, half
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.elevator, 1.0);   // stick back: nose up
  EXPECT_DOUBLE_EQ(c.aileron, -1.0);   // roll left
  EXPECT_DOUBLE_EQ(c.rudder, 1.0);     // nose right
  EXPECT_DOUBLE_EQ(c.steering, 1.0);   // the nose wheel with the pedals
  EXPECT_DOUBLE_EQ(c.throttle, 0.5);

  // Brakes while button 0 is held; each press of button 1 moves the gear once.
  stick.send({button(0, 1), button(1, 1)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.brake_left, 1.0);
  EXPECT_DOUBLE_EQ(c.brake_right, 1.0);
  EXPECT_FALSE(c.gear_down);
  stick.send({button(0, 0), button(1, 0), button(1, 1)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.brake_left, 0.0);
  EXPECT_TRUE(c.gear_down);

  // An event split across two reads is applied once, whole.
  const js_event split = axis(0, 32767);
  const auto* bytes = reinterpret_cast<const unsigned char*>(&split);
  stick.write_bytes(bytes, 3);
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.aileron, -1.0);  // not yet
  stick.write_bytes(bytes + 3, sizeof split - 3);
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.aileron, 1.0);
}

TEST(Joystick, AnUnpluggedStickIsSaidOnceAndTheControlsKeepTheirValues) {
  FakeStick stick;
  auto js = Joystick::open(stick.path());
  ASSERT_TRUE(js.ok()) << js.error();
  stick.plug();
  flight::PilotControls p;
  fdm::Controls c;
  stick.send({axis(1, 16384)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  const double elevator = c.elevator;
  EXPECT_GT(elevator, 0.4);
  stick.unplug();
  const Status gone = poll(*js, p, c);
  ASSERT_FALSE(gone.ok());
  EXPECT_NE(gone.error().find("joystick " + stick.path() + " is gone"), std::string::npos) << gone.error();
  EXPECT_DOUBLE_EQ(c.elevator, elevator);
}

// The stick adds to the trim; the hat trims while held; button 2 trims to the current stick.
TEST(Joystick, TheStickAddsToTheTrimAndTheHatAndButtonTwoTrim) {
  FakeStick stick;
  auto js = Joystick::open(stick.path());
  ASSERT_TRUE(js.ok()) << js.error();
  stick.plug();
  flight::PilotControls p;
  p.hands_off.elevator = 0.1;
  p.hands_off.aileron = -0.04;
  fdm::Controls c;
  stick.send({axis(1, 16384)});  // half stick back
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_NEAR(c.elevator, 0.1 + joystick_axis_value(16384), 1e-12);
  EXPECT_DOUBLE_EQ(c.aileron, -0.04) << "a centred stick leaves the aileron on its trim";
  stick.send({axis(1, 0)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_DOUBLE_EQ(c.elevator, 0.1) << "centred: back on the trim, not on zero";

  // Hat back (towards the pilot) for 2 s of frames: nose-up trim at a tenth of the travel a second.
  stick.send({axis(5, 32767)});
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(poll(*js, p, c, 0.1).ok());
  stick.send({axis(5, 0), axis(4, -32767)});
  ASSERT_TRUE(poll(*js, p, c, 0.1).ok());  // released; the hat now left: aileron trim left
  EXPECT_NEAR(c.elevator, 0.1 + 2 * flight::kTrimRatePerSecond, 1e-9);
  EXPECT_NEAR(c.aileron, -0.04 - 0.1 * flight::kTrimRatePerSecond, 1e-9);
  stick.send({axis(4, 0)});
  ASSERT_TRUE(poll(*js, p, c, 0.1).ok());

  // Stick held a quarter back, button 2: that becomes the trim; the stick centred stays there.
  stick.send({axis(1, 8192), button(2, 1), button(2, 0)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  const double held = c.elevator;
  stick.send({axis(1, 0)});
  ASSERT_TRUE(poll(*js, p, c).ok());
  EXPECT_NEAR(c.elevator, held, 1e-12);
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
