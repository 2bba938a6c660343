// The viewer as a pilot drives it: synthetic key events through the window's event queue (the
// same path as X key presses, under the test's private Xvfb), over the hills database. Asserts
// the effect of each key of the README's table on the controls and the flight: elevator,
// aileron, rudder and throttle in the pilot's sense, flaps and gear steps, brakes, pause
// freezing the simulated time, reset restoring the initial state, the view keys, the
// autopilot switch, the screenshot key's PNG, the HUD key and Esc. Then a crash into the
// ground: shown on screen in the alert colour, cleared by the reset key. And a joystick that
// is missing or unplugged: one warning, the keyboard still flies.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "runtime/app/flight_viewer.h"
#include "runtime/flight/app_config.h"
#include "runtime/flight/pilot_controls.h"
#include "tests/app/hills_database.h"
#include "tests/app/image_regions.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;
using app::FlightViewer;
using flight::ViewMode;
using Key = osgGA::GUIEventAdapter::KeySymbol;

constexpr double kFrame_s = 1.0 / 30;  // simulated time per frame
constexpr double kDeg = std::numbers::pi / 180;

// Level and trimmed at 1200 m, 300 m above the highest hill, heading 20 degrees: room to move.
const char* kLevelStart = R"({"north_m": -3000, "east_m": 0, "altitude_m": 1200, "heading_deg": 20, "airspeed_km_h": 250})";

// The test's own scratch folder, made empty once per test.
const fs::path& test_dir() {
  static std::map<std::string, fs::path> dirs;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto it = dirs.find(test);
  if (it == dirs.end()) it = dirs.emplace(test, scratch_dir("viewer_input_" + test)).first;
  return it->second;
}

fs::path write_config(const std::string& initial, const std::string& vehicle = "kitty_hawk_500.json") {
  const fs::path path = test_dir() / "flight.json";
  std::ofstream(path) << R"({"format": "fvss-app-1", "database": ")" << hills_database().string() << R"(",
    "aircraft": {"vehicle": ")" << FVSS_SOURCE_DIR << "/data/aircraft/" << vehicle << R"("},
    "initial": )" << initial << R"(,
    "window": {"width_px": 640, "height_px": 360},
    "weather": {"visibility_m": 30000, "time": "2024-06-21T10:30:00+08:00"}})";
  return path;
}

struct Viewer {
  std::unique_ptr<FlightViewer> viewer;
  std::vector<std::string> warnings;
};

// The viewer on `initial`, its view's terrain loaded (the aircraft held meanwhile).
std::unique_ptr<Viewer> open_viewer(const std::string& initial, app::ViewerOptions options = {},
                                    const std::string& vehicle = "kitty_hawk_500.json") {
  auto v = std::make_unique<Viewer>();
  auto config = flight::load_app_config(write_config(initial, vehicle));
  EXPECT_TRUE(config.ok()) << config.error();
  if (!config) return nullptr;
  options.screenshot_folder = test_dir();
  options.joystick_device = options.joystick_asked_for ? options.joystick_device : (test_dir() / "no-joystick").string();
  Viewer* raw = v.get();
  options.warn = [raw](const std::string& line) { raw->warnings.push_back(line); };
  auto viewer = FlightViewer::create(*config, options);
  EXPECT_TRUE(viewer.ok()) << viewer.error();
  if (!viewer) return nullptr;
  v->viewer = std::move(*viewer);
  for (int i = 0; i < 600 && !v->viewer->terrain().status().view_complete; ++i) v->viewer->frame(0);
  EXPECT_TRUE(v->viewer->terrain().status().view_complete);
  return v;
}

void frames(FlightViewer& v, int n) {
  for (int i = 0; i < n; ++i) v.frame(kFrame_s);
}

// A key pressed and released, as a tap: handled in the first frame.
void tap(FlightViewer& v, int key) {
  v.event_queue()->keyPress(key);
  v.frame(kFrame_s);
  v.event_queue()->keyRelease(key);
  v.frame(kFrame_s);
}

// A key held down for `n` frames of `dt` each, then released.
void hold(FlightViewer& v, int key, int n, double dt = kFrame_s) {
  v.event_queue()->keyPress(key);
  for (int i = 0; i < n; ++i) v.frame(dt);
  v.event_queue()->keyRelease(key);
  v.frame(kFrame_s);
}

