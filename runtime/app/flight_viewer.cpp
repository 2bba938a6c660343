#include "runtime/app/flight_viewer.h"

#include <osg/GraphicsContext>
#include <osgUtil/IncrementalCompileOperation>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "formats/geo_frame.h"
#include "runtime/app/aircraft_model.h"
#include "runtime/fdm_io/vehicle_file.h"
#include "runtime/flight/flight_setup.h"
#include "runtime/flight/process_memory.h"
#include "runtime/scene/frames.h"

namespace fvss::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The sky dome's radius fits inside the nearest far plane: 0.8 of 1.6 visibilities.
double sky_radius(const flight::WeatherConfig& w) { return 0.8 * std::clamp(w.visibility_m * 1.6, 20000.0, 250000.0); }

// The haze hides the ground beyond its visual range from the eye (2 % contrast left, so the cut
// does not show); from 3000 m over a plain that is well beyond the visibility along the ground.
double far_plane(const flight::WeatherConfig& w, const scene::Haze& haze, double eye_m) {
  return std::clamp(std::max(w.visibility_m * 1.6, 1.05 * haze.ground_visual_range_m(eye_m)), 20000.0, 250000.0);
}

paging::ViewCamera paging_camera(const scene::CameraPose& p, double aspect, int height_px, double far_m) {
  paging::ViewCamera c;
  c.position_m = {p.eye.x(), p.eye.y(), p.eye.z()};
  c.forward = paging::Vec3{p.forward.x(), p.forward.y(), p.forward.z()}.normalized();
  c.up = paging::Vec3{p.up.x(), p.up.y(), p.up.z()}.normalized();
  c.vertical_fov_rad = p.vertical_fov;
  c.aspect = aspect;
  c.viewport_height_px = height_px;
  c.near_m = p.near_m;
  c.far_m = far_m;
  return c;
}

}  // namespace

class FlightViewer::UpdateCallback : public osg::NodeCallback {
 public:
  explicit UpdateCallback(FlightViewer* viewer) : viewer_(viewer) {}
  void operator()(osg::Node* node, osg::NodeVisitor* nv) override {
    viewer_->update();
    traverse(node, nv);
  }

 private:
  FlightViewer* viewer_;
};

Result<std::unique_ptr<FlightViewer>> FlightViewer::create(const flight::AppConfig& config, const ViewerOptions& options) {
  std::unique_ptr<FlightViewer> v(new FlightViewer);
  v->config_ = config;
  v->options_ = options;
  v->start_s_ = v->last_frame_s_ = now_s();
  auto terrain = TerrainLayer::open(config.database, config.paging, options.warn, options.injected_faults);
  if (!terrain) return Error{"database " + config.database.string() + ": " + terrain.error()};
  v->terrain_ = std::move(*terrain);
  auto vehicle = fdm_io::load_vehicle_file(config.aircraft.vehicle);
  if (!vehicle) return Error{"aircraft: " + vehicle.error()};
  if (config.aircraft.model) {
    auto model = load_aircraft_model(*config.aircraft.model);
    if (!model) return model.take_error();
    v->aircraft_model_ = std::move(*model);
  }
  auto setup = flight::make_flight_setup(config, v->terrain_->manifest());
  if (!setup) return setup.take_error();
  if (setup->initial.on_ground)
    if (Status ground = v->terrain_->load_ground_under(setup->initial.east, setup->initial.north); !ground)
      return Error{"the ground under the start: " + ground.error()};
  auto flight = flight::Flight::create(*vehicle, std::move(*setup), v->terrain_->flight_model_terrain());
  if (!flight) return flight.take_error();
  v->flight_ = std::move(*flight);
  v->flight_->set_terrain_following(options.terrain_following_agl_m);
  v->controls_ = flight::PilotControls::trimmed_at(v->flight_->pilot_controls());
  if (options.record_csv) {
    v->recorder_ = std::make_unique<flight::FlightLog>(formats::GeoFrame(v->terrain_->manifest().frame),
                                                    v->flight_->setup().grid_convergence);
    flight::FlightLog* recorder = v->recorder_.get();
    flight::Flight* f = v->flight_.get();
    v->flight_->on_step([recorder, f](const fdm::Outputs& o) { recorder->record(o, f->simulation().autopilot().status()); });
    recorder->record(v->flight_->outputs(), v->flight_->simulation().autopilot().status());
  }
  v->build_scene(config);
  if (auto s = v->open_window(config); !s) return s.take_error();
  if (auto joystick = Joystick::open(options.joystick_device))
    v->joystick_ = std::move(*joystick);
  else if (options.joystick_asked_for && options.warn)
    options.warn(joystick.error() + "; flying with the keyboard");
  v->set_view(config.view.initial);
  return v;
}

