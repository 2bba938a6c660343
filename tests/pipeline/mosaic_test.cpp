// The mosaic rule and the vertical units, on rasters made here so every expected value is exact:
// the finest source with real data wins, ties go to the order given, a coarser source's real
// data beats a finer source's void fill, and feet become metres.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "pipeline/ingest/open_surface.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::GridWindow;
using fvss::pipeline::open_surface;
using fvss::pipeline::SurfaceOptions;
using fvss::test::RasterSpec;
using fvss::test::write_raster;

namespace {

constexpr double kX0 = 500000.0, kY0 = 4600000.0;  // UTM 51N, north-west corner of the coarse raster

RasterSpec spec_at(double x0, double y0, double pixel, int n) {
  RasterSpec s;
  s.width = s.height = n;
  s.geotransform = {x0, pixel, 0, y0, 0, -pixel};
  s.nodata = -9999.0;
  return s;
}

struct Mosaic {
  std::filesystem::path coarse, fine, twin;
};

// coarse: 100 m, 4 x 4 km, 100 m high; fine: 10 m, 1 x 1 km from (1000, -1000), 200 m high with a
// 100 m square void in its middle; twin: same grid as fine shifted 500 m east, 300 m high.
Mosaic make_mosaic(const std::string& name) {
  const auto dir = fvss::test::scratch_dir(name);
  Mosaic m{dir / "coarse.tif", dir / "fine.tif", dir / "twin.tif"};
  write_raster(m.coarse.string(), spec_at(kX0, kY0, 100, 40), [](int, int) { return 100.0; });
  write_raster(m.fine.string(), spec_at(kX0 + 1000, kY0 - 1000, 10, 100),
               [](int c, int r) { return (c >= 45 && c < 55 && r >= 45 && r < 55) ? -9999.0 : 200.0; });
  write_raster(m.twin.string(), spec_at(kX0 + 1500, kY0 - 1000, 10, 100), [](int, int) { return 300.0; });
  return m;
}

float height_at(const fvss::pipeline::ElevationSurface& s, double x, double y) {
  auto g = s.sample(GridWindow{x, y, 1.0, 1, 1});
  EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error());
  return g.ok() ? g->at(0, 0) : NAN;
}

std::unique_ptr<fvss::pipeline::ElevationSurface> open_in_utm(const std::vector<std::string>& inputs) {
  SurfaceOptions o;
  o.inputs = inputs;
  o.frame = "EPSG:32651";
  auto s = open_surface(o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error());
  return s.ok() ? std::move(s.value()) : nullptr;
}

}  // namespace

TEST(Mosaic, FinestSourceWinsWhateverTheOrder) {
  const Mosaic m = make_mosaic("mosaic_finest");
  for (const auto& inputs : {std::vector<std::string>{m.coarse, m.fine}, std::vector<std::string>{m.fine, m.coarse}}) {
    auto s = open_in_utm(inputs);
    ASSERT_TRUE(s);
    EXPECT_EQ(height_at(*s, kX0 + 1200, kY0 - 1200), 200.0f) << "inside the fine source";
    EXPECT_EQ(height_at(*s, kX0 + 3000, kY0 - 3000), 100.0f) << "outside it: the coarse source";
    EXPECT_NEAR(s->info().native_spacing_m, 10.0, 1e-9);
    EXPECT_EQ(s->info().sources.size(), 2u);
  }
}

TEST(Mosaic, CoarseRealDataBeatsAFineVoidFill) {
  const Mosaic m = make_mosaic("mosaic_void");
  auto s = open_in_utm({m.coarse, m.fine});
  ASSERT_TRUE(s);
  EXPECT_EQ(height_at(*s, kX0 + 1500, kY0 - 1500), 100.0f) << "the fine void, where the coarse source has data";
  auto alone = open_in_utm({m.fine});
  ASSERT_TRUE(alone);
  EXPECT_EQ(height_at(*alone, kX0 + 1500, kY0 - 1500), 200.0f) << "alone, the void is filled from around it";
}

TEST(Mosaic, EqualSpacingsKeepTheOrderGiven) {
  const Mosaic m = make_mosaic("mosaic_ties");
  // fine and twin overlap on x in [1500, 2000) m from the coarse corner.
  auto fine_first = open_in_utm({m.coarse, m.fine, m.twin});
  auto twin_first = open_in_utm({m.coarse, m.twin, m.fine});
  ASSERT_TRUE(fine_first && twin_first);
  EXPECT_EQ(height_at(*fine_first, kX0 + 1800, kY0 - 1200), 200.0f);
  EXPECT_EQ(height_at(*twin_first, kX0 + 1800, kY0 - 1200), 300.0f);
  EXPECT_EQ(height_at(*fine_first, kX0 + 2300, kY0 - 1200), 300.0f) << "only the twin there";
}