// linux/joystick.h's struct js_event, spelt out: that header's input key macros (KEY_F12, ...)
// clash with osgGA's key names.
struct JsEvent {
  std::uint32_t time_ms;
  std::int16_t value;
  std::uint8_t type;  // 0x02: JS_EVENT_AXIS
  std::uint8_t number;
};
static_assert(sizeof(JsEvent) == 8);

const fdm::Controls& controls(FlightViewer& v) { return v.flight().pilot_controls(); }

TEST(ViewerInput, StickAndPedalKeysMoveTheControlsInThePilotsSense) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Controls trim = controls(f);

  // Down arrow: stick back, nose up; the elevator stays where it was left (a trimmed stick).
  const double pitch_before = f.flight().outputs().euler.pitch;
  hold(f, Key::KEY_Down, 15);
  const double back = controls(f).elevator;
  // Keys move the controls at their rates in flight time: 0.5 per second of elevator for 0.5 s.
  EXPECT_NEAR(back, trim.elevator + 0.25, 1e-9);
  frames(f, 30);
  EXPECT_DOUBLE_EQ(controls(f).elevator, back);
  EXPECT_GT(f.flight().outputs().euler.pitch, pitch_before + 2 * kDeg);  // 1.5 s of stick back
  tap(f, 'c');  // centre: the stick back on the trim
  EXPECT_DOUBLE_EQ(controls(f).elevator, trim.elevator);
  hold(f, Key::KEY_Up, 15);
  EXPECT_NEAR(controls(f).elevator, trim.elevator - 0.25, 1e-9);  // stick forward: nose down

  // Arrows left/right: aileron, springing back to its trim when released.
  tap(f, 'c');
  f.event_queue()->keyPress(Key::KEY_Right);
  frames(f, 15);
  EXPECT_NEAR(controls(f).aileron, trim.aileron + 0.5, 1e-9);  // roll right, 1 per second
  EXPECT_GT(f.flight().outputs().euler.roll, 1 * kDeg);
  f.event_queue()->keyRelease(Key::KEY_Right);
  f.frame(kFrame_s);
  EXPECT_NEAR(controls(f).aileron, trim.aileron + 0.5 - 2 * kFrame_s, 1e-9);  // centring at 2 per second
  frames(f, 10);
  EXPECT_DOUBLE_EQ(controls(f).aileron, trim.aileron);
  f.event_queue()->keyPress(Key::KEY_Left);
  frames(f, 5);
  EXPECT_LT(controls(f).aileron, -0.1);
  f.event_queue()->keyRelease(Key::KEY_Left);

  // Q / E: rudder left / right (nose left / right), also springing back; the nose wheel with it.
  f.event_queue()->keyPress('e');
  frames(f, 5);
  EXPECT_GT(controls(f).rudder, 0.1);
  EXPECT_EQ(controls(f).steering, controls(f).rudder);
  f.event_queue()->keyRelease('e');
  frames(f, 10);
  EXPECT_DOUBLE_EQ(controls(f).rudder, trim.rudder);
  f.event_queue()->keyPress('Q');  // with shift: the same key
  frames(f, 5);
  EXPECT_LT(controls(f).rudder, -0.1);
  f.event_queue()->keyRelease('Q');
  frames(f, 20);
  EXPECT_DOUBLE_EQ(controls(f).rudder, trim.rudder);

  // Page Up / Page Down (and + / -): throttle up / down, within 0..1.
  const double throttle = controls(f).throttle;
  hold(f, Key::KEY_Page_Down, 5);
  EXPECT_LT(controls(f).throttle, throttle);
  hold(f, '+', 10);
  EXPECT_GT(controls(f).throttle, throttle);
  hold(f, Key::KEY_Page_Up, 30, 0.1);  // 3 s at 0.35 per second: full
  EXPECT_EQ(controls(f).throttle, 1.0);
  hold(f, '-', 30, 0.1);
  EXPECT_EQ(controls(f).throttle, 0.0);
  frames(f, 10);
  EXPECT_EQ(f.flight().outputs().controls.throttle, 0.0);  // what the flight model flies
}

