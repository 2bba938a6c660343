// The elevation surface the build samples: exact at the sources' own posts, units in metres,
// voids filled, sources in any supported format, and the same value for a post whichever
// window asks for it (the build samples tiles independently; shared borders must agree).
#include <gtest/gtest.h>

#include <cmath>
#include <atomic>
#include <fstream>
#include <thread>

#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/source_georef.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::GridWindow;
using fvss::pipeline::open_surface;
using fvss::pipeline::SurfaceOptions;

namespace {

constexpr const char* kSaintHelens = "dem/usgsdem/SainteHelens.dem";
constexpr const char* kShenyangTif = "dem/shenyang/etopo5_shenyang_40-44N_120-126E.tif";

std::unique_ptr<fvss::pipeline::ElevationSurface> open_or_fail(const SurfaceOptions& o) {
  auto s = open_surface(o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error());
  return s.ok() ? std::move(s.value()) : nullptr;
}

// The St Helens file's own CRS as the frame: posts can then sit exactly on its samples.
std::string utm_nad27_zone10() { return "+proj=utm +zone=10 +datum=NAD27 +units=m +no_defs"; }

}  // namespace

TEST(Surface, ExactAtTheSourcePostsInItsOwnFrame) {
  FVSS_SHARED_FILE_OR_SKIP(path, kSaintHelens);
  SurfaceOptions o;
  o.inputs = {path.string()};
  o.frame = utm_nad27_zone10();
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  const auto& info = s->info();
  EXPECT_NEAR(info.native_spacing_m, 30.0, 1e-6);
  EXPECT_EQ(info.min_height_m, 682.0);
  EXPECT_EQ(info.max_height_m, 2543.0);
  // The file's samples are 30 m apart; the first (north-west) is centred at (557820, 5121990).
  // Sample every post of a 40 x 40 block in the middle (no voids there) and compare with GDAL's
  // own read of the same samples: bilinear at a post's own position is that sample (exact).
  const GridWindow w{557820.0 + 100 * 30.0, 5121990.0 - 300 * 30.0, 30.0, 40, 40};
  auto grid = s->sample(w);
  ASSERT_TRUE(grid.ok()) << grid.error();
  auto direct = fvss::test::read_samples(path.string(), 100, 300 - 39, 40, 40);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) EXPECT_EQ(grid->at(i, j), direct[(39 - j) * 40 + i]) << i << "," << j;
}

TEST(Surface, VoidsAreFilledWithinTheRangeOfTheirSurroundings) {
  FVSS_SHARED_FILE_OR_SKIP(path, kSaintHelens);
  SurfaceOptions o;
  o.inputs = {path.string()};
  o.frame = utm_nad27_zone10();
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  // Every post of the file (327 x 468, 2.7% voids in the corners of the UTM quad).
  const GridWindow w{557820.0, 5121990.0 - 467 * 30.0, 30.0, 327, 468};
  auto grid = s->sample(w);
  ASSERT_TRUE(grid.ok()) << grid.error();
  const auto raw = fvss::test::read_samples(path.string(), 0, 0, 327, 468);
  int voids = 0;
  for (int j = 0; j < 468; ++j)
    for (int i = 0; i < 327; ++i) {
      const float h = grid->at(i, j), r = raw[(467 - j) * 327 + i];
      ASSERT_TRUE(std::isfinite(h));
      if (r == -32767.0f) {
        ++voids;
        // Pull-push blends means of valid samples: a convex combination stays in their range.
        EXPECT_GE(h, 682.0f);
        EXPECT_LE(h, 2543.0f);
      } else {
        EXPECT_EQ(h, r) << "valid samples never change";
      }
    }
  EXPECT_GT(voids, 3000);
}