TEST(Mosaic, DirectoryAndGlobInputsAreSortedFiles) {
  const Mosaic m = make_mosaic("mosaic_dir");
  auto by_dir = open_in_utm({m.coarse.parent_path().string()});
  ASSERT_TRUE(by_dir);
  EXPECT_EQ(by_dir->info().sources.size(), 3u);
  // Sorted: coarse, fine, twin: fine comes before twin, so fine wins their overlap.
  EXPECT_EQ(height_at(*by_dir, kX0 + 1800, kY0 - 1200), 200.0f);
  auto by_glob = open_in_utm({(m.coarse.parent_path() / "*w*.tif").string()});
  ASSERT_TRUE(by_glob);
  ASSERT_EQ(by_glob->info().sources.size(), 1u);
  EXPECT_EQ(height_at(*by_glob, kX0 + 1800, kY0 - 1200), 300.0f);
}

TEST(Mosaic, BeyondEverySourceTheNearestEdgeIsHeld) {
  const Mosaic m = make_mosaic("mosaic_beyond");
  auto s = open_in_utm({m.fine});
  ASSERT_TRUE(s);
  EXPECT_EQ(height_at(*s, kX0 - 5000, kY0 + 5000), 200.0f);
}

TEST(VerticalUnits, FeetBecomeMetres) {
  const auto dir = fvss::test::scratch_dir("units_feet");
  for (const auto& [unit, metres] : {std::pair{"ft", 0.3048}, std::pair{"US survey foot", 1200.0 / 3937.0},
                                     std::pair{"metre", 1.0}}) {
    RasterSpec spec = spec_at(kX0, kY0, 30, 16);
    spec.unit = unit;
    const auto path = dir / (std::string("dem_") + (unit[0] == 'U' ? "us" : unit) + ".tif");
    write_raster(path.string(), spec, [](int, int) { return 1000.0; });
    auto s = open_in_utm({path.string()});
    ASSERT_TRUE(s);
    // 1000 units: exact in float32 after conversion to within one ulp at 305 m (3e-5 m).
    EXPECT_NEAR(height_at(*s, kX0 + 200, kY0 - 200), 1000.0 * metres, 1e-4) << unit;
    EXPECT_NEAR(s->info().max_height_m, 1000.0 * metres, 1e-4) << unit;
  }
  // A USGS DEM in feet, as many 7.5' quads are: GDAL writes metres, so set the A record's
  // elevation unit code (bytes 535-540, I6: 1 = feet, 2 = metres) to feet.
  // Posts on multiples of 30 m, as USGS DEMs have them (4599990 = 30 x 153333).
  constexpr double kYa = 4599990.0;
  RasterSpec posts = spec_at(kX0 - 15, kYa + 15, 30, 16);
  posts.nodata.reset();
  write_raster((dir / "posts.tif").string(), posts, [](int c, int r) { return 1000.0 + 10 * c + r; });
  const auto feet = dir / "feet.dem";
  fvss::test::gdal_translate((dir / "posts.tif").string(), feet.string(), {"-of", "USGSDEM"});
  {
    std::fstream f(feet, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(539);
    ASSERT_EQ(f.get(), '2') << "metres, as GDAL wrote it";
    f.seekp(539);
    f.put('1');
  }
  auto in_feet = open_in_utm({feet.string()});
  ASSERT_TRUE(in_feet);
  EXPECT_EQ(in_feet->info().sources[0].driver, "USGSDEM");
  EXPECT_NEAR(height_at(*in_feet, kX0 + 5 * 30, kYa - 7 * 30), (1000.0 + 50 + 7) * 0.3048, 1e-4);
  EXPECT_NEAR(in_feet->info().max_height_m, (1000.0 + 150 + 15) * 0.3048, 1e-4);

  RasterSpec odd = spec_at(kX0, kY0, 30, 16);
  odd.unit = "fathoms";
  write_raster((dir / "odd.tif").string(), odd, [](int, int) { return 10.0; });
  SurfaceOptions o;
  o.inputs = {(dir / "odd.tif").string()};
  auto s = open_surface(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("fathoms"), std::string::npos) << s.error();
}