FlightViewer::~FlightViewer() {
  // The viewer's threads and contexts go before the scene they draw.
  if (viewer_) viewer_->setDone(true);
  viewer_ = nullptr;
}

void FlightViewer::build_scene(const flight::AppConfig& config) {
  const formats::Manifest& m = terrain_->manifest();
  const formats::GeoFrame frame(m.frame);
  const formats::FramePoint start{flight_->setup().initial.east, flight_->setup().initial.north};
  const formats::GeoPoint start_geo = frame.inverse(start);
  scene::EnvironmentSettings env;
  env.sun = scene::solar_position(config.weather.time_unix_s, start_geo.latitude_deg, start_geo.longitude_deg);
  env.grid_convergence = flight_->setup().grid_convergence;
  env.visibility_m = config.weather.visibility_m;
  env.ground_m = m.min_height_m;
  if (config.weather.clouds) {
    env.cloud_base_msl_m = config.weather.clouds->base_msl_m;
    env.cloud_coverage = config.weather.clouds->coverage;
  }
  env.sky_radius_m = sky_radius(config.weather);
  environment_ = std::make_unique<scene::Environment>(env);
  hud_ = std::make_unique<scene::Hud>();
  aircraft_ = new osg::MatrixTransform;
  aircraft_->setName("fvss aircraft");
  if (aircraft_model_) aircraft_->addChild(aircraft_model_->node());

  root_ = new osg::Group;
  root_->setName("fvss scene");
  root_->addChild(environment_->node());
  root_->addChild(terrain_->node());
  root_->addChild(aircraft_);
  root_->addChild(hud_->camera());
  root_->setUpdateCallback(new UpdateCallback(this));
  root_->getOrCreateStateSet();

  chase_ = scene::ChaseCamera(config.view.chase.distance_m, config.view.chase.height_m);
  if (config.view.tower.place) {
    const formats::FramePoint t = flight::frame_point(*config.view.tower.place, frame);
    tower_eye_ = osg::Vec3d(t.x_m, t.y_m, 0);
  } else {
    // Beside the start: 1 km ahead and 1.5 km to the right of the initial heading.
    const double h = flight_->setup().initial.heading;
    tower_eye_ = osg::Vec3d(start.x_m + 1000 * std::sin(h) + 1500 * std::cos(h),
                            start.y_m + 1000 * std::cos(h) - 1500 * std::sin(h), 0);
  }
  tower_eye_.z() = std::max(m.min_height_m, 0.0) + config.view.tower.height_agl_m;
}

