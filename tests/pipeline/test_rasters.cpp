#include "tests/pipeline/test_rasters.h"

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <vector>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::test {

void write_raster(const std::string& path, const RasterSpec& spec, const std::function<double(int, int)>& value) {
  pipeline::ensure_gdal_ready();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(spec.driver.c_str());
  ASSERT_NE(drv, nullptr) << spec.driver;
  GDALDataset* ds = drv->Create(path.c_str(), spec.width, spec.height, 1, spec.int16 ? GDT_Int16 : GDT_Float32, nullptr);
  ASSERT_NE(ds, nullptr) << path;
  std::array<double, 6> gt = spec.geotransform;
  ds->SetGeoTransform(gt.data());
  if (!spec.crs.empty()) {
    OGRSpatialReference srs;
    srs.SetFromUserInput(spec.crs.c_str());
    ds->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (!spec.unit.empty()) band->SetUnitType(spec.unit.c_str());
  if (spec.nodata) band->SetNoDataValue(*spec.nodata);
  std::vector<float> row(static_cast<std::size_t>(spec.width));
  for (int r = 0; r < spec.height; ++r) {
    for (int c = 0; c < spec.width; ++c) row[c] = static_cast<float>(value(c, r));
    ASSERT_EQ(band->RasterIO(GF_Write, 0, r, spec.width, 1, row.data(), spec.width, 1, GDT_Float32, 0, 0), CE_None);
  }
  GDALClose(ds);
}

std::vector<float> read_samples(const std::string& path, int col0, int row0, int width, int height) {
  pipeline::ensure_gdal_ready();
  std::vector<float> out(static_cast<std::size_t>(width) * height, NAN);
  GDALDataset* ds = GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY);
  EXPECT_NE(ds, nullptr) << path;
  if (!ds) return out;
  EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, col0, row0, width, height, out.data(), width, height, GDT_Float32,
                                           0, 0),
            CE_None);
  GDALClose(ds);
  return out;
}

void gdal_translate(const std::string& in, const std::string& out, const std::vector<std::string>& args) {
  pipeline::ensure_gdal_ready();
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  GDALTranslateOptions* opts = GDALTranslateOptionsNew(argv.data(), nullptr);
  ASSERT_NE(opts, nullptr);
  GDALDatasetH src = GDALOpen(in.c_str(), GA_ReadOnly);
  ASSERT_NE(src, nullptr) << in;
  int usage_error = 0;
  GDALDatasetH dst = GDALTranslate(out.c_str(), src, opts, &usage_error);
  GDALTranslateOptionsFree(opts);
  GDALClose(src);
  ASSERT_NE(dst, nullptr) << out << ": " << CPLGetLastErrorMsg();
  GDALClose(dst);
}

}  // namespace fvss::test
