// Every source format the paper's chain and the demo meet, read through the surface: HFA (.img),
// USGS DEM (.dem), DTED (.dt0/.dt1/.dt2 and the paper's .ded name), SRTM .hgt, GeoTIFF (geographic
// and UTM south), netCDF (ETOPO5, no CRS declared, 0..360 longitudes, a slightly wrong X step).
// Ranges are those of ../shared/data/dem/README.md (gdalinfo -stats): exact, integers in metres.
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/source_georef.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::GridWindow;
using fvss::pipeline::open_surface;
using fvss::pipeline::SurfaceOptions;

namespace {

struct RealFile {
  const char* path;
  const char* driver;
  double min_m, max_m;
};

// Samples a 50 x 50 grid over the data: bilinear on a void-filled source never leaves its range.
void expect_sampled_within(const fvss::pipeline::ElevationSurface& s, double lo, double hi) {
  const auto& i = s.info();
  const double sp = std::max(i.data_max_x_m - i.data_min_x_m, i.data_max_y_m - i.data_min_y_m) / 49.0;
  auto g = s.sample(GridWindow{i.data_min_x_m, i.data_min_y_m, sp, 50, 50});
  ASSERT_TRUE(g.ok()) << g.error();
  for (float h : g->heights_m) {
    ASSERT_GE(h, lo);
    ASSERT_LE(h, hi);
  }
}

class RealFormats : public ::testing::TestWithParam<RealFile> {};

// Projects a geographic point into the surface's frame.
void to_frame(const fvss::pipeline::SurfaceInfo& info, double lon, double lat, double* x, double* y) {
  OGRSpatialReference geo, frame;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  frame.SetFromUserInput(info.frame.proj_definition.c_str());
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &frame));
  *x = lon;
  *y = lat;
  ASSERT_TRUE(ct && ct->Transform(1, x, y));
}

float sample_at(const fvss::pipeline::ElevationSurface& s, double x, double y) {
  auto g = s.sample(GridWindow{x, y, 1.0, 1, 1});
  EXPECT_TRUE(g.ok());
  return g.ok() ? g->at(0, 0) : NAN;
}

}  // namespace