Status FlightViewer::open_window(const flight::AppConfig& config) {
  if (!std::getenv("DISPLAY")) return Error{"no X display (DISPLAY is unset): run under Xvfb, e.g. xvfb-run -a fvss-fly ..."};
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->readDISPLAY();
  traits->setUndefinedScreenDetailsToDefaultScreen();
  int width = config.window.width_px, height = config.window.height_px;
  if (config.window.fullscreen) {
    osg::GraphicsContext::WindowingSystemInterface* wsi = osg::GraphicsContext::getWindowingSystemInterface();
    unsigned w = 0, h = 0;
    if (wsi) wsi->getScreenResolution(*traits, w, h);
    if (w && h) width = static_cast<int>(w), height = static_cast<int>(h);
  }
  traits->x = 0;
  traits->y = 0;
  traits->width = width;
  traits->height = height;
  traits->windowDecoration = !config.window.fullscreen;
  traits->doubleBuffer = true;
  traits->red = traits->green = traits->blue = 8;
  traits->alpha = 8;
  traits->depth = 24;
  traits->windowName = "fvss-fly: " + (config.name.empty() ? config.source.filename().string() : config.name);
  osg::ref_ptr<osg::GraphicsContext> gc = osg::GraphicsContext::createGraphicsContext(traits.get());
  if (!gc) return Error{"could not open a " + std::to_string(width) + "x" + std::to_string(height) +
                        " OpenGL window on display " + std::getenv("DISPLAY")};

  viewer_ = new osgViewer::Viewer;
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer_->setLightingMode(osg::View::NO_LIGHT);  // the sun is the light
  viewer_->setKeyEventSetsDone(osgGA::GUIEventAdapter::KEY_Escape);
  osg::Camera* camera = viewer_->getCamera();
  camera->setGraphicsContext(gc.get());
  camera->setViewport(0, 0, width, height);
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setDrawBuffer(GL_BACK);
  camera->setReadBuffer(GL_BACK);
  capture_ = new scene::ScreenCapture;
  camera->setFinalDrawCallback(capture_.get());
  environment_->apply(*root_->getOrCreateStateSet(), *camera);
  keyboard_ = new Keyboard;
  viewer_->addEventHandler(keyboard_.get());
  viewer_->setIncrementalCompileOperation(new osgUtil::IncrementalCompileOperation);
  viewer_->setSceneData(root_.get());
  viewer_->realize();
  if (!viewer_->isRealized()) return Error{"the OpenGL window could not be realized"};
  terrain_->set_incremental_compile(viewer_->getIncrementalCompileOperation());
  return Ok{};
}

void FlightViewer::set_view(flight::ViewMode mode) {
  if (mode == flight::ViewMode::kFree && view_ != flight::ViewMode::kFree) free_.place(last_camera_);
  if (mode == flight::ViewMode::kChase) chase_.reset();
  view_ = mode;
}

void FlightViewer::frame(double flight_dt_s) {
  const double t = now_s();
  wall_dt_ = t - last_frame_s_;
  last_frame_s_ = t;
  pending_flight_dt_ = flight_dt_s;
  viewer_->frame(t - start_s_);
  frame_ms_ = (now_s() - t) * 1000;
  ++frames_;
  free_pages_.tick();
  if (pending_screenshot_) {
    osg::ref_ptr<osg::Image> image = capture_->take();
    const Status written = image ? scene::write_png(*image, *pending_screenshot_) : Status(Error{"nothing was drawn"});
    message_ = written ? "saved " + pending_screenshot_->string() : written.error();
    message_until_s_ = now_s() + 2;
    pending_screenshot_.reset();
  }
}

Status FlightViewer::screenshot(const std::filesystem::path& path) {
  capture_->arm();
  frame(0);
  osg::ref_ptr<osg::Image> image = capture_->take();
  if (!image) return Error{"the frame for " + path.string() + " could not be read back"};
  return scene::write_png(*image, path);
}

