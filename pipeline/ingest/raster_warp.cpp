#include "pipeline/ingest/raster_warp.h"

#include <gdal_priv.h>
#include <gdal_utils.h>

#include <cstdio>
#include <vector>

namespace fvss::pipeline {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

Result<DatasetPtr> warp_to_grid(GDALDataset& source, const TargetGrid& g, bool int16, const std::string& path) {
  const std::vector<std::string> args = {
      "-of", path.empty() ? "MEM" : "GTiff", "-t_srs", g.crs_wkt, "-te", num(g.min_x), num(g.min_y), num(g.max_x),
      num(g.max_y), "-ts", std::to_string(g.columns), std::to_string(g.rows), "-r", "bilinear", "-dstnodata", "-32767",
      "-ot", int16 ? "Int16" : "Float32", "-wm", "64", "-co", "TILED=YES", "-co", "BIGTIFF=IF_SAFER"};
  std::vector<char*> argv;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (path.empty() && args[i] == "-co") {  // creation options are for the GeoTIFF only
      ++i;
      continue;
    }
    argv.push_back(const_cast<char*>(args[i].c_str()));
  }
  argv.push_back(nullptr);
  GDALWarpAppOptions* opts = GDALWarpAppOptionsNew(argv.data(), nullptr);
  if (!opts) return Error{"internal: bad warp options"};
  GDALDatasetH src = GDALDataset::ToHandle(&source);
  int usage_error = 0;
  GDALDatasetH out = GDALWarp(path.c_str(), nullptr, 1, &src, opts, &usage_error);
  GDALWarpAppOptionsFree(opts);
  if (!out) return Error{"resampling failed (" + take_gdal_error() + ")"};
  return DatasetPtr(GDALDataset::FromHandle(out));
}

}  // namespace fvss::pipeline
