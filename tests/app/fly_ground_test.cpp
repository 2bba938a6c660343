// What the ground looks like from the paper's altitude: over a flat plain (the Liao plain's
// case, where height tint and hillshade give nothing to see), the chase and cockpit views at
// 3000 m show ground detail - field strips, tree rows, roads - fading into the haze, not a
// featureless green band; and the haze is lighter looking down from altitude than along the
// ground at the same distance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>

#include "tests/app/image_regions.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {
namespace {

namespace fs = std::filesystem;

// A plain near Shenyang (ESRI ASCII grid, 3 arc-second posts, 16.6 x 16.7 km) at 60 m with
// swells of a few metres: relief too low to shade.
fs::path write_plain(const fs::path& dir) {
  constexpr int kColumns = 241, kRows = 181;
  constexpr double kCell = 1.0 / 1200, kWest = 123.3, kSouth = 41.75;
  const fs::path path = dir / "plain.asc";
  std::ofstream out(path);
  out << "ncols " << kColumns << "\nnrows " << kRows << "\nxllcorner " << kWest << "\nyllcorner " << kSouth
      << "\ncellsize " << std::setprecision(12) << kCell << "\nNODATA_value -9999\n" << std::fixed << std::setprecision(1);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kColumns; ++c) out << (c ? " " : "") << 60 + 3 * std::sin(c / 23.0) * std::cos(r / 31.0);
    out << "\n";
  }
  return path;
}

fs::path write_config(const fs::path& dir, const fs::path& db) {
  const fs::path path = dir / "plain.json";
  std::ofstream(path) << R"({"format": "fvss-app-1", "database": ")" << db.string() << R"(",
    "aircraft": {"vehicle": ")" << FVSS_SOURCE_DIR << R"(/data/aircraft/kitty_hawk_500.json"},
    "initial": {"north_m": -7000, "east_m": 0, "altitude_m": 3000, "heading_deg": 0, "airspeed_km_h": 250},
    "window": {"width_px": 800, "height_px": 450},
    "weather": {"visibility_m": 30000, "time": "2024-06-21T10:30:00+08:00"}})";
  return path;
}

// Ground detail (image_regions.h fine_detail) a textured plain must show. Measured on this test
// (chase left, right, cockpit): the viewer before the field pattern drew the plain as a smooth
// hazy green, 0.0020 / 0.0020 / 0.0034; with it 0.0090 / 0.0096 / 0.0095. The threshold is 1.5x
// the featureless maximum and 1.8x under the patterned minimum.
constexpr double kMinGroundDetail = 0.005;

TEST(FlyGround, APlainSeenFrom3000mShowsFieldsFadingIntoTheHaze) {
  const fs::path dir = scratch_dir("fly_plain");
  const auto built = run_process(FVSS_DB_EXE, {"build", write_plain(dir).string(), "--source-crs", "EPSG:4326",
                                               "--spacing", "40", "-o", (dir / "plain").string(), "-q"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const fs::path shot = dir / "plain.png";
  const auto r = run_process(FVSS_FLY_EXE, {write_config(dir, dir / "plain").string(), "--screenshot", shot.string(),
                                            "--screenshot-views", "chase,cockpit", "--after", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const osg::ref_ptr<osg::Image> chase = read_png((dir / "plain-chase.png").string());
  const osg::ref_ptr<osg::Image> cockpit = read_png((dir / "plain-cockpit.png").string());
  ASSERT_TRUE(chase && cockpit);

  // Either side of the aircraft, below the horizon and above the instrument panel; the cockpit
  // view's ground between the canopy frame and the glare shield.
  const Region chase_left{0.05, 0.50, 0.30, 0.76}, chase_right{0.70, 0.50, 0.95, 0.76};
  const Region cockpit_ground{0.25, 0.55, 0.75, 0.59};
  EXPECT_GT(fine_detail(*chase, chase_left), kMinGroundDetail) << "chase: no ground detail left of the aircraft";
  EXPECT_GT(fine_detail(*chase, chase_right), kMinGroundDetail) << "chase: no ground detail right of the aircraft";
  EXPECT_GT(fine_detail(*cockpit, cockpit_ground), kMinGroundDetail) << "cockpit: no ground detail";

  // The haze: the near ground (bottom of the chase view's ground, about 9 km away) has clearly
  // more detail than the ground just under the horizon (40 km and more), which has almost none.
  const Region near_ground{0.05, 0.70, 0.30, 0.76}, horizon{0.05, 0.45, 0.30, 0.47};
  EXPECT_GT(fine_detail(*chase, near_ground), 2 * fine_detail(*chase, horizon)) << "no haze with distance";
}

}  // namespace
}  // namespace fvss::test
