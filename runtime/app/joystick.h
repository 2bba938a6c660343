// A joystick through Linux's joystick interface (linux/joystick.h, /dev/input/jsN): axes map to
// the flight controls, buttons to brakes and gear. A missing device is not an error: open()
// returns nullopt and the keyboard flies alone. Read without blocking, once per frame.
//   axis 0  aileron (right positive)        axis 1  elevator (stick back = nose up)
//   axis 2  throttle (forward = full)       axis 3  rudder (twist right = nose right)
//   button 0  brakes while held             button 1  gear up/down
#pragma once

#include <optional>
#include <string>

#include "runtime/fdm/controls.h"

namespace fvss::app {

class Joystick {
 public:
  static std::optional<Joystick> open(const std::string& device);
  Joystick(Joystick&& other) noexcept;
  Joystick& operator=(Joystick&& other) noexcept;
  ~Joystick();

  // Applies every event waiting on the device to `controls`; returns false once the device is gone.
  bool poll(fdm::Controls& controls);
  const std::string& name() const { return name_; }

 private:
  Joystick(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  void axis(int number, int value, fdm::Controls& controls);

  int fd_ = -1;
  std::string name_;
};

// -32767..32767 to -1..1 with a 5 % dead zone around the centre.
double joystick_axis_value(int raw);

}  // namespace fvss::app
