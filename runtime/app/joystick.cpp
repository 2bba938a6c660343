#include "runtime/app/joystick.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

namespace fvss::app {

static_assert(sizeof(js_event) == 8, "Joystick::partial_ holds one js_event");

double joystick_axis_value(int raw) {
  constexpr double kDeadZone = 0.05;
  const double v = std::clamp(raw / 32767.0, -1.0, 1.0);
  if (std::abs(v) < kDeadZone) return 0;
  return std::copysign((std::abs(v) - kDeadZone) / (1 - kDeadZone), v);
}

Result<Joystick> Joystick::open(const std::string& device) {
  const int fd = ::open(device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Error{"joystick " + device + ": " + std::strerror(errno)};
  struct stat st {};
  const bool recorded = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  char name[128] = "joystick";
  if (ioctl(fd, JSIOCGNAME(sizeof name), name) < 0) std::snprintf(name, sizeof name, "%s", device.c_str());
  return Joystick(fd, device, name, recorded);
}

Joystick::Joystick(Joystick&& other) noexcept
    : fd_(other.fd_), device_(std::move(other.device_)), name_(std::move(other.name_)), recorded_(other.recorded_),
      partial_bytes_(other.partial_bytes_) {
  std::memcpy(partial_, other.partial_, sizeof partial_);
  other.fd_ = -1;
}

Joystick& Joystick::operator=(Joystick&& other) noexcept {
  std::swap(fd_, other.fd_);
  std::swap(device_, other.device_);
  std::swap(name_, other.name_);
  std::swap(recorded_, other.recorded_);
  std::swap(partial_, other.partial_);
  std::swap(partial_bytes_, other.partial_bytes_);
  return *this;
}

Joystick::~Joystick() {
  if (fd_ >= 0) ::close(fd_);
}

void Joystick::axis(int number, int value, flight::PilotControls& p) {
  const double v = joystick_axis_value(value);
  const int hat = value > 16384 ? 1 : value < -16384 ? -1 : 0;
  switch (number) {
    case 0: p.stick.aileron = v; break;
    case 1: p.stick.elevator = v; break;  // the Y axis is positive towards the pilot: stick back
    case 2: p.hands_off.throttle = (1 - std::clamp(value / 32767.0, -1.0, 1.0)) / 2; break;
    case 3: p.stick.rudder = v; break;
    case 4: hat_x_ = hat; break;
    case 5: hat_y_ = hat; break;  // towards the pilot: nose up, as the stick
    default: break;
  }
}

void Joystick::apply(const unsigned char* record, flight::PilotControls& p) {
  js_event e;
  std::memcpy(&e, record, sizeof e);
  // Initial-state events (JS_EVENT_INIT) carry the current positions: apply them too.
  const int type = e.type & ~JS_EVENT_INIT;
  const bool pressed = type == JS_EVENT_BUTTON && e.value && !(e.type & JS_EVENT_INIT);
  fdm::Controls& c = p.hands_off;
  if (type == JS_EVENT_AXIS) axis(e.number, e.value, p);
  if (type == JS_EVENT_BUTTON && e.number == 0) c.brake_left = c.brake_right = e.value ? 1.0 : 0.0;
  if (pressed && e.number == 1) c.gear_down = !c.gear_down;
  if (pressed && e.number == 2) p.trim_to_current();
}

// The hat trims while held, as the trim keys do.
void Joystick::apply_hat(double dt, flight::PilotControls& p) const {
  p.trim_aileron(hat_x_ * flight::kTrimRatePerSecond * dt);
  p.trim_elevator(hat_y_ * flight::kTrimRatePerSecond * dt);
}

Status Joystick::poll(double dt, flight::PilotControls& c) {
  if (fd_ < 0) return Error{"joystick " + device_ + " is closed"};
  unsigned char buffer[64 * sizeof(js_event)];
  for (;;) {
    std::memcpy(buffer, partial_, partial_bytes_);
    const ssize_t n = ::read(fd_, buffer + partial_bytes_, sizeof buffer - partial_bytes_);
    if (n > 0) {
      const std::size_t bytes = partial_bytes_ + static_cast<std::size_t>(n);
      std::size_t at = 0;
      for (; at + sizeof(js_event) <= bytes; at += sizeof(js_event)) apply(buffer + at, c);
      partial_bytes_ = bytes - at;
      std::memcpy(partial_, buffer + at, partial_bytes_);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if ((n < 0 && errno == EAGAIN) || (n == 0 && recorded_)) {  // nothing more waiting, or a file's end
      apply_hat(dt, c);
      return Ok{};
    }
    const std::string why = n == 0 ? "its writer closed it" : std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return Error{"joystick " + device_ + " is gone (" + why + ")"};
  }
}

}  // namespace fvss::app