TEST_P(RealFormats, OpensWithItsRangeAndSamplesWithinIt) {
  FVSS_SHARED_FILE_OR_SKIP(path, GetParam().path);
  SurfaceOptions o;
  o.inputs = {path.string()};
  auto s = open_surface(o);
  ASSERT_TRUE(s.ok()) << s.error();
  const auto& info = (*s)->info();
  ASSERT_EQ(info.sources.size(), 1u);
  EXPECT_EQ(info.sources[0].driver, GetParam().driver);
  EXPECT_EQ(info.min_height_m, GetParam().min_m);
  EXPECT_EQ(info.max_height_m, GetParam().max_m);
  expect_sampled_within(**s, GetParam().min_m, GetParam().max_m);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, RealFormats,
    ::testing::Values(RealFile{"dem/shenyang/etopo5_shenyang_40-44N_120-126E.img", "HFA", -25, 1189},
                      RealFile{"dem/shenyang/etopo5_shenyang_40-44N_120-126E.dem", "USGSDEM", -25, 1189},
                      RealFile{"dem/shenyang/etopo5_shenyang_40-44N_120-126E.tif", "GTiff", -25, 1189},
                      RealFile{"dem/usgsdem/SainteHelens.dem", "USGSDEM", 682, 2543},
                      RealFile{"dem/hgt/N10W110.hgt", "SRTMHGT", 0, 9},
                      RealFile{"dem/geotiff/elev16_wgs84_512x512.tif", "GTiff", 49, 1772},
                      RealFile{"dem/geotiff/terra_elev_luxembourg.tif", "GTiff", 141, 547},
                      RealFile{"dem/geotiff/olinda_dem_utm25s.tif", "GTiff", -1, 88},
                      RealFile{"dem/hfa/misc/dem_azimuth50_pa.img", "HFA", 177, 182}),
    [](const auto& param_info) {
      std::string n = std::filesystem::path(param_info.param.path).filename().string();
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(Dted, AllLevelsAndTheDedNameReadLikeTheirSource) {
  FVSS_SHARED_FILE_OR_SKIP(hgt, "dem/hgt/N10W110.hgt");
  const auto dir = fvss::test::scratch_dir("formats_dted");
  // SRTM3 and DTED level 1 share the grid (1201 x 1201 posts, 3"), so GDAL copies one to the other
  // exactly; levels 0 and 2 resample it (121 and 3601 posts).
  fvss::test::gdal_translate(hgt.string(), (dir / "n10.dt1").string(), {"-of", "DTED"});
  fvss::test::gdal_translate(hgt.string(), (dir / "n10.dt0").string(), {"-of", "DTED", "-outsize", "121", "121", "-r", "average"});
  fvss::test::gdal_translate(hgt.string(), (dir / "n10.dt2").string(), {"-of", "DTED", "-outsize", "3601", "3601", "-r", "bilinear"});
  std::filesystem::copy_file(dir / "n10.dt1", dir / "n10.ded");
  SurfaceOptions o;
  o.inputs = {hgt.string()};
  o.frame = "10.5,-109.5";
  auto reference = open_surface(o);
  ASSERT_TRUE(reference.ok()) << reference.error();
  const auto& ri = (*reference)->info();
  const GridWindow w{ri.data_min_x_m + 1000, ri.data_min_y_m + 1000, 500.0, 200, 200};
  auto expected = (*reference)->sample(w);
  ASSERT_TRUE(expected.ok());
  for (const char* name : {"n10.dt0", "n10.dt1", "n10.dt2", "n10.ded"}) {
    o.inputs = {(dir / name).string()};
    auto s = open_surface(o);
    ASSERT_TRUE(s.ok()) << s.error();
    EXPECT_EQ((*s)->info().sources[0].driver, "DTED") << name;
    auto got = (*s)->sample(w);
    ASSERT_TRUE(got.ok());
    // Level 1 is the same grid: identical. Level 2 is a bilinear upsampling rounded to whole
    // metres: the rounding (0.5 m) plus bilinear-of-bilinear (under 0.5 m on a 0..9 m coast).
    // Level 0 averages 10 x 10 posts: it can move a post anywhere in the tile's 0..9 m range.
    const std::string n = name;
    const double tol = (n == "n10.dt1" || n == "n10.ded") ? 0.0 : n == "n10.dt2" ? 1.0 : 9.0;
    double worst = 0;
    for (std::size_t k = 0; k < got->heights_m.size(); ++k)
      worst = std::max(worst, std::abs(double(got->heights_m[k]) - expected->heights_m[k]));
    EXPECT_LE(worst, tol) << name;
  }
}

TEST(Etopo5, GlobalGridRuleSnapsTheColumnStep) {
  // ETOPO5 as GDAL reads it: origin -0.041667052558463, step 0.083334105116925, 4320 columns.
  bool wraps = false;
  const auto gt = fvss::pipeline::snap_global_columns({-0.041667052558463, 0.083334105116925, 0, 90.0416666667, 0, -1.0 / 12},
                                                      4320, &wraps);
  EXPECT_TRUE(wraps);
  EXPECT_DOUBLE_EQ(gt[1], 1.0 / 12.0);
  EXPECT_NEAR(gt[0] + 0.5 * gt[1], 0.0, 1e-12) << "the first column stays centred on 0 E";
  EXPECT_NEAR(gt[0] + 1440.5 * gt[1], 120.0, 1e-9) << "column 1440 is 120 E, as in the Shenyang crops";
  const auto regional = fvss::pipeline::snap_global_columns({119.958, 1.0 / 12, 0, 44.04, 0, -1.0 / 12}, 73, &wraps);
  EXPECT_FALSE(wraps);
  EXPECT_EQ(regional[1], 1.0 / 12);
}

TEST(Etopo5, AgreesWithItsShenyangCrop) {
  FVSS_SHARED_FILE_OR_SKIP(crop, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.tif");
  SurfaceOptions o;
  o.bounds = fvss::pipeline::parse_bounds("121,40.5,125,43.5", "").value();
  o.inputs = {crop.string()};
  auto from_crop = open_surface(o);
  o.inputs = {fvss::test::etopo5_path().string()};
  o.source_crs = "EPSG:4326";
  auto from_global = open_surface(o);
  ASSERT_TRUE(from_crop.ok()) << from_crop.error();
  ASSERT_TRUE(from_global.ok()) << from_global.error();
  const auto& i = (*from_global)->info();
  EXPECT_EQ(i.min_height_m, (*from_crop)->info().min_height_m);
  EXPECT_EQ(i.max_height_m, (*from_crop)->info().max_height_m);
  const GridWindow w{i.data_min_x_m, i.data_min_y_m, 1500.0, 200, 200};
  auto a = (*from_crop)->sample(w);
  auto b = (*from_global)->sample(w);
  ASSERT_TRUE(a.ok() && b.ok());
  // The crop's corners were typed with 7 decimals (-a_ullr 119.9583333 ...): 3e-8 degree, 4e-7
  // pixel, so values differ by micrometres. Without the global-grid rule they would differ by
  // metres (a 0.013-pixel, 92 m shift against hills of hundreds of metres).
  double worst = 0;
  for (std::size_t k = 0; k < a->heights_m.size(); ++k)
    worst = std::max(worst, std::abs(double(a->heights_m[k]) - b->heights_m[k]));
  EXPECT_LT(worst, 0.01);
}

TEST(Etopo5, LongitudesWrapAcrossGreenwich) {
  SurfaceOptions o;
  o.inputs = {fvss::test::etopo5_path().string()};
  o.source_crs = "EPSG:4326";
  o.bounds = fvss::pipeline::parse_bounds("-2,50,2,52", "").value();
  auto s = open_surface(o);
  ASSERT_TRUE(s.ok()) << s.error();
  // At grid posts of 51 N (row 468) on both sides of 0 E the surface is the file's own sample:
  // column k for k/12 E and column 4320 - k for k/12 W.
  const auto row = fvss::test::read_samples(fvss::test::etopo5_path().string(), 0, 468, 4320, 1);
  for (int k = -18; k <= 18; ++k) {
    double x, y;
    to_frame((*s)->info(), k / 12.0, 51.0, &x, &y);
    const int col = (k + 4320) % 4320;
    const double neighbours = std::max(std::abs(row[(col + 1) % 4320] - row[col]), std::abs(row[(col + 4319) % 4320] - row[col]));
    // The lattice places a post within 1/64 pixel, so bilinear mixes at most 1/64 of a neighbour.
    EXPECT_NEAR(sample_at(**s, x, y), row[col], neighbours / 64 + 1e-3) << k << "/12 degree";
  }
}
