// fvss-fly end to end, under the test's private Xvfb, over a small database the test builds from
// a synthetic DEM: the chase and cockpit screenshots show
// terrain, sky and the flight information; a scripted flight keeps to its route and above the
// ground; a corrupt tile does not stop the flight; a bad config, a missing database and a
// missing aircraft are one clear error line each; a configured aircraft model is drawn in the
// chase view and hidden in the cockpit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "formats/database.h"
#include "formats/tile_key.h"
#include "tests/app/image_regions.h"
#include "tests/support/hills_grid.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;

// The hills grid at 3 arc-second posts, 16.6 x 16.7 km.
fs::path write_hills(const fs::path& dir) { return write_hills_grid(dir, {241, 181, 123.3, 41.75}); }

// Each test builds its own (ctest runs every test in its own process, in parallel): 1 s.
const fs::path& database() {
  static const fs::path db = [] {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = scratch_dir("fly_database_" + test);
    const auto r = run_process(FVSS_DB_EXE, {"build", write_hills(dir).string(), "--source-crs", "EPSG:4326",
                                             "--spacing", "40", "-o", (dir / "hills").string(), "-q"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir / "hills";
  }();
  return db;
}

std::string vehicle() { return std::string(FVSS_SOURCE_DIR) + "/data/aircraft/kitty_hawk_500.json"; }

// A config over the test database; `extra` is spliced in as further top-level members.
fs::path write_config(const fs::path& dir, const std::string& initial, const std::string& extra,
                      const fs::path& db, int width = 800, int height = 450) {
  const fs::path path = dir / "flight.json";
  std::ofstream(path) << R"({"format": "fvss-app-1", "database": ")" << db.string() << R"(",
    "aircraft": {"vehicle": ")" << vehicle() << R"("},
    "initial": )" << initial << R"(,
    "window": {"width_px": )" << width << R"(, "height_px": )" << height << R"(},
    "weather": {"visibility_m": 30000, "time": "2024-06-21T10:30:00+08:00"})"
                      << (extra.empty() ? "" : ", " + extra) << "}\n";
  return path;
}

const char* kLevelStart = R"({"north_m": -3000, "east_m": 0, "altitude_m": 1200, "heading_deg": 20, "airspeed_km_h": 250})";

std::vector<std::vector<double>> read_csv(const fs::path& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) row.push_back(std::strtod(c.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The sky dome's zenith-to-horizon gradient and the day's blue: bright, blue at least as much as red.
void expect_sky(const osg::Image& image, const Region& r, const char* view) {
  const RegionStats s = region_stats(image, r);
  EXPECT_GT(s.mean.z(), s.mean.x() + 0.05f) << view << ": sky region not blue";
  EXPECT_GT(s.mean.length(), 0.8f) << view << ": sky region not bright";
}

// Terrain: unlike the sky (its colour is the tint of the heights, shaded by the sun), and not flat.
void expect_terrain(const osg::Image& image, const Region& terrain, const Region& sky, const char* view) {
  const RegionStats t = region_stats(image, terrain), s = region_stats(image, sky);
  EXPECT_GT((t.mean - s.mean).length(), 0.15f) << view << ": terrain region looks like the sky";
  EXPECT_LT(t.mean.z(), t.mean.y() + 0.02f) << view << ": terrain region is sky-blue";
  EXPECT_GT(t.luminance_sd, 0.005) << view << ": terrain region is uniform";
}

// Flight information: the green text of the readouts top left, the attitude indicator's blue
// and brown halves (the second dial of the instrument row).
void expect_flight_information(const osg::Image& image, const Region& instruments, const char* view) {
  const auto text_green = [](const osg::Vec3& c) { return c.y() > 0.8f && c.x() < 0.75f && c.z() < 0.75f; };
  EXPECT_GT(count_pixels(image, Region{0.0, 0.0, 0.3, 0.3}, text_green), 300) << view << ": no readouts";
  EXPECT_GT(count_pixels(image, instruments, near_color(osg::Vec3(0.48f, 0.30f, 0.13f), 0.06f)), 300)
      << view << ": no attitude indicator ground";
  EXPECT_GT(count_pixels(image, instruments, near_color(osg::Vec3(0.16f, 0.45f, 0.80f), 0.06f)), 300)
      << view << ": no attitude indicator sky";
}

TEST(Fly, ChaseAndCockpitScreenshotsShowTerrainSkyAndFlightInformation) {
  const fs::path dir = scratch_dir("fly_screenshots");
  const fs::path config = write_config(dir, kLevelStart, "", database());
  const fs::path shot = dir / "flight.png", csv = dir / "flight.csv";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--screenshot", shot.string(), "--screenshot-views",
                                            "chase,cockpit", "--after", "3", "--csv", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");

  const osg::ref_ptr<osg::Image> chase = read_png((dir / "flight-chase.png").string());
  ASSERT_TRUE(chase) << "no chase screenshot";
  EXPECT_EQ(chase->s(), 800);
  EXPECT_EQ(chase->t(), 450);
  const Region chase_sky{0.36, 0.03, 0.62, 0.15};
  expect_sky(*chase, chase_sky, "chase");
  expect_terrain(*chase, Region{0.30, 0.58, 0.70, 0.74}, chase_sky, "chase");
  expect_flight_information(*chase, Region{0.0, 0.79, 1.0, 1.0}, "chase");

  const osg::ref_ptr<osg::Image> cockpit = read_png((dir / "flight-cockpit.png").string());
  ASSERT_TRUE(cockpit) << "no cockpit screenshot";
  const Region cockpit_sky{0.36, 0.08, 0.62, 0.25};
  expect_sky(*cockpit, cockpit_sky, "cockpit");
  expect_terrain(*cockpit, Region{0.30, 0.50, 0.70, 0.57}, cockpit_sky, "cockpit");
  expect_flight_information(*cockpit, Region{0.0, 0.70, 1.0, 1.0}, "cockpit");
  // The instrument panel's grey face fills much of the bottom, the canopy bow the top.
  const auto panel = near_color(osg::Vec3(0.15f, 0.155f, 0.165f), 0.03f);
  EXPECT_GT(count_pixels(*cockpit, Region{0.0, 0.72, 1.0, 1.0}, panel), 0.25 * 800 * 450 * 0.28);
  EXPECT_LT(count_pixels(*chase, Region{0.0, 0.72, 1.0, 1.0}, panel), 0.05 * 800 * 450 * 0.28);

  // The flight's CSV covers the 3 s flown, one row per 1/120 s step, level at 1200 m.
  std::vector<std::string> header;
  const auto rows = read_csv(csv, header);
  ASSERT_GE(rows.size(), 360u);
  EXPECT_NEAR(rows.back()[column(header, "time_s")], 3.0, 1.0 / 120 + 1e-9);
  EXPECT_NEAR(rows.back()[column(header, "altitude_m")], 1200, 20);
  EXPECT_NEAR(rows.back()[column(header, "airspeed_km_h")], 250, 5);
}

TEST(Fly, ScriptedRouteIsFlownAboveTheTerrain) {
  const fs::path dir = scratch_dir("fly_route");
  // Low over the hills (the highest 890 m), three legs with two turns of 90 degrees or more.
  const std::string route = R"("autopilot": {"engaged": true, "route": [
      {"north_m": 3000, "east_m": -3000, "altitude_m": 1150, "airspeed_km_h": 250},
      {"north_m": 3000, "east_m": 4000, "altitude_m": 1250},
      {"north_m": -4000, "east_m": 4000, "altitude_m": 1150}]})";
  const fs::path config = write_config(
      dir, R"({"north_m": -4000, "east_m": -3000, "altitude_m": 1150, "heading_deg": 0, "airspeed_km_h": 250})", route,
      database(), 320, 180);
  const fs::path csv = dir / "route.csv";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--after", "330", "--frame-step", "0.25", "--csv", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> header;
  const auto rows = read_csv(csv, header);
  ASSERT_GT(rows.size(), 330u * 120);
  const int north = column(header, "north_m"), east = column(header, "east_m"), agl = column(header, "height_agl_m");
  const int crashed = column(header, "crashed"), waypoint = column(header, "waypoint"), xtk = column(header, "cross_track_m");
  const double waypoints[3][2] = {{3000, -3000}, {3000, 4000}, {-4000, 4000}};
  double closest[3] = {1e9, 1e9, 1e9};
  int known_agl = 0, last_waypoint = 0;
  std::vector<double> leg_errors;
  for (const auto& row : rows) {
    EXPECT_EQ(row[crashed], 0);
    if (!std::isnan(row[agl])) {
      ++known_agl;
      // Never below the terrain: the lowest leg clears the highest hill by 260 m; the
      // autopilot's altitude excursions in the turns stay within half of that.
      ASSERT_GT(row[agl], 0) << "t = " << row[0];
      EXPECT_GT(row[column(header, "altitude_m")], kHighestHill_m + 130) << "t = " << row[0];
    }
    for (int w = 0; w < 3; ++w)
      closest[w] = std::min(closest[w], std::hypot(row[north] - waypoints[w][0], row[east] - waypoints[w][1]));
    last_waypoint = std::max(last_waypoint, static_cast<int>(row[waypoint]));
    if (row[0] > 20) leg_errors.push_back(std::abs(row[xtk]));
  }
  EXPECT_GT(known_agl, static_cast<int>(rows.size() * 0.9)) << "the terrain under the aircraft was not loaded";
  // Each waypoint is passed within the autopilot's capture radius (250 m, vehicle.h) plus the
  // turn's overshoot at 250 km/h and 25 degrees of bank (radius ~ 1.1 km; the autopilot turns early).
  for (int w = 0; w < 3; ++w) EXPECT_LT(closest[w], 600) << "waypoint " << w;
  EXPECT_EQ(last_waypoint, 2);
  // On the legs the track holds the line: the median cross-track error is tens of metres.
  std::nth_element(leg_errors.begin(), leg_errors.begin() + leg_errors.size() / 2, leg_errors.end());
  EXPECT_LT(leg_errors[leg_errors.size() / 2], 60);
}

