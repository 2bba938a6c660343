#include "tests/bench/bench_inputs.h"

#include <cpl_conv.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <filesystem>
#include <vector>

#include "tests/pipeline/analytic_surface.h"

namespace fvss::bench {
namespace fs = std::filesystem;

std::string scratch_dir() {
  fs::create_directories(FVSS_BENCH_SCRATCH_DIR);
  return FVSS_BENCH_SCRATCH_DIR;
}

Result<std::string> saint_helens_source() {
  const std::string path = std::string(FVSS_SHARED_DATA_DIR) + "/dem/usgsdem/SainteHelens.dem";
  if (!fs::exists(path)) return Error{path + " is absent: the St Helens benchmarks need ../shared/data"};
  return path;
}

Result<std::string> saint_helens_4096() {
  const std::string out = scratch_dir() + "/SainteHelens_filled_4096.tif";
  if (fs::exists(out)) return out;
  auto source = saint_helens_source();
  if (!source) return source;
  GDALAllRegister();
  GDALDatasetH src = GDALOpen(source->c_str(), GA_ReadOnly);
  if (!src) return Error{"cannot open " + *source};
  const std::string filled = scratch_dir() + "/SainteHelens_filled.tif";
  GDALDatasetH copy = GDALCreateCopy(GDALGetDriverByName("GTiff"), filled.c_str(), src, FALSE, nullptr, nullptr, nullptr);
  GDALClose(src);
  if (!copy) return Error{"cannot write " + filled};
  GDALFillNodata(GDALGetRasterBand(copy, 1), nullptr, 100, 0, 0, nullptr, nullptr, nullptr);
  const char* args[] = {"-r", "cubic", "-ot", "Float32", "-ts", "4096", "4096", "-of", "GTiff", nullptr};
  GDALWarpAppOptions* options = GDALWarpAppOptionsNew(const_cast<char**>(args), nullptr);
  int usage_error = 0;
  GDALDatasetH warped = GDALWarp(out.c_str(), nullptr, 1, &copy, options, &usage_error);
  GDALWarpAppOptionsFree(options);
  GDALClose(copy);
  if (!warped) return Error{"gdalwarp to " + out + " failed"};
  GDALClose(warped);
  return out;
}

Result<std::string> synthetic_dem(int posts) {
  const std::string out = scratch_dir() + "/synthetic_" + std::to_string(posts) + ".tif";
  if (fs::exists(out)) return out;
  GDALAllRegister();
  const char* create[] = {"TILED=YES", "COMPRESS=NONE", "BIGTIFF=IF_SAFER", nullptr};
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(out.c_str(), posts, posts, 1, GDT_Float32,
                                                                            const_cast<char**>(create));
  if (!ds) return Error{"cannot create " + out};
  const double spacing = 30, x0 = 500000, y0 = 5100000;
  double gt[6] = {x0 - spacing / 2, spacing, 0, y0 + posts * spacing - spacing / 2, 0, -spacing};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  srs.importFromEPSG(32610);
  ds->SetSpatialRef(&srs);
  const auto height = test::rugged_terrain(1500, 25, 11);
  std::vector<float> row(static_cast<std::size_t>(posts));
  for (int j = 0; j < posts; ++j) {
    for (int i = 0; i < posts; ++i) row[static_cast<std::size_t>(i)] = static_cast<float>(height(i * spacing, (posts - 1 - j) * spacing));
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, j, posts, 1, row.data(), posts, 1, GDT_Float32, 0, 0) != CE_None) {
      GDALClose(ds);
      return Error{"cannot write " + out};
    }
  }
  GDALClose(ds);
  return out;
}

}  // namespace fvss::bench