// The F-16 of NASA's check cases in the viewer, flown from its DAVE-ML models (../shared): the
// keys move its pilot controls as for any aircraft, and those reach its own control law
// (tests/fdm/daveml_vehicle_test.cpp shows the surfaces answer); the law's stability
// augmentation, an LQR regulator about its design point (pitch 2.654 deg, 287.8 KEAS, wings
// level), pulls the attitude back there hands off and holds it against the stick. S turns the
// augmentation off, and then the stick pitches the bare airframe.
TEST(ViewerInput, TheF16sKeysMoveItsControlsAndItsLawHoldsItsDesignAttitude) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  auto v = open_viewer(R"({"north_m": -3000, "east_m": 0, "altitude_m": 3048, "heading_deg": 20, "airspeed_km_h": 620})",
                       {}, "nasa_f16_s119.json");
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const double design_pitch = 2.653813535191715 * kDeg;  // F16_control.dml, trimmedTheta
  const double start_off = std::abs(f.flight().outputs().euler.pitch - design_pitch);
  frames(f, 60);  // 2 s hands off
  EXPECT_LT(std::abs(f.flight().outputs().euler.pitch - design_pitch), std::max(start_off, 0.1 * kDeg));
  const fdm::Controls trim = controls(f);
  hold(f, Key::KEY_Down, 15);
  EXPECT_NEAR(f.flight().outputs().controls.elevator, trim.elevator + 0.25, 1e-9) << "stick back, as for any aircraft";
  tap(f, 'c');
  f.event_queue()->keyPress(Key::KEY_Right);
  frames(f, 15);
  EXPECT_NEAR(f.flight().outputs().controls.aileron, trim.aileron + 0.5, 1e-9);
  f.event_queue()->keyRelease(Key::KEY_Right);
  frames(f, 60);
  EXPECT_NEAR(f.flight().outputs().euler.roll, 0.0, 2 * kDeg) << "wings held level";
  EXPECT_NEAR(f.flight().outputs().euler.pitch, design_pitch, 1.5 * kDeg);

  // S: the augmentation off, the stick flies the bare airframe through the law's mixer.
  tap(f, 's');
  EXPECT_FALSE(f.flight().simulation().control_law_inputs().stability_augmentation);
  const double pitch = f.flight().outputs().euler.pitch;
  hold(f, Key::KEY_Down, 9);  // 0.3 s of stick back: 0.15 of aft stick, held
  frames(f, 30);
  EXPECT_GT(f.flight().outputs().euler.pitch, pitch + 3 * kDeg) << "stick back: the nose comes up";
  tap(f, 's');
  EXPECT_TRUE(f.flight().simulation().control_law_inputs().stability_augmentation);
  EXPECT_FALSE(f.flight().outputs().crashed);
}

TEST(ViewerInput, FlapsAndGearStepAndBrakesToggle) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  ASSERT_EQ(controls(f).flaps, 0.0);
  const double steps[] = {1.0 / 3, 2.0 / 3, 1.0, 1.0};  // a third each, stopping at full
  for (double expected : steps) {
    tap(f, ']');
    EXPECT_NEAR(controls(f).flaps, expected, 1e-12);
  }
  tap(f, '[');
  EXPECT_NEAR(controls(f).flaps, 2.0 / 3, 1e-12);
  frames(f, 150);  // 5 s: the flaps move at the actuator's rate towards two thirds of full
  const double flaps_full = f.flight().simulation().vehicle().surfaces.flaps_full;
  EXPECT_GT(f.flight().outputs().surfaces.flaps, 0.2 * flaps_full);

  const bool gear = controls(f).gear_down;
  tap(f, 'g');
  EXPECT_EQ(controls(f).gear_down, !gear);
  tap(f, 'G');
  EXPECT_EQ(controls(f).gear_down, gear);

  tap(f, 'b');
  EXPECT_EQ(controls(f).brake_left, 1.0);
  EXPECT_EQ(controls(f).brake_right, 1.0);
  frames(f, 2);
  EXPECT_EQ(f.flight().outputs().controls.brake_left, 1.0);
  tap(f, 'b');
  EXPECT_EQ(controls(f).brake_left, 0.0);
  EXPECT_EQ(controls(f).brake_right, 0.0);
}

TEST(ViewerInput, PauseFreezesTheSimulatedTime) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  frames(f, 3);
  tap(f, 'p');
  ASSERT_TRUE(f.flight().paused());
  const double t = f.flight().time();
  const Eigen::Vector3d position = f.flight().outputs().position_ned;
  frames(f, 5);
  EXPECT_EQ(f.flight().time(), t);
  EXPECT_EQ(f.flight().outputs().position_ned, position);
  tap(f, 'P');
  EXPECT_FALSE(f.flight().paused());
  frames(f, 5);
  // The unpausing tap flies both its frames.
  EXPECT_NEAR(f.flight().time(), t + 7 * kFrame_s, 2 * f.flight().step_size());
}