TEST(Fly, ACorruptTileIsReportedAndTheFlightContinues) {
  const fs::path dir = scratch_dir("fly_corrupt");
  const fs::path db = dir / "db";
  fs::copy(database(), db, fs::copy_options::recursive);
  // Damage the finest tile under the start (its level is needed at once): bytes in its middle.
  auto opened = formats::Database::open(db);
  ASSERT_TRUE(opened) << opened.error();
  const formats::Manifest& m = opened->manifest();
  const double half = m.root_size_m / 2;  // the start (north -3000, east 0) in level 1's grid
  const formats::TileKey key{1, static_cast<std::uint32_t>((0 - m.root_origin_x_m) / half),
                             static_cast<std::uint32_t>((-3000 - m.root_origin_y_m) / half)};
  const fs::path victim = db / formats::tile_path(key);
  ASSERT_TRUE(fs::exists(victim)) << victim;
  {
    std::fstream f(victim, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(victim) / 2));
    f.write("\xde\xad\xbe\xef\xde\xad\xbe\xef", 8);
  }
  const fs::path config = write_config(dir, kLevelStart, "", db);
  const fs::path csv = dir / "flight.csv", shot = dir / "shot.png";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--screenshot", shot.string(), "--after", "5", "--csv", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(formats::tile_path(key)), std::string::npos) << "the warning names the tile: " << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << "reported once: " << r.err;
  EXPECT_TRUE(fs::exists(shot));
  std::vector<std::string> header;
  const auto rows = read_csv(csv, header);
  EXPECT_NEAR(rows.back()[0], 5.0, 0.01);
  EXPECT_EQ(rows.back()[column(header, "crashed")], 0);
}

