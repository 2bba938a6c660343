// The keyboard as the pilot's controls and the viewer's commands (an osgGA event handler).
// Held keys move a control at a fixed rate, from its trim (runtime/flight/pilot_controls.h):
// aileron and rudder spring back to their trim when released, the elevator stays where it was
// left; the trim keys move the trims themselves.
//   Up / Down        elevator: nose down / nose up      Left / Right   aileron
//   Q / E            rudder left / right                Page Up / Down throttle (also + / -)
//   Home / End       elevator trim nose down / up       , / .          aileron trim left / right
//   Z / X            rudder trim left / right           T   trim to current (hands off, same attitude)
//   [ / ]            flaps up / down a step             G   gear up/down
//   B                brakes on/off                      C   centre the stick and rudder (on the trim)
//   P                pause                              R   reset the flight
//   A                autopilot on/off                   V   next view; 1 2 3 4 chase, cockpit, tower, free
//   F12 or K         screenshot                         H   flight information on/off
//   Esc              quit
// In the free view the mouse moves the eye: left drag looks, right drag flies forward/back,
// middle drag slides; the wheel changes the speed of that.
#pragma once

#include <osgGA/GUIEventHandler>

#include <optional>
#include <set>
#include <vector>

#include "runtime/flight/app_config.h"
#include "runtime/flight/pilot_controls.h"

namespace fvss::app {

enum class Command { kReset, kPause, kAutopilot, kStabilityAugmentation, kScreenshot, kNextView, kToggleHud, kQuit };

struct ViewerCommands {
  std::vector<Command> commands;
  std::optional<flight::ViewMode> view;
  // Free camera: rad of look, m of travel since the last take.
  double look_yaw = 0, look_pitch = 0, move_forward = 0, move_right = 0, move_up = 0;
};

class Keyboard : public osgGA::GUIEventHandler {
 public:
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& action) override;

  // Moves the stick, the trims and the set controls for the keys held during `dt` seconds.
  void update(double dt, flight::PilotControls& controls);
  // The commands and free-camera motion since the last call.
  ViewerCommands take();

 private:
  void key_down(int key, flight::PilotControls& controls);
  bool mouse(const osgGA::GUIEventAdapter& event);

  std::set<int> held_;
  ViewerCommands pending_;
  std::vector<int> presses_;  // keys pressed since the last update (one-shot control steps)
  float last_x_ = 0, last_y_ = 0;
  bool dragging_ = false;
  double free_speed_m_ = 20;  // metres per 100 pixels of drag
};

}  // namespace fvss::app