TEST(ViewerInput, ResetRestoresTheInitialState) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Outputs initial = f.flight().outputs();
  const fdm::Controls trim = controls(f);
  hold(f, Key::KEY_Down, 20);
  hold(f, Key::KEY_Page_Down, 20);
  tap(f, ']');
  frames(f, 60);
  ASSERT_GT((f.flight().outputs().position_ned - initial.position_ned).norm(), 100.0);
  tap(f, 'r');
  // The reset happens in the update of the tap's first frame, which then flies on, as does its
  // second: two frames from the start.
  const fdm::Outputs& o = f.flight().outputs();
  EXPECT_NEAR(o.time, initial.time + 2 * kFrame_s, f.flight().step_size());
  EXPECT_LT((o.position_ned - initial.position_ned).norm(), 6.0);  // 2/30 s at 69 m/s: 4.6 m
  EXPECT_NEAR(o.altitude, initial.altitude, 0.5);
  EXPECT_NEAR(o.airspeed, initial.airspeed, 0.2);
  EXPECT_NEAR(o.euler.pitch, initial.euler.pitch, 0.2 * kDeg);
  EXPECT_DOUBLE_EQ(controls(f).elevator, trim.elevator);
  EXPECT_DOUBLE_EQ(controls(f).throttle, trim.throttle);
  EXPECT_DOUBLE_EQ(controls(f).flaps, trim.flaps);
}

TEST(ViewerInput, ViewKeysSwitchBetweenTheFourViews) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  ASSERT_EQ(f.view(), ViewMode::kChase);
  const std::pair<int, ViewMode> keys[] = {
      {'2', ViewMode::kCockpit}, {'3', ViewMode::kTower}, {'4', ViewMode::kFree}, {'1', ViewMode::kChase}};
  for (const auto& [key, view] : keys) {
    tap(f, key);
    EXPECT_EQ(f.view(), view) << static_cast<char>(key);
  }
  const ViewMode cycle[] = {ViewMode::kCockpit, ViewMode::kTower, ViewMode::kFree, ViewMode::kChase};
  for (ViewMode view : cycle) {
    tap(f, 'v');
    EXPECT_EQ(f.view(), view);
  }
}

TEST(ViewerInput, AutopilotHudAndEscapeKeys) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  ASSERT_FALSE(f.flight().autopilot_engaged());  // the config has no autopilot section
  tap(f, 'a');
  EXPECT_TRUE(f.flight().autopilot_engaged());
  EXPECT_NE(f.flight().autopilot_summary().find("ALT"), std::string::npos);  // holds what it had
  tap(f, 'A');
  EXPECT_FALSE(f.flight().autopilot_engaged());

  ASSERT_TRUE(f.hud_visible());
  tap(f, 'h');
  EXPECT_FALSE(f.hud_visible());
  tap(f, 'h');
  EXPECT_TRUE(f.hud_visible());

  EXPECT_FALSE(f.done());
  tap(f, Key::KEY_Escape);
  EXPECT_TRUE(f.done());
}

// The PNG's signature and its IHDR size.
bool png_of_size(const fs::path& path, unsigned width, unsigned height) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto be32 = [&](int at) { return unsigned(head[at]) << 24 | unsigned(head[at + 1]) << 16 | unsigned(head[at + 2]) << 8 | head[at + 3]; };
  return in && std::equal(signature, signature + 8, head) && be32(16) == width && be32(20) == height;
}

std::vector<fs::path> pngs_in(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") found.push_back(e.path());
  return found;
}

TEST(ViewerInput, TheScreenshotKeyWritesThePictureAsPng) {
  auto v = open_viewer(kLevelStart);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  for (const auto& e : pngs_in(test_dir())) fs::remove(e);
  tap(f, 'k');
  std::vector<fs::path> written = pngs_in(test_dir());
  ASSERT_EQ(written.size(), 1u);
  EXPECT_TRUE(png_of_size(written[0], 640, 360)) << written[0];
  const auto image = read_png(written[0].string());
  ASSERT_TRUE(image);
  EXPECT_GT(region_stats(*image, Region{0.0, 0.0, 1.0, 0.3}).mean.z(), 0.5f);  // the sky, not a black frame
  tap(f, Key::KEY_F12);
  EXPECT_EQ(pngs_in(test_dir()).size(), 2u);
}