// Faults injected into the viewer's tile reads (fvss-fly --inject-faults, the loader the
// viewer's pager threads use): the start's finest tile always fails to read, its neighbour's
// first read stalls 6 s (a slow read is one over 5 s), the root is rewritten on disk after its first read. The flight goes on,
// each fault that shows is one line naming its tile (the stall with its duration), and the
// picture has terrain: the failed tile's parent is drawn in its place.
TEST(Fly, InjectedFaultsInTheViewersReadsAreReportedOnceAndTheFlightContinues) {
  const fs::path dir = scratch_dir("fly_faults");
  auto opened = formats::Database::open(database());
  ASSERT_TRUE(opened) << opened.error();
  const formats::Manifest& m = opened->manifest();
  const double half = m.root_size_m / 2;  // the start (north -3000, east 0) in level 1's grid
  const formats::TileKey failing{1, static_cast<std::uint32_t>((0 - m.root_origin_x_m) / half),
                                 static_cast<std::uint32_t>((-3000 - m.root_origin_y_m) / half)};
  const formats::TileKey stalling{1, failing.x ^ 1u, failing.y};
  const auto spec = [](const char* kind, const formats::TileKey& k) {
    return std::string(kind) + ":" + std::to_string(k.level) + "/" + std::to_string(k.x) + "/" + std::to_string(k.y);
  };
  const std::string faults = spec("fail", failing) + "," + spec("stall", stalling) + ":6," + spec("change", {0, 0, 0});
  const fs::path config = write_config(dir, kLevelStart, "", database());
  const fs::path csv = dir / "flight.csv", shot = dir / "shot.png";
  const auto r = run_process(FVSS_FLY_EXE, {config.string(), "--screenshot", shot.string(), "--after", "6", "--csv",
                                            csv.string(), "--inject-faults", faults});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, formats::tile_path(failing) + ": read failed (injected I/O error)"), 1u) << r.err;
  EXPECT_EQ(count_of(r.err, formats::tile_path(stalling) + ": reading it took 6."), 1u) << r.err;
  EXPECT_EQ(count_lines(r.err), 2) << "each fault once, the root's rewrite unseen (never read again): " << r.err;
  const osg::ref_ptr<osg::Image> image = read_png(shot.string());
  ASSERT_TRUE(image) << "no screenshot";
  const Region sky{0.36, 0.03, 0.62, 0.15};
  expect_sky(*image, sky, "faults");
  expect_terrain(*image, Region{0.30, 0.58, 0.70, 0.74}, sky, "faults");
  std::vector<std::string> header;
  const auto rows = read_csv(csv, header);
  ASSERT_FALSE(rows.empty());
  EXPECT_NEAR(rows.back()[0], 6.0, 0.01);
  EXPECT_EQ(rows.back()[column(header, "crashed")], 0);
}

