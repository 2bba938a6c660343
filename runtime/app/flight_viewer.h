// The viewer: the configured flight over the paged terrain in an OpenSceneGraph window, with the
// sky, sun, fog and clouds of the weather, the four views, the flight information and the
// keyboard and joystick. One call of frame() is one frame: input, the flight model advanced by
// the frame's flight time, the camera of the current view, paging, the HUD, then drawing. All
// scene-graph changes happen in the update traversal (a callback on the scene root).
#pragma once

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osgGA/EventQueue>
#include <osgViewer/Viewer>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/result.h"
#include "runtime/app/joystick.h"
#include "runtime/app/keyboard.h"
#include "runtime/app/terrain_layer.h"
#include "runtime/flight/app_config.h"
#include "runtime/flight/flight.h"
#include "runtime/flight/flight_log.h"
#include "runtime/flight/pilot_controls.h"
#include "runtime/flight/process_memory.h"
#include "runtime/scene/aircraft_node.h"
#include "runtime/scene/camera_views.h"
#include "runtime/scene/environment.h"
#include "runtime/scene/hud.h"
#include "runtime/scene/screen_capture.h"

namespace fvss::app {

struct ViewerOptions {
  // The joystick, when the device opens; otherwise the keyboard flies alone. A device that
  // cannot be opened is said (one warning line) only when it was asked for, not for the default.
  std::string joystick_device = "/dev/input/js0";
  bool joystick_asked_for = false;
  std::filesystem::path screenshot_folder = ".";  // for the screenshot key
  bool record_csv = false;
  // The autopilot holds this height above the ground ahead (Flight::set_terrain_following).
  std::optional<double> terrain_following_agl_m;
  // Called with one line per problem the flight meets (tiles that cannot be loaded).
  std::function<void(const std::string&)> warn;
  std::vector<paging::InjectedFault> injected_faults;  // fvss-fly --inject-faults (fault_injection.h)
};

class FlightViewer {
 public:
  // Opens the database, the aircraft and the window; every failure is one line naming its cause
  // ("missing database", "cannot read vehicle ...", "no X display").
  static Result<std::unique_ptr<FlightViewer>> create(const flight::AppConfig& config, const ViewerOptions& options);
  ~FlightViewer();

  // One frame: `flight_dt_s` of flight time (the wall time of the last frame in real time,
  // a fixed step in a scripted run, 0 to hold the aircraft while the terrain pages).
  void frame(double flight_dt_s);
  bool done() { return viewer_->done() || quit_; }

  void set_view(flight::ViewMode mode);
  flight::ViewMode view() const { return view_; }
  // Renders one more frame and writes what it shows (HUD included) as PNG.
  Status screenshot(const std::filesystem::path& path);

  // The window's event queue: keys and mouse events put there are handled in the next frame,
  // as if they came from the window (tests and remote control drive the viewer through it).
  osgGA::EventQueue* event_queue() { return viewer_->getEventQueue(); }
  bool hud_visible() const { return hud_visible_; }

  flight::Flight& flight() { return *flight_; }
  const TerrainLayer& terrain() const { return *terrain_; }
  const flight::FlightLog* recorder() const { return recorder_.get(); }
  bool joystick_connected() const { return joystick_.has_value(); }
  double last_frame_ms() const { return frame_ms_; }
  std::uint64_t frame_count() const { return frames_; }

 private:
  class UpdateCallback;
  FlightViewer() = default;
  Status open_window(const flight::AppConfig& config);
  void build_scene(const flight::AppConfig& config);
  void update();  // the update traversal
  void handle(const ViewerCommands& commands);
  void toggle_stability_augmentation();
  scene::CameraPose camera_pose(const scene::AircraftPlacement& aircraft, double dt);
  void update_hud(const scene::CameraPose& camera);

  flight::AppConfig config_;
  ViewerOptions options_;
  std::unique_ptr<TerrainLayer> terrain_;
  std::unique_ptr<flight::Flight> flight_;
  std::unique_ptr<flight::FlightLog> recorder_;
  std::unique_ptr<scene::Environment> environment_;
  std::unique_ptr<scene::Hud> hud_;
  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> aircraft_;      // placed in the database frame
  std::optional<scene::AircraftNode> aircraft_model_;  // the configured model, when there is one
  osg::ref_ptr<Keyboard> keyboard_;
  osg::ref_ptr<scene::ScreenCapture> capture_;
  std::optional<Joystick> joystick_;
  flight::PilotControls controls_;  // trims and stick; the flight model gets commanded()

  flight::ViewMode view_ = flight::ViewMode::kChase;
  scene::ChaseCamera chase_{22, 5};
  scene::FreeCamera free_;
  scene::CameraPose last_camera_;
  osg::Vec3d tower_eye_;
  bool tower_on_ground_ = false;  // the tower's height is known from the terrain
  bool hud_visible_ = true;
  bool quit_ = false;
  double pending_flight_dt_ = 0;
  double wall_dt_ = 0;
  double frame_ms_ = 0;
  double start_s_ = 0, last_frame_s_ = 0;
  flight::FreePageReturn free_pages_;
  std::uint64_t frames_ = 0;
  std::optional<std::filesystem::path> pending_screenshot_;  // the screenshot key's
  std::string message_;
  double message_until_s_ = 0;
};

}  // namespace fvss::app
