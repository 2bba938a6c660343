// The osgb export (fvss-db export --format osgb) in osgviewer as users run it: `osgviewer
// root.osgb -p PATH` flies a camera path from far over the St Helens database down to its
// slopes under Xvfb; OSG's DatabasePager must request the tile files (PagedLOD paging while the
// camera moves), and the screenshot osgviewer's own capture key writes must show textured
// terrain (pixel statistics).
#include <gtest/gtest.h>

#include <osg/Image>
#include <osgDB/ReadFile>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "formats/database.h"
#include "tests/clients/client_support.h"
#include "tests/support/shared_data.h"

namespace fvss {
namespace {

namespace fs = std::filesystem;

std::string first_window(double limit_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (std::chrono::steady_clock::now() < until) {
    const auto r = test::run_process("/usr/bin/xdotool", {"search", "--onlyvisible", "--class", "."});
    std::istringstream ids(r.out);
    std::string id;
    if (r.exit_code == 0 && ids >> id) return id;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return "";
}

struct PixelStats {
  double terrain_fraction = 0;  // pixels not osgviewer's clear colour
  double mean_saturation = 0;
  double luminance_std = 0;
};

PixelStats stats_of(const osg::Image& image) {
  // osgviewer clears to (0.2, 0.2, 0.4); JPEG moves it by a few levels.
  std::size_t terrain = 0;
  double saturation = 0, sum = 0, sum2 = 0;
  const int channels = osg::Image::computeNumComponents(image.getPixelFormat());
  for (int y = 0; y < image.t(); ++y)
    for (int x = 0; x < image.s(); ++x) {
      const unsigned char* p = image.data(x, y);
      const int r = p[0], g = p[1], b = p[channels > 2 ? 2 : 0];
      if (std::abs(r - 51) + std::abs(g - 51) + std::abs(b - 102) < 24) continue;
      ++terrain;
      const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
      saturation += hi ? double(hi - lo) / hi : 0;
      const double l = 0.299 * r + 0.587 * g + 0.114 * b;
      sum += l, sum2 += l * l;
    }
  PixelStats s;
  const double n = std::max<double>(terrain, 1);
  s.terrain_fraction = terrain / double(image.s() * image.t());
  s.mean_saturation = saturation / n;
  s.luminance_std = std::sqrt(std::max(sum2 / n - (sum / n) * (sum / n), 0.0));
  return s;
}

TEST(Osgviewer, PagesTheOsgbExportAlongACameraPathAndShowsTexturedTerrain) {
  const auto db_found = test::st_helens_database("clients_db_osgviewer");
  if (!db_found) GTEST_SKIP() << "../shared/data/dem/usgsdem/SainteHelens.dem is absent: this test exports it";
  if (!fs::exists("/usr/bin/osgviewer")) GTEST_FAIL() << "osgviewer is missing: make deps installs openscenegraph";
  const fs::path out = test::export_database(*db_found, "osgb", "clients_osgviewer");
  auto db = formats::Database::open(*db_found);
  ASSERT_TRUE(db.ok());
  const auto& m = db->manifest();
  const double cx = m.root_origin_x_m + m.root_size_m / 2, cy = m.root_origin_y_m + m.root_size_m / 2;
  // osgviewer's camera path (AnimationPath: time, position, orientation): from 22 km south and
  // 14 km up to 4 km over the slopes in 8 s, looking north 30 degrees down, then holding there.
  const fs::path dir = test::scratch_dir("clients_osgviewer_run");
  std::ofstream(dir / "camera.path") << "0 " << cx << ' ' << cy - 22000 << " 14000 0.5 0 0 0.8660254\n"
                                     << "8 " << cx << ' ' << cy - 5000 << " 4000 0.5 0 0 0.8660254\n"
                                     << "60 " << cx << ' ' << cy - 5000 << " 4000 0.5 0 0 0.8660254\n";
  test::BackgroundProcess viewer(
      "/bin/sh", {"-c", "cd '" + dir.string() + "' && OSG_NOTIFY_LEVEL=INFO exec /usr/bin/osgviewer '" +
                           (out / "root.osgb").string() + "' -p camera.path --window 0 0 1280 720"});
  const std::string window = first_window(30);
  ASSERT_FALSE(window.empty()) << "osgviewer opened no window";
  std::this_thread::sleep_for(std::chrono::seconds(14));  // the descent, then the pages settle
  // 'c' is osgviewer's screen capture (ScreenCaptureHandler): screen_shot_0_0.jpg in its folder.
  test::run_process("/usr/bin/xdotool", {"key", "--window", window, "c"});
  std::this_thread::sleep_for(std::chrono::seconds(3));
  test::run_process("/usr/bin/xdotool", {"key", "--window", window, "Escape"});
  const auto r = viewer.wait(30);
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
  const std::string log = r.out + r.err;
  EXPECT_GT(test::count_of(log, "DatabasePager::requestNodeFile(" + (out / "tiles").string()), 0u)
      << "the pager requested the tile files";
  EXPECT_EQ(test::count_of(log, "Warning: Could not find"), 0u) << "every reference resolves";
  osg::ref_ptr<osg::Image> shot = osgDB::readImageFile((dir / "screen_shot_0_0.jpg").string());
  ASSERT_TRUE(shot.valid()) << "osgviewer wrote no screenshot";
  const PixelStats s = stats_of(*shot);
  EXPECT_GT(s.terrain_fraction, 0.5) << "close over the slopes, terrain fills most of the view";
  EXPECT_GT(s.mean_saturation, 0.08) << "coloured by its texture, not grey";
  EXPECT_GT(s.luminance_std, 8) << "the texture's and relief's detail";
  std::printf("osgviewer: terrain %.2f of the view, saturation %.3f, luminance std %.1f\n", s.terrain_fraction,
              s.mean_saturation, s.luminance_std);
}

}  // namespace
}  // namespace fvss