// The default Kitty Hawk 500 as a model file, made by fvss-db once per test process.
const fs::path& aircraft_model() {
  static const fs::path model = [] {
    const fs::path path = scratch_dir("fly_model") / "kitty_hawk_500.fvm";
    const auto r = run_process(FVSS_DB_EXE, {"model", "--default-aircraft", path.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return path;
  }();
  return model;
}

fs::path config_with_model(const fs::path& dir, const std::string& model) {
  fs::path config = write_config(dir, kLevelStart, "", database());
  std::stringstream text;
  text << std::ifstream(config).rdbuf();
  std::string s = text.str();
  const std::string vehicle_field = "\"vehicle\": \"" + vehicle() + "\"";
  s.replace(s.find(vehicle_field), vehicle_field.size(), vehicle_field + ", \"model\": \"" + model + "\"");
  std::ofstream(config) << s;
  return config;
}

// Pixels of the region where two pictures differ clearly (more than 0.2 in some channel).
int differing_pixels(const osg::Image& a, const osg::Image& b, const Region& r) {
  int n = 0;
  const int x0 = static_cast<int>(r.x0 * a.s()), x1 = static_cast<int>(r.x1 * a.s());
  const int y0 = static_cast<int>(r.y0 * a.t()), y1 = static_cast<int>(r.y1 * a.t());
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const osg::Vec4 p = a.getColor(x, a.t() - 1 - y), q = b.getColor(x, b.t() - 1 - y);
      n += std::abs(p.r() - q.r()) > 0.2f || std::abs(p.g() - q.g()) > 0.2f || std::abs(p.b() - q.b()) > 0.2f;
    }
  return n;
}

TEST(Fly, TheConfiguredAircraftModelIsDrawnInTheChaseViewAndHiddenInTheCockpit) {
  const fs::path dir = scratch_dir("fly_model_views");
  const fs::path with = dir / "with.png", without = dir / "without.png";
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  const auto a = run_process(FVSS_FLY_EXE, {config_with_model(dir / "a", aircraft_model().string()).string(), "--screenshot",
                                            with.string(), "--screenshot-views", "chase,cockpit", "--after", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_process(FVSS_FLY_EXE, {write_config(dir / "b", kLevelStart, "", database()).string(), "--screenshot",
                                            without.string(), "--screenshot-views", "chase,cockpit", "--after", "2"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto chase_with = read_png((dir / "with-chase.png").string()), chase_without = read_png((dir / "without-chase.png").string());
  const auto cockpit_with = read_png((dir / "with-cockpit.png").string());
  const auto cockpit_without = read_png((dir / "without-cockpit.png").string());
  ASSERT_TRUE(chase_with && chase_without && cockpit_with && cockpit_without);
  // From 22 m behind, the 10 m span covers about a third of the 80-degree-wide picture around
  // its centre: thousands of pixels there change; the two flights are otherwise the same
  // deterministic flight, so away from the aircraft (the sky top right) nothing does.
  const Region centre{0.30, 0.35, 0.70, 0.70};
  EXPECT_GT(differing_pixels(*chase_with, *chase_without, centre), 3000);
  EXPECT_LT(differing_pixels(*chase_with, *chase_without, Region{0.75, 0.20, 1.0, 0.40}), 20);
  // From the pilot's seat the aircraft is not drawn (the cockpit frame stands for it): the
  // pictures agree but for the system readouts top right (frame time and memory differ).
  EXPECT_LT(differing_pixels(*cockpit_with, *cockpit_without, Region{0.0, 0.0, 0.62, 1.0}), 20);
  EXPECT_LT(differing_pixels(*cockpit_with, *cockpit_without, Region{0.62, 0.20, 1.0, 1.0}), 20);
}

struct ErrorCase {
  const char* name;
  std::string config_text;  // empty: the config path itself is missing
  std::string expected;     // part of the error line
};

void expect_one_error_line(const ProcessResult& r, const std::string& expected) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fvss-fly: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
}

TEST(Fly, BadConfigIsOneErrorNamingTheField) {
  const fs::path dir = scratch_dir("fly_bad_config");
  const fs::path config = write_config(dir, R"({"north_m": 0, "east_m": 0, "altitude_m": 1000, "airspeed_km_h": 250, "headin_deg": 3})",
                                       "", database());
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config.string()}), "flight.json: unknown field initial.headin_deg");
}

TEST(Fly, MissingDatabaseIsOneClearError) {
  const fs::path dir = scratch_dir("fly_missing_db");
  const fs::path config = write_config(dir, kLevelStart, "", dir / "no-such-db");
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config.string()}), (dir / "no-such-db").string());
}