// The HUD's alert text (runtime/scene/hud.cpp kAlert) in the band where messages are drawn.
// Alert-coloured pixels in the banner's band across mid-screen; and, when `above` is given, in
// the band of the readout blocks above it, which the banner must leave readable.
int alert_pixels(FlightViewer& f, const std::string& name, int* above = nullptr) {
  const fs::path path = test_dir() / name;
  EXPECT_TRUE(f.screenshot(path).ok());
  const auto image = read_png(path.string());
  if (!image) return -1;
  const auto alert = near_color(osg::Vec3(1.0f, 0.25f, 0.15f), 0.12f);
  if (above) *above = count_pixels(*image, Region{0.0, 0.0, 1.0, 0.42}, alert);
  return count_pixels(*image, Region{0.1, 0.42, 0.9, 0.58}, alert);
}

TEST(ViewerInput, ACrashIntoTheGroundIsShownAndTheResetKeyClearsIt) {
  // 150 m above the hillside at 41.8 N 123.4 E, diving at 30 degrees: some 35 m/s of sink,
  // in the ground in about 4 s.
  const double ground = hill_height_m(123.4, 41.8);
  const std::string dive = R"({"latitude_deg": 41.8, "longitude_deg": 123.4, "altitude_m": )" + std::to_string(ground + 150) +
                           R"(, "heading_deg": 90, "airspeed_km_h": 250, "trim": "none", "pitch_deg": -30, "throttle": 0.6})";
  auto v = open_viewer(dive);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  EXPECT_EQ(alert_pixels(f, "before.png"), 0);
  for (int i = 0; i < 30 * 20 && !f.flight().crashed(); ++i) f.frame(kFrame_s);
  ASSERT_TRUE(f.flight().crashed());
  EXPECT_LT(f.flight().time(), 10.0);
  // Ground contact (a touchdown far beyond the gear's sink rate, or the airframe into the
  // hillside), not a structural limit in the air.
  const fdm::Outputs& crash = f.flight().outputs();
  EXPECT_TRUE(crash.crash_reason == fdm::CrashReason::kHardLanding || crash.crash_reason == fdm::CrashReason::kTerrainImpact ||
              crash.crash_reason == fdm::CrashReason::kStructureContact || crash.crash_reason == fdm::CrashReason::kGearBottomed)
      << crash.crash_detail;
  ASSERT_TRUE(crash.height_agl.has_value());
  EXPECT_LT(*crash.height_agl, 10.0) << crash.crash_detail;
  const Eigen::Vector3d wreck = f.flight().outputs().position_ned;
  frames(f, 10);
  EXPECT_EQ(f.flight().outputs().position_ned, wreck);  // the wreck stays put
  int over_readouts = -1;
  EXPECT_GT(alert_pixels(f, "crashed.png", &over_readouts), 150);  // "CRASH: ... press R to reset"
  EXPECT_EQ(over_readouts, 0) << "the banner covers the readouts at the top";

  tap(f, 'r');
  EXPECT_FALSE(f.flight().crashed());
  EXPECT_LT(f.flight().time(), 3 * kFrame_s);
  EXPECT_NEAR(f.flight().outputs().altitude, ground + 150, 5.0);
  EXPECT_EQ(alert_pixels(f, "reset.png"), 0);
}

TEST(ViewerInput, AMissingJoystickIsOneWarningAndTheKeyboardFlies) {
  app::ViewerOptions options;
  options.joystick_asked_for = true;
  options.joystick_device = (test_dir() / "js-absent").string();
  auto v = open_viewer(kLevelStart, options);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  EXPECT_FALSE(f.joystick_connected());
  ASSERT_EQ(v->warnings.size(), 1u);
  EXPECT_NE(v->warnings[0].find("joystick " + options.joystick_device + ": No such file or directory"), std::string::npos)
      << v->warnings[0];
  const double elevator = controls(f).elevator;
  hold(f, Key::KEY_Down, 10);
  EXPECT_GT(controls(f).elevator, elevator);
}

