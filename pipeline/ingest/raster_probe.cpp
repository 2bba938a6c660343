#include "pipeline/ingest/raster_probe.h"

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {

Result<RasterProbe> probe_raster(const std::string& path) {
  auto opened = open_raster(path);
  if (!opened) return opened.take_error();
  GDALDataset& ds = *opened.value();
  GDALRasterBand& band = *ds.GetRasterBand(1);

  RasterProbe p;
  p.path = path;
  p.driver = ds.GetDriver() ? ds.GetDriver()->GetDescription() : "";
  p.width_px = ds.GetRasterXSize();
  p.height_px = ds.GetRasterYSize();
  p.has_geotransform = ds.GetGeoTransform(p.geotransform.data()) == CE_None;
  if (const OGRSpatialReference* srs = ds.GetSpatialRef()) {
    char* wkt = nullptr;
    if (srs->exportToWkt(&wkt) == OGRERR_NONE && wkt) p.crs_wkt = wkt;
    CPLFree(wkt);
  }
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  if (has_nodata) p.nodata = nodata;
  p.vertical_unit = band.GetUnitType() ? band.GetUnitType() : "";
  p.sample_type = GDALGetDataTypeName(band.GetRasterDataType());
  return p;
}

Result<ElevationRange> elevation_range(const std::string& path) {
  auto opened = open_raster(path);
  if (!opened) return opened.take_error();
  GDALDataset& ds = *opened.value();
  GDALRasterBand& band = *ds.GetRasterBand(1);
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);

  ElevationRange range{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0};
  const int width = ds.GetRasterXSize();
  std::vector<double> row(static_cast<std::size_t>(width));
  // Row by row: memory stays one row whatever the raster's size.
  for (int y = 0; y < ds.GetRasterYSize(); ++y) {
    if (band.RasterIO(GF_Read, 0, y, width, 1, row.data(), width, 1, GDT_Float64, 0, 0) != CE_None)
      return Error{path + ": read failed at row " + std::to_string(y) + " (" + take_gdal_error() + ")"};
    for (double v : row) {
      if (!std::isfinite(v) || (has_nodata && v == nodata)) continue;
      range.min = std::min(range.min, v);
      range.max = std::max(range.max, v);
      ++range.valid_samples;
    }
  }
  if (range.valid_samples == 0) return Error{path + ": every sample is no-data"};
  return range;
}

}  // namespace fvss::pipeline
