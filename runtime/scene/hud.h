// The flight information on screen, drawn by an orthographic camera after the scene: the
// aircraft's state as text (airspeed, altitude MSL and AGL, vertical speed, heading, alpha,
// beta, Mach, dynamic pressure, throttle, RPM, configuration, autopilot) and as a row of
// cockpit instruments (airspeed, attitude with horizon and pitch ladder, altimeter, heading,
// vertical speed, RPM); the system's own figures (frame time, tiles resident and loading,
// memory); and messages (crash, pause). In the cockpit view the instruments sit on an
// instrument panel under a glare shield, framed by the canopy; otherwise on a translucent strip.
#pragma once

#include <osg/Camera>
#include <osg/ref_ptr>

#include <cstddef>
#include <optional>
#include <string>

#include "runtime/scene/hud_canvas.h"

namespace fvss::scene {

struct FlightInformation {
  double true_airspeed_km_h = 0, equivalent_airspeed_km_h = 0;
  double altitude_msl_m = 0;
  std::optional<double> height_agl_m;  // unknown until the terrain under the aircraft is loaded
  double vertical_speed_m_s = 0;
  double heading_deg = 0;        // true
  double pitch = 0, roll = 0;    // rad
  double alpha_deg = 0, beta_deg = 0;
  double mach = 0;
  double dynamic_pressure_pa = 0;
  double throttle = 0;           // 0..1
  double rpm = 0;
  std::optional<double> thrust_n;  // a jet's thrust (N), shown instead of the piston engine's rpm
  std::optional<bool> stability_augmentation;  // a DAVE-ML control law's (key S), when it has one
  double flaps = 0;              // 0..1 of full
  double gear = 0;               // 0 up .. 1 down
  bool brakes = false;
  std::string autopilot;         // "off", or the held modes
  double elevator_trim = 0, aileron_trim = 0, rudder_trim = 0;  // -1..1 of travel, the pilot's sense
  double time_s = 0;             // since the flight started
};

struct SystemInformation {
  double frame_ms = 0;
  std::size_t tiles_resident = 0, tiles_loading = 0, tiles_queued = 0;
  double resident_mib = 0;   // the pager's tiles (CPU + GPU estimate)
  double rss_mib = 0;        // the process
  std::string view;
};

class Hud {
 public:
  Hud();
  osg::Camera* camera() const { return camera_.get(); }

  // `message` (a crash, "paused") is shown large in the middle when not empty.
  void update(int width_px, int height_px, const FlightInformation& flight, const SystemInformation& system,
              bool cockpit, const std::string& message);

 private:
  void text_blocks(int width, int height, const FlightInformation& f, const SystemInformation& s);
  void instruments(int width, float panel_height, const FlightInformation& f, bool cockpit);

  osg::ref_ptr<osg::Camera> camera_;
  Canvas frame_;        // cockpit frame and panel, drawn first
  Canvas instruments_;  // the dials
  TextPool labels_;     // dial labels and readouts (mono font), drawn last
  TextPool words_;
};

}  // namespace fvss::scene
