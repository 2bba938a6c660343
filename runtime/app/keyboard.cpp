#include "runtime/app/keyboard.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace fvss::app {
namespace {

using Key = osgGA::GUIEventAdapter::KeySymbol;

constexpr double kElevatorRate = 0.5, kAileronRate = 1.0, kRudderRate = 1.0, kThrottleRate = 0.35;  // per second
constexpr double kCentringRate = 2.0;
constexpr double kTrimRate = flight::kTrimRatePerSecond;
constexpr double kFlapStep = 1.0 / 3.0;

int normalised(int key) { return key < 128 ? std::tolower(key) : key; }

double toward_zero(double v, double step) { return v > 0 ? std::max(0.0, v - step) : std::min(0.0, v + step); }

}  // namespace

bool Keyboard::handle(const osgGA::GUIEventAdapter& e, osgGA::GUIActionAdapter&) {
  switch (e.getEventType()) {
    case osgGA::GUIEventAdapter::KEYDOWN: {
      const int key = normalised(e.getKey());
      if (!held_.count(key)) presses_.push_back(key);
      held_.insert(key);
      return key != Key::KEY_Escape;  // Escape goes on to the viewer, which quits
    }
    case osgGA::GUIEventAdapter::KEYUP:
      held_.erase(normalised(e.getKey()));
      return true;
    default:
      return mouse(e);
  }
}

bool Keyboard::mouse(const osgGA::GUIEventAdapter& e) {
  const auto type = e.getEventType();
  if (type == osgGA::GUIEventAdapter::PUSH) {
    last_x_ = e.getX();
    last_y_ = e.getY();
    dragging_ = true;
    return true;
  }
  if (type == osgGA::GUIEventAdapter::RELEASE) {
    dragging_ = false;
    return true;
  }
  if (type == osgGA::GUIEventAdapter::SCROLL) {
    free_speed_m_ *= e.getScrollingMotion() == osgGA::GUIEventAdapter::SCROLL_UP ? 1.5 : 1 / 1.5;
    free_speed_m_ = std::clamp(free_speed_m_, 1.0, 5000.0);
    return true;
  }
  if (type != osgGA::GUIEventAdapter::DRAG || !dragging_) return false;
  const double dx = e.getX() - last_x_, dy = e.getY() - last_y_;
  last_x_ = e.getX();
  last_y_ = e.getY();
  const unsigned buttons = e.getButtonMask();
  if (buttons & osgGA::GUIEventAdapter::LEFT_MOUSE_BUTTON) {
    pending_.look_yaw += dx * 0.004;
    pending_.look_pitch += dy * 0.004;
  } else if (buttons & osgGA::GUIEventAdapter::RIGHT_MOUSE_BUTTON) {
    pending_.move_forward += dy / 100 * free_speed_m_;
  } else if (buttons & osgGA::GUIEventAdapter::MIDDLE_MOUSE_BUTTON) {
    pending_.move_right += dx / 100 * free_speed_m_;
    pending_.move_up += dy / 100 * free_speed_m_;
  }
  return true;
}

void Keyboard::key_down(int key, flight::PilotControls& p) {
  fdm::Controls& c = p.hands_off;
  switch (key) {
    case '[': c.flaps = std::max(0.0, c.flaps - kFlapStep); break;
    case ']': c.flaps = std::min(1.0, c.flaps + kFlapStep); break;
    case 'g': c.gear_down = !c.gear_down; break;
    case 'b': c.brake_left = c.brake_right = c.brake_left > 0 ? 0.0 : 1.0; break;
    case 'c': p.stick = flight::StickInput{}; break;
    case 't': p.trim_to_current(); break;
    case 'p': pending_.commands.push_back(Command::kPause); break;
    case 'r': pending_.commands.push_back(Command::kReset); break;
    case 'a': pending_.commands.push_back(Command::kAutopilot); break;
    case 's': pending_.commands.push_back(Command::kStabilityAugmentation); break;
    case 'v': pending_.commands.push_back(Command::kNextView); break;
    case 'h': pending_.commands.push_back(Command::kToggleHud); break;
    case 'k':
    case Key::KEY_F12: pending_.commands.push_back(Command::kScreenshot); break;
    case '1': pending_.view = flight::ViewMode::kChase; break;
    case '2': pending_.view = flight::ViewMode::kCockpit; break;
    case '3': pending_.view = flight::ViewMode::kTower; break;
    case '4': pending_.view = flight::ViewMode::kFree; break;
    default: break;
  }
}

void Keyboard::update(double dt, flight::PilotControls& p) {
  for (int key : presses_) key_down(key, p);
  presses_.clear();
  auto held = [&](int a, int b = -1) { return held_.count(a) || (b >= 0 && held_.count(b)); };
  flight::StickInput& s = p.stick;
  if (held(Key::KEY_Up, Key::KEY_KP_Up)) s.elevator -= kElevatorRate * dt;
  if (held(Key::KEY_Down, Key::KEY_KP_Down)) s.elevator += kElevatorRate * dt;
  const bool left = held(Key::KEY_Left, Key::KEY_KP_Left), right = held(Key::KEY_Right, Key::KEY_KP_Right);
  if (left) s.aileron -= kAileronRate * dt;
  if (right) s.aileron += kAileronRate * dt;
  if (!left && !right) s.aileron = toward_zero(s.aileron, kCentringRate * dt);
  const bool yaw_left = held('q'), yaw_right = held('e');
  if (yaw_left) s.rudder -= kRudderRate * dt;
  if (yaw_right) s.rudder += kRudderRate * dt;
  if (!yaw_left && !yaw_right) s.rudder = toward_zero(s.rudder, kCentringRate * dt);
  // The stick's own travel: at full deflection past a trim it stops, as the surface does.
  s.elevator = std::clamp(s.elevator, -1.0 - p.hands_off.elevator, 1.0 - p.hands_off.elevator);
  s.aileron = std::clamp(s.aileron, -1.0 - p.hands_off.aileron, 1.0 - p.hands_off.aileron);
  s.rudder = std::clamp(s.rudder, -1.0 - p.hands_off.rudder, 1.0 - p.hands_off.rudder);

  if (held(Key::KEY_Home, Key::KEY_KP_Home)) p.trim_elevator(-kTrimRate * dt);  // nose down
  if (held(Key::KEY_End, Key::KEY_KP_End)) p.trim_elevator(kTrimRate * dt);     // nose up
  if (held(',')) p.trim_aileron(-kTrimRate * dt);
  if (held('.')) p.trim_aileron(kTrimRate * dt);
  if (held('z')) p.trim_rudder(-kTrimRate * dt);
  if (held('x')) p.trim_rudder(kTrimRate * dt);

  fdm::Controls& c = p.hands_off;
  if (held(Key::KEY_Page_Up, '=') || held('+')) c.throttle += kThrottleRate * dt;
  if (held(Key::KEY_Page_Down, '-')) c.throttle -= kThrottleRate * dt;
  c.throttle = std::clamp(c.throttle, 0.0, 1.0);
}

ViewerCommands Keyboard::take() {
  ViewerCommands out = std::move(pending_);
  pending_ = ViewerCommands{};
  return out;
}

}  // namespace fvss::app