TEST(Fly, MissingAircraftIsOneClearError) {
  const fs::path dir = scratch_dir("fly_missing_aircraft");
  fs::path config = write_config(dir, kLevelStart, "", database());
  std::stringstream text;
  text << std::ifstream(config).rdbuf();
  std::string s = text.str();
  s.replace(s.find(vehicle()), vehicle().size(), (dir / "no-such-plane.json").string());
  std::ofstream(config) << s;
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config.string()}), "no-such-plane.json");
}

TEST(Fly, StartFarOutsideTheDatabaseIsOneClearError) {
  const fs::path dir = scratch_dir("fly_far_start");
  const fs::path config = write_config(dir, R"({"latitude_deg": 30, "longitude_deg": 110, "altitude_m": 1000, "airspeed_km_h": 250})",
                                       "", database());
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config.string()}), "initial");
}

TEST(Fly, UnknownScreenshotViewIsOneClearError) {
  const fs::path dir = scratch_dir("fly_bad_view");
  const fs::path config = write_config(dir, kLevelStart, "", database());
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config.string(), "--screenshot", (dir / "x.png").string(),
                                                   "--screenshot-views", "chase,wing"}),
                        "'wing' is not a view");
}

TEST(Fly, AModelFileThatIsNotAModelIsOneClearError) {
  const fs::path dir = scratch_dir("fly_bad_model");
  const fs::path bad = dir / "plane.fvm";
  std::ofstream(bad) << "not a model";
  expect_one_error_line(run_process(FVSS_FLY_EXE, {config_with_model(dir, bad.string()).string()}), "aircraft.model");
}

}  // namespace
}  // namespace fvss::test