TEST(ViewerInput, AnUnpluggedJoystickIsOneWarningAndTheKeyboardFliesOn) {
  const fs::path fifo = test_dir() / "js0";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  app::ViewerOptions options;
  options.joystick_asked_for = true;
  options.joystick_device = fifo.string();
  auto config = flight::load_app_config(write_config(kLevelStart));
  ASSERT_TRUE(config.ok());
  // The viewer opens the FIFO for reading first; then the stick (the writer) can connect. So
  // open_viewer's settling runs with the stick connected, the viewer is made here in two steps.
  std::vector<std::string> warnings;
  options.warn = [&](const std::string& line) { warnings.push_back(line); };
  options.screenshot_folder = test_dir();
  auto viewer = FlightViewer::create(*config, options);
  ASSERT_TRUE(viewer.ok()) << viewer.error();
  FlightViewer& f = **viewer;
  const int stick = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  ASSERT_GE(stick, 0);
  ASSERT_TRUE(f.joystick_connected());
  const JsEvent back{0, 32767, 0x02, 1};  // axis 1 (elevator) full stick back
  ASSERT_EQ(::write(stick, &back, sizeof back), static_cast<ssize_t>(sizeof back));
  frames(f, 2);
  EXPECT_DOUBLE_EQ(controls(f).elevator, 1.0);
  ::close(stick);  // unplugged
  frames(f, 2);
  EXPECT_FALSE(f.joystick_connected());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("is gone"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("flying with the keyboard"), std::string::npos) << warnings[0];
  hold(f, Key::KEY_Up, 10);
  EXPECT_LT(controls(f).elevator, 1.0);  // the keyboard moves the stick from where it was left
  frames(f, 5);
  EXPECT_EQ(warnings.size(), 1u);  // said once
}

// The paper's trim, 250 km/h at 3000 m, over the hills: far above them, no wind, no turbulence.
const char* kPapersTrim = R"({"north_m": -3000, "east_m": 0, "altitude_m": 3000, "heading_deg": 20, "airspeed_km_h": 250})";

struct Excursion {
  double roll_rad = 0;      // the largest |roll|
  double altitude_m = 0;    // the largest |altitude - reference|
};

// `seconds` of the viewer's own frame loop, 0.1 s of flight a frame, nobody touching anything:
// how far the aircraft strays from wings level and from `altitude_m`.
Excursion fly_hands_off(FlightViewer& f, double seconds, double altitude_m) {
  Excursion e;
  for (int i = 0; i < static_cast<int>(seconds * 10); ++i) {
    f.frame(0.1);
    const fdm::Outputs& o = f.flight().outputs();
    e.roll_rad = std::max(e.roll_rad, std::abs(o.euler.roll));
    e.altitude_m = std::max(e.altitude_m, std::abs(o.altitude - altitude_m));
  }
  return e;
}

// The flight model alone holds the paper's trim for a minute (fvss-fly fdm --trim 250,3000);
// the viewer's control path must not lose it: no key, no stick, the autopilot off.
TEST(ViewerTrim, HandsOffTheTrimmedAircraftHoldsWingsLevelAndAltitudeForAMinute) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  ASSERT_FALSE(f.flight().autopilot_engaged());
  const fdm::Controls trim = controls(f);
  ASSERT_NE(trim.aileron, 0.0) << "the trim needs aileron (propeller torque): the test must see it kept";
  const Excursion e = fly_hands_off(f, 60, 3000);
  EXPECT_LT(e.roll_rad, 1 * kDeg);
  EXPECT_LT(e.altitude_m, 10.0);
  EXPECT_DOUBLE_EQ(controls(f).aileron, trim.aileron);
  EXPECT_DOUBLE_EQ(controls(f).elevator, trim.elevator);
  EXPECT_DOUBLE_EQ(controls(f).rudder, trim.rudder);
  EXPECT_DOUBLE_EQ(controls(f).throttle, trim.throttle);
}

TEST(ViewerTrim, LettingGoOfTheAutopilotLeavesTheAircraftTrimmed) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  tap(f, 'a');
  ASSERT_TRUE(f.flight().autopilot_engaged());
  fly_hands_off(f, 30, 3000);
  const fdm::Controls applied = f.flight().outputs().controls;  // what the autopilot flies
  tap(f, 'a');
  ASSERT_FALSE(f.flight().autopilot_engaged());
  EXPECT_NEAR(controls(f).elevator, applied.elevator, 0.01);
  EXPECT_NEAR(controls(f).aileron, applied.aileron, 0.01);
  EXPECT_NEAR(controls(f).throttle, applied.throttle, 0.01);
  const Excursion e = fly_hands_off(f, 30, f.flight().outputs().altitude);
  EXPECT_LT(e.roll_rad, 1 * kDeg);
  EXPECT_LT(e.altitude_m, 10.0);
}

