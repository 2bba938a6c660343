// A joystick through Linux's joystick interface (linux/joystick.h, /dev/input/jsN): axes map to
// the flight controls, added to the trims (runtime/flight/pilot_controls.h), buttons to brakes,
// gear and trim. Read without blocking, once per frame. The device may also be a recorded file of
// js_event records (its end is only the end of the events) or a FIFO (the writer closing it is
// an unplugged stick).
//   axis 0  aileron (right positive)        axis 1  elevator (stick back = nose up)
//   axis 2  throttle (forward = full)       axis 3  rudder (twist right = nose right)
//   axis 4  hat left/right: aileron trim    axis 5  hat forward/back: elevator trim (back = nose up)
//   button 0  brakes while held             button 1  gear up/down
//   button 2  trim to current
#pragma once

#include <cstddef>
#include <string>

#include "formats/result.h"
#include "runtime/flight/pilot_controls.h"

namespace fvss::app {

class Joystick {
 public:
  // Fails with one line naming the device and why ("joystick /dev/input/js0: No such file or
  // directory"); the viewer then flies with the keyboard alone.
  static Result<Joystick> open(const std::string& device);
  Joystick(Joystick&& other) noexcept;
  Joystick& operator=(Joystick&& other) noexcept;
  ~Joystick();

  // Applies every event waiting on the device to `controls`, then the hat's trim for `dt`
  // seconds. Fails once the device is gone (unplugged, or the FIFO's writer closed), naming it;
  // the controls keep their last values.
  Status poll(double dt, flight::PilotControls& controls);
  const std::string& name() const { return name_; }
  const std::string& device() const { return device_; }

 private:
  Joystick(int fd, std::string device, std::string name, bool recorded)
      : fd_(fd), device_(std::move(device)), name_(std::move(name)), recorded_(recorded) {}
  void apply(const unsigned char* record, flight::PilotControls& controls);
  void axis(int number, int value, flight::PilotControls& controls);
  void apply_hat(double dt, flight::PilotControls& controls) const;

  int fd_ = -1;
  std::string device_, name_;
  bool recorded_ = false;           // a regular file: its end is not an unplugging
  unsigned char partial_[8] = {};   // the start of an event a read split (sizeof(js_event))
  std::size_t partial_bytes_ = 0;
  int hat_x_ = 0, hat_y_ = 0;       // -1, 0, 1 while the hat is held (it trims at a rate)
};

// -32767..32767 to -1..1 with a 5 % dead zone around the centre.
double joystick_axis_value(int raw);

}  // namespace fvss::app