void FlightViewer::update() {
  // Held keys move the controls at their rates in the flight's time: the wall time in real time,
  // the fixed step of a scripted run (so a scripted key press means the same on any machine).
  const double input_dt = std::min(pending_flight_dt_, 0.1);
  keyboard_->update(input_dt, controls_);
  if (joystick_)
    if (const Status polled = joystick_->poll(input_dt, controls_); !polled) {
      if (options_.warn) options_.warn(polled.error() + "; flying with the keyboard");
      message_ = "joystick unplugged: keyboard only";
      message_until_s_ = now_s() + 3;
      joystick_.reset();
    }
  handle(keyboard_->take());
  // While the autopilot flies, the pilot's inputs still set what it does not hold (flaps, gear,
  // brakes) and wait under the axes it does.
  flight_->set_pilot_controls(controls_.commanded());
  flight_->advance(pending_flight_dt_);
  pending_flight_dt_ = 0;

  const fdm::Pose pose = flight_->pose();
  const scene::AircraftPlacement placement{scene::db_from_ned(pose.position_ned), scene::db_from_body(pose.q_body_to_ned)};
  aircraft_->setMatrix(osg::Matrixd::rotate(scene::db_from_model(pose.q_body_to_ned)) *
                       osg::Matrixd::translate(placement.position));
  aircraft_->setNodeMask(view_ == flight::ViewMode::kCockpit ? 0u : ~0u);
  if (aircraft_model_) aircraft_model_->update(parts_state(pose));

  const scene::CameraPose camera = camera_pose(placement, wall_dt_);
  last_camera_ = camera;
  osg::Camera* cam = viewer_->getCamera();
  const osg::Viewport* vp = cam->getViewport();
  const double aspect = vp->width() / vp->height(), far_m = far_plane(config_.weather, environment_->haze(), camera.eye.z());
  cam->setViewMatrix(scene::view_matrix(camera));
  cam->setProjectionMatrixAsPerspective(camera.vertical_fov / kDeg, aspect, camera.near_m, far_m);
  // Models switch their levels of detail by distance; a narrower lens (the tower's zoom) shows
  // them larger, so their distances shrink by the same factor as the picture grows.
  cam->setLODScale(static_cast<float>(std::tan(camera.vertical_fov / 2) / std::tan(config_.view.vertical_fov / 2)));

  const fdm::Outputs& o = flight_->outputs();
  const double yaw_rate = (o.omega_body.y() * std::sin(o.euler.roll) + o.omega_body.z() * std::cos(o.euler.roll)) /
                          std::max(std::cos(o.euler.pitch), 0.1);
  terrain_->update(now_s() - start_s_, paging_camera(camera, aspect, static_cast<int>(vp->height()), far_m),
                   scene::db_from_ned(o.v_ned), -yaw_rate);
  environment_->follow(camera.eye);
  update_hud(camera);
}

// A DAVE-ML control law's stability augmentation on or off (the F-16's is an LQR regulator that
// holds its design attitude against the stick: off, the stick flies the bare airframe through
// the law's mixer). Our autopilot, while engaged, keeps it on. Nothing for other vehicles.
void FlightViewer::toggle_stability_augmentation() {
  fdm::Simulation& sim = flight_->simulation();
  if (!sim.has_control_law()) return;
  fdm::daveml::ControlLawInputs law = sim.control_law_inputs();
  law.stability_augmentation = !law.stability_augmentation;
  if (auto s = sim.set_control_law_inputs(law); !s && options_.warn) options_.warn(s.error());
}

void FlightViewer::handle(const ViewerCommands& c) {
  for (Command command : c.commands) {
    switch (command) {
      case Command::kReset:
        if (auto s = flight_->reset(); !s && options_.warn) options_.warn(s.error());
        controls_ = flight::PilotControls::trimmed_at(flight_->pilot_controls());
        chase_.reset();
        break;
      case Command::kPause: flight_->set_paused(!flight_->paused()); break;
      case Command::kAutopilot:
        flight_->set_autopilot(!flight_->autopilot_engaged());
        // Off: the surfaces stay where the autopilot left them, as the pilot's trim.
        if (!flight_->autopilot_engaged()) controls_ = flight::PilotControls::trimmed_at(flight_->pilot_controls());
        break;
      case Command::kStabilityAugmentation: toggle_stability_augmentation(); break;
      case Command::kNextView: set_view(static_cast<flight::ViewMode>((static_cast<int>(view_) + 1) % flight::kViewModeCount)); break;
      case Command::kToggleHud: hud_visible_ = !hud_visible_; break;
      case Command::kQuit: quit_ = true; break;
      case Command::kScreenshot: {
        const auto path = options_.screenshot_folder / ("fvss-" + std::to_string(frames_) + ".png");
        capture_->arm();
        pending_screenshot_ = path;
        break;
      }
    }
  }
  if (c.view) set_view(*c.view);
  if (view_ == flight::ViewMode::kFree) {
    free_.look(c.look_yaw, c.look_pitch);
    free_.move(c.move_forward, c.move_right, c.move_up);
  }
}