TEST(ViewerTrim, ARollInputAndItsReleaseReturnTheAileronToItsTrim) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Controls trim = controls(f);
  hold(f, Key::KEY_Left, 10);
  frames(f, 30);
  EXPECT_DOUBLE_EQ(controls(f).aileron, trim.aileron) << "the trim, not zero";

  // , / . and Z / X move the aileron and rudder trims, a tenth of the travel a second; a trim
  // does not spring back.
  hold(f, ',', 10, 0.1);
  EXPECT_NEAR(controls(f).aileron, trim.aileron - flight::kTrimRatePerSecond, 1e-9);
  hold(f, 'x', 10, 0.1);
  EXPECT_NEAR(controls(f).rudder, trim.rudder + flight::kTrimRatePerSecond, 1e-9);
  frames(f, 20);
  EXPECT_NEAR(controls(f).aileron, trim.aileron - flight::kTrimRatePerSecond, 1e-9);
  EXPECT_NEAR(controls(f).rudder, trim.rudder + flight::kTrimRatePerSecond, 1e-9);
}

TEST(ViewerTrim, ElevatorTrimKeysChangeTheTrimmedPitch) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Controls trim = controls(f);
  const double pitch_trimmed = f.flight().outputs().euler.pitch;
  hold(f, Key::KEY_End, 20, 0.1);  // End: nose up, 2 s
  EXPECT_NEAR(controls(f).elevator, trim.elevator + 2 * flight::kTrimRatePerSecond, 1e-9);
  frames(f, 60);  // 2 s hands off
  EXPECT_NEAR(controls(f).elevator, trim.elevator + 2 * flight::kTrimRatePerSecond, 1e-9) << "the trim stays";
  EXPECT_GT(f.flight().outputs().euler.pitch, pitch_trimmed + 1 * kDeg) << "trimmed nose up";
  hold(f, Key::KEY_Home, 20, 0.1);  // Home: nose down, back where it was
  EXPECT_NEAR(controls(f).elevator, trim.elevator, 1e-9);
}

TEST(ViewerTrim, TrimToCurrentAfterAClimbInputHoldsTheNewAttitude) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Controls trim = controls(f);
  const double pitch_trimmed = f.flight().outputs().euler.pitch;
  hold(f, Key::KEY_Down, 8);  // stick back (the elevator stays where it is left)
  const double held = controls(f).elevator;
  ASSERT_GT(held, trim.elevator + 0.1);
  tap(f, 't');  // trim to current: the stick centred on a trim where it was
  const double trimmed = controls(f).elevator;
  EXPECT_EQ(trimmed, held) << "the held input is now the trim";
  frames(f, 90);  // 3 s hands off
  EXPECT_EQ(controls(f).elevator, trimmed) << "no spring back to the old trim";
  EXPECT_GT(f.flight().outputs().euler.pitch, pitch_trimmed + 2 * kDeg) << "still nose up, climbing";
  EXPECT_GT(f.flight().outputs().vertical_speed, 1.0);
  tap(f, 'c');  // centring the stick centres it on the new trim
  EXPECT_EQ(controls(f).elevator, trimmed);
}

// R restores the trimmed initial state: the trims too.
TEST(ViewerTrim, ResetRestoresTheInitialTrim) {
  auto v = open_viewer(kPapersTrim);
  ASSERT_TRUE(v);
  FlightViewer& f = *v->viewer;
  const fdm::Controls trim = controls(f);
  hold(f, Key::KEY_End, 10, 0.1);
  hold(f, 'z', 10, 0.1);
  ASSERT_NE(controls(f).elevator, trim.elevator);
  tap(f, 'r');
  EXPECT_DOUBLE_EQ(controls(f).elevator, trim.elevator);
  EXPECT_DOUBLE_EQ(controls(f).rudder, trim.rudder);
  EXPECT_DOUBLE_EQ(controls(f).aileron, trim.aileron);
}

}  // namespace
}  // namespace fvss::test
