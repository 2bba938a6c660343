// The pipeline reads the real sources a user brings: the paper's Shenyang region as HFA (.img)
// and USGS DEM (.dem), a USGS 30 m DEM in UTM, and the global ETOPO5 netCDF without a CRS.
// Sizes, georeferencing and elevation ranges are those `gdalinfo -stats` reports
// (../shared/data/dem/README.md); elevations are exact because they are integers in metres.
#include <gtest/gtest.h>

#include "pipeline/ingest/raster_probe.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::elevation_range;
using fvss::pipeline::probe_raster;

namespace {

constexpr double kShenyangWest = 119.9583333, kShenyangNorth = 44.0416667;
constexpr double kFiveArcMinutes = 1.0 / 12.0;

void expect_shenyang_crop(const std::filesystem::path& path, const char* driver) {
  const auto probe = probe_raster(path.string());
  ASSERT_TRUE(probe.ok()) << probe.error();
  EXPECT_EQ(probe->driver, driver);
  EXPECT_EQ(probe->width_px, 73);
  EXPECT_EQ(probe->height_px, 49);
  ASSERT_TRUE(probe->has_geotransform);
  EXPECT_NEAR(probe->geotransform[0], kShenyangWest, 1e-7);
  EXPECT_NEAR(probe->geotransform[3], kShenyangNorth, 1e-7);
  EXPECT_NEAR(probe->geotransform[1], kFiveArcMinutes, 1e-9);
  EXPECT_NEAR(probe->geotransform[5], -kFiveArcMinutes, 1e-9);
  EXPECT_NE(probe->crs_wkt.find("WGS 84"), std::string::npos);

  const auto range = elevation_range(path.string());
  ASSERT_TRUE(range.ok()) << range.error();
  EXPECT_EQ(range->min, -25.0);
  EXPECT_EQ(range->max, 1189.0);
  EXPECT_EQ(range->valid_samples, 73 * 49);
}

}  // namespace

TEST(GdalSources, ShenyangHfaImage) {
  FVSS_SHARED_FILE_OR_SKIP(path, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.img");
  expect_shenyang_crop(path, "HFA");
}

TEST(GdalSources, ShenyangUsgsDem) {
  FVSS_SHARED_FILE_OR_SKIP(path, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.dem");
  expect_shenyang_crop(path, "USGSDEM");
  const auto probe = probe_raster(path.string());
  ASSERT_TRUE(probe.ok());
  EXPECT_EQ(probe->sample_type, "Int16");
  EXPECT_EQ(probe->vertical_unit, "m");
}

TEST(GdalSources, SaintHelensUsgsDemInUtm) {
  FVSS_SHARED_FILE_OR_SKIP(path, "dem/usgsdem/SainteHelens.dem");
  const auto probe = probe_raster(path.string());
  ASSERT_TRUE(probe.ok()) << probe.error();
  EXPECT_EQ(probe->width_px, 327);
  EXPECT_EQ(probe->height_px, 468);
  EXPECT_DOUBLE_EQ(probe->geotransform[0], 557805.0);
  EXPECT_DOUBLE_EQ(probe->geotransform[3], 5122005.0);
  EXPECT_DOUBLE_EQ(probe->geotransform[1], 30.0);
  EXPECT_NE(probe->crs_wkt.find("NAD27"), std::string::npos);
  const auto range = elevation_range(path.string());
  ASSERT_TRUE(range.ok()) << range.error();
  EXPECT_EQ(range->min, 682.0);
  EXPECT_EQ(range->max, 2543.0);
}

TEST(GdalSources, Etopo5FromFerretDatasets) {
  const auto path = fvss::test::etopo5_path();
  const auto probe = probe_raster(path.string());
  ASSERT_TRUE(probe.ok()) << probe.error();
  EXPECT_EQ(probe->driver, "netCDF");
  EXPECT_EQ(probe->width_px, 4320);
  EXPECT_EQ(probe->height_px, 2161);
  EXPECT_TRUE(probe->crs_wkt.empty()) << "ETOPO5 declares no CRS; the pipeline must be told";
  EXPECT_NEAR(probe->geotransform[3], 90.0 + kFiveArcMinutes / 2, 1e-9);
  EXPECT_NEAR(probe->geotransform[5], -kFiveArcMinutes, 1e-9);
  const auto range = elevation_range(path.string());
  ASSERT_TRUE(range.ok()) << range.error();
  EXPECT_EQ(range->min, -10376.0);
  EXPECT_EQ(range->max, 7833.0);
}

TEST(GdalSources, NotARasterIsOneClearError) {
  const auto dir = fvss::test::scratch_dir("gdal_not_a_raster");
  const auto path = dir / "notes.img";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("this is not an ERDAS Imagine file\n", f);
  std::fclose(f);
  const auto probe = probe_raster(path.string());
  ASSERT_FALSE(probe.ok());
  EXPECT_NE(probe.error().find("not a raster"), std::string::npos) << probe.error();
  EXPECT_EQ(probe.error().find('\n'), std::string::npos);
}