TEST(Surface, APostHasOneValueWhicheverWindowAsks) {
  FVSS_SHARED_FILE_OR_SKIP(path, kSaintHelens);
  SurfaceOptions o;
  o.inputs = {path.string()};  // automatic frame: posts fall between the source's samples
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  const auto& info = s->info();
  // A window over the whole data, voids included (corners), at 17 m posts; then the same posts
  // asked as 3 x 3 pieces whose origins are computed differently (origin + k * spacing).
  const double sp = 17.0;
  const int n = 600;
  const double x0 = info.data_min_x_m - 200, y0 = info.data_min_y_m - 100;
  auto whole = s->sample({x0, y0, sp, n, n});
  ASSERT_TRUE(whole.ok()) << whole.error();
  const int cuts[4] = {0, 211, 390, n};
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      const int ni = cuts[a + 1] - cuts[a] + 1, nj = cuts[b + 1] - cuts[b] + 1;  // pieces overlap by a post
      const int wi = std::min(ni, n - cuts[a]), wj = std::min(nj, n - cuts[b]);
      auto piece = s->sample({x0 + cuts[a] * sp, y0 + cuts[b] * sp, sp, wi, wj});
      ASSERT_TRUE(piece.ok()) << piece.error();
      for (int j = 0; j < wj; ++j)
        for (int i = 0; i < wi; ++i)
          ASSERT_EQ(piece->at(i, j), whole->at(cuts[a] + i, cuts[b] + j)) << a << "," << b << ": " << i << "," << j;
    }
}

TEST(Surface, AutomaticFrameIsATransverseMercatorCentredOnTheRegion) {
  FVSS_SHARED_FILE_OR_SKIP(path, kShenyangTif);
  SurfaceOptions o;
  o.inputs = {path.string()};
  o.bounds = fvss::pipeline::parse_bounds("122.4,41.3,124.4,42.3", "").value();
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  const auto& info = s->info();
  EXPECT_EQ(info.frame.proj_definition,
            "+proj=tmerc +lat_0=41.800000 +lon_0=123.400000 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m");
  EXPECT_DOUBLE_EQ(info.frame.origin_latitude_deg, 41.8);
  EXPECT_DOUBLE_EQ(info.frame.origin_longitude_deg, 123.4);
  // The frame box of the 2 x 1 degree region: 1 degree of longitude is 83.6 km at its southern
  // edge (41.3 N); half a degree of latitude 55.5 km; the northern corners rise by
  // x^2 tan(lat) / 2R = 0.49 km (meridian convergence). Tolerances: the spherical estimates.
  EXPECT_NEAR(info.data_min_x_m, -83600, 300);
  EXPECT_NEAR(info.data_max_x_m, 83600, 300);
  EXPECT_NEAR(info.data_min_y_m, -55500, 200);
  EXPECT_NEAR(info.data_max_y_m, 55500 + 490, 200);
  // 1/12 degree at 41.8 N: 6.93 km by 9.26 km; the native spacing is their geometric mean.
  EXPECT_NEAR(info.native_spacing_m, std::sqrt(6930.0 * 9260.0), 60);
  EXPECT_FALSE(info.synthetic_detail);
  ASSERT_EQ(info.sources.size(), 1u);
  EXPECT_EQ(info.sources[0].driver, "GTiff");
  EXPECT_EQ(info.sources[0].sha256.size(), 64u);
}

// A UTM zone 1 source 150-190 km east: the antimeridian (3 degrees west of the zone's central
// meridian, 167 km east at 1 N) runs through it. The automatic frame must sit on the data (at
// longitude +-180), not halfway round the world at the mean of -179.8 and +179.8.
TEST(Surface, ASourceAcrossTheAntimeridianGetsAFrameOnIt) {
  const auto dir = fvss::test::scratch_dir("surface_antimeridian");
  fvss::test::RasterSpec spec;
  spec.crs = "EPSG:32601";
  spec.width = spec.height = 40;
  spec.geotransform = {150000.0, 1000.0, 0.0, 140000.0, 0.0, -1000.0};
  const std::string path = (dir / "across_180.tif").string();
  fvss::test::write_raster(path, spec, [](int c, int r) { return 100.0 + c + r; });
  SurfaceOptions o;
  o.inputs = {path};
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  const auto& info = s->info();
  EXPECT_NEAR(std::abs(info.frame.origin_longitude_deg), 180.0, 0.2) << info.frame.proj_definition;
  EXPECT_NEAR(info.frame.origin_latitude_deg, 1.08, 0.2);
  // 40 km of data each way; the grid's slight turn against the frame widens the box by < 3%.
  EXPECT_NEAR(info.data_max_x_m - info.data_min_x_m, 40000, 1200);
  EXPECT_NEAR(info.data_max_y_m - info.data_min_y_m, 40000, 1200);
}

