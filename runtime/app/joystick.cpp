#include "runtime/app/joystick.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <utility>

namespace fvss::app {

double joystick_axis_value(int raw) {
  constexpr double kDeadZone = 0.05;
  const double v = std::clamp(raw / 32767.0, -1.0, 1.0);
  if (std::abs(v) < kDeadZone) return 0;
  return std::copysign((std::abs(v) - kDeadZone) / (1 - kDeadZone), v);
}

std::optional<Joystick> Joystick::open(const std::string& device) {
  const int fd = ::open(device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  char name[128] = "joystick";
  if (ioctl(fd, JSIOCGNAME(sizeof name), name) < 0) std::snprintf(name, sizeof name, "%s", device.c_str());
  return Joystick(fd, name);
}

Joystick::Joystick(Joystick&& other) noexcept : fd_(other.fd_), name_(std::move(other.name_)) { other.fd_ = -1; }

Joystick& Joystick::operator=(Joystick&& other) noexcept {
  std::swap(fd_, other.fd_);
  std::swap(name_, other.name_);
  return *this;
}

Joystick::~Joystick() {
  if (fd_ >= 0) ::close(fd_);
}

void Joystick::axis(int number, int value, fdm::Controls& c) {
  const double v = joystick_axis_value(value);
  switch (number) {
    case 0: c.aileron = v; break;
    case 1: c.elevator = v; break;  // the Y axis is positive towards the pilot: stick back
    case 2: c.throttle = (1 - std::clamp(value / 32767.0, -1.0, 1.0)) / 2; break;
    case 3: c.rudder = v; c.steering = v; break;
    default: break;
  }
}

bool Joystick::poll(fdm::Controls& c) {
  js_event e;
  for (;;) {
    const ssize_t n = ::read(fd_, &e, sizeof e);
    if (n == sizeof e) {
      // Initial-state events (JS_EVENT_INIT) carry the current positions: apply them too.
      const int type = e.type & ~JS_EVENT_INIT;
      if (type == JS_EVENT_AXIS) axis(e.number, e.value, c);
      if (type == JS_EVENT_BUTTON && e.number == 0) c.brake_left = c.brake_right = e.value ? 1.0 : 0.0;
      if (type == JS_EVENT_BUTTON && e.number == 1 && e.value && !(e.type & JS_EVENT_INIT)) c.gear_down = !c.gear_down;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return true;  // nothing more waiting
    return n == 0;  // 0: the end of a recorded event file; otherwise unplugged or broken
  }
}

}  // namespace fvss::app