scene::CameraPose FlightViewer::camera_pose(const scene::AircraftPlacement& a, double dt) {
  const double fov = config_.view.vertical_fov;
  switch (view_) {
    case flight::ViewMode::kChase: return chase_.update(a, dt, fov);
    case flight::ViewMode::kCockpit: {
      const Eigen::Vector3d& e = config_.aircraft.pilot_eye_body;
      return scene::cockpit_camera(a, osg::Vec3d(e.x(), e.y(), e.z()), config_.view.cockpit_vertical_fov);
    }
    case flight::ViewMode::kTower:
      if (!tower_on_ground_)
        if (const auto h = terrain_->height_at(tower_eye_.x(), tower_eye_.y())) {
          tower_eye_.z() = *h + config_.view.tower.height_agl_m;
          tower_on_ground_ = true;
        }
      return scene::tower_camera(tower_eye_, a, fov);
    case flight::ViewMode::kFree: return free_.pose(fov);
  }
  return last_camera_;
}

void FlightViewer::update_hud(const scene::CameraPose&) {
  hud_->camera()->setNodeMask(hud_visible_ ? ~0u : 0u);
  if (!hud_visible_) return;
  const fdm::Outputs& o = flight_->outputs();
  const double convergence = flight_->setup().grid_convergence;
  scene::FlightInformation f;
  f.true_airspeed_km_h = o.airspeed * 3.6;
  f.equivalent_airspeed_km_h = o.equivalent_airspeed * 3.6;
  f.altitude_msl_m = o.altitude;
  f.height_agl_m = o.height_agl;
  f.vertical_speed_m_s = o.vertical_speed;
  f.heading_deg = std::fmod((o.euler.yaw + convergence) / kDeg + 720.0, 360.0);
  f.pitch = o.euler.pitch;
  f.roll = o.euler.roll;
  f.alpha_deg = o.alpha / kDeg;
  f.beta_deg = o.beta / kDeg;
  f.mach = o.mach;
  f.dynamic_pressure_pa = o.dynamic_pressure;
  f.throttle = o.controls.throttle;
  f.rpm = o.engine_rpm;
  if (!flight_->simulation().vehicle().powerplant && flight_->simulation().vehicle().daveml) f.thrust_n = o.thrust;
  if (flight_->simulation().has_control_law())
    f.stability_augmentation = flight_->simulation().control_law_inputs().stability_augmentation;
  const double flaps_full = flight_->simulation().vehicle().surfaces.flaps_full;
  f.flaps = flaps_full > 0 ? o.surfaces.flaps / flaps_full : 0;
  f.gear = o.gear.empty() ? 0 : o.gear.front().extension;
  f.brakes = o.controls.brake_left > 0 || o.controls.brake_right > 0;
  f.autopilot = flight_->autopilot_summary();
  f.elevator_trim = controls_.hands_off.elevator;
  f.aileron_trim = controls_.hands_off.aileron;
  f.rudder_trim = controls_.hands_off.rudder;
  f.time_s = o.time;

  const TerrainStatus t = terrain_->status();
  scene::SystemInformation s;
  s.frame_ms = frame_ms_;
  s.tiles_resident = t.tiles_resident;
  s.tiles_loading = t.tiles_loading;
  s.tiles_queued = t.tiles_queued;
  s.resident_mib = t.resident_bytes / 1048576.0;
  s.rss_mib = flight::resident_set_bytes() / 1048576.0;
  s.view = flight::view_mode_name(view_);

  std::string message;
  if (o.crashed) message = "CRASH: " + o.crash_detail + "  -  press R to reset";
  else if (flight_->paused()) message = "PAUSED (P)";
  else if (now_s() < message_until_s_) message = message_;
  const osg::Viewport* vp = viewer_->getCamera()->getViewport();
  hud_->update(static_cast<int>(vp->width()), static_cast<int>(vp->height()), f, s, view_ == flight::ViewMode::kCockpit, message);
}

}  // namespace fvss::app