// A polar stereographic source around the North Pole spans every longitude: one clear error,
// not a frame built from the longitudes of its edges alone.
TEST(SurfaceErrors, ASourceAroundAPoleNeedsBounds) {
  const auto dir = fvss::test::scratch_dir("surface_pole");
  fvss::test::RasterSpec spec;
  spec.crs = "EPSG:3413";  // WGS 84 / NSIDC Sea Ice Polar Stereographic North
  spec.width = spec.height = 40;
  spec.geotransform = {-200000.0, 10000.0, 0.0, 200000.0, 0.0, -10000.0};
  const std::string path = (dir / "north_pole.tif").string();
  fvss::test::write_raster(path, spec, [](int, int) { return 0.0; });
  SurfaceOptions o;
  o.inputs = {path};
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("--bounds"), std::string::npos) << s.error();
  EXPECT_EQ(s.error().find('\n'), std::string::npos);
}

TEST(SurfaceErrors, SourceWithoutCrsNeedsTheOption) {
  SurfaceOptions o;
  o.inputs = {fvss::test::etopo5_path().string()};
  o.bounds = fvss::pipeline::parse_bounds("120,40,126,44", "").value();
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("--source-crs"), std::string::npos) << s.error();
  EXPECT_EQ(s.error().find('\n'), std::string::npos);
}

TEST(SurfaceErrors, BoundsOutsideTheData) {
  FVSS_SHARED_FILE_OR_SKIP(path, kShenyangTif);
  SurfaceOptions o;
  o.inputs = {path.string()};
  o.bounds = fvss::pipeline::parse_bounds("5,45,6,46", "").value();
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("outside every source"), std::string::npos) << s.error();
}

TEST(SurfaceErrors, AllNoData) {
  const auto dir = fvss::test::scratch_dir("surface_all_nodata");
  fvss::test::RasterSpec spec;
  spec.nodata = -9999.0;
  fvss::test::write_raster((dir / "empty.tif").string(), spec, [](int, int) { return -9999.0; });
  SurfaceOptions o;
  o.inputs = {(dir / "empty.tif").string()};
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("no-data"), std::string::npos) << s.error();
}

TEST(SurfaceErrors, NotARasterAndTruncated) {
  const auto dir = fvss::test::scratch_dir("surface_bad_files");
  { std::ofstream(dir / "notes.tif") << "not a GeoTIFF\n"; }
  SurfaceOptions o;
  o.inputs = {(dir / "notes.tif").string()};
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("not a raster"), std::string::npos) << s.error();

  fvss::test::RasterSpec spec;
  spec.width = spec.height = 512;
  const auto full = dir / "full.tif";
  fvss::test::write_raster(full.string(), spec, [](int c, int r) { return c + r; });
  std::filesystem::copy_file(full, dir / "cut.tif");
  std::filesystem::resize_file(dir / "cut.tif", std::filesystem::file_size(full) / 2);
  o.inputs = {(dir / "cut.tif").string()};
  s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cut.tif"), std::string::npos) << s.error();
  EXPECT_EQ(s.error().find('\n'), std::string::npos);
}

TEST(Surface, ConcurrentWindowsGiveTheSameValuesAsOneThread) {
  FVSS_SHARED_FILE_OR_SKIP(path, kSaintHelens);
  SurfaceOptions o;
  o.inputs = {path.string()};
  auto s = open_or_fail(o);
  ASSERT_TRUE(s);
  const auto& info = s->info();
  // Row strips of the data at 25 m, as the build's workers ask for them, 4 threads at once.
  const int columns = 420, strips = 24, rows = 24;
  const auto strip = [&](int k) {
    return GridWindow{info.data_min_x_m, info.data_min_y_m + k * rows * 25.0, 25.0, columns, rows};
  };
  std::vector<std::vector<float>> alone(strips), together(strips);
  for (int k = 0; k < strips; ++k) alone[k] = s->sample(strip(k)).value().heights_m;
  std::vector<std::thread> workers;
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  for (int t = 0; t < 4; ++t)
    workers.emplace_back([&] {
      for (int k = next++; k < strips; k = next++) {
        auto g = s->sample(strip(k));
        if (!g) failed = true;
        else together[k] = std::move(g->heights_m);
      }
    });
  for (auto& w : workers) w.join();
  ASSERT_FALSE(failed);
  for (int k = 0; k < strips; ++k) EXPECT_EQ(together[k], alone[k]) << "strip " << k;
}
