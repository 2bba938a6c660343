#include "pipeline/ingest/source_georef.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>

#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/vertical_units.h"

namespace fvss::pipeline {
namespace {

Result<std::string> resolve_crs(GDALDataset& ds, const std::string& path, const std::string& source_crs,
                                bool* assigned) {
  *assigned = false;
  if (const OGRSpatialReference* srs = ds.GetSpatialRef(); srs && !srs->IsEmpty()) {
    char* wkt = nullptr;
    std::string out;
    if (srs->exportToWkt(&wkt) == OGRERR_NONE && wkt) out = wkt;
    CPLFree(wkt);
    if (!out.empty()) return out;
  }
  if (source_crs.empty())
    return Error{path + ": the file declares no coordinate system; name it with --source-crs (e.g. --source-crs EPSG:4326)"};
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(source_crs.c_str()) != OGRERR_NONE)
    return Error{"--source-crs '" + source_crs + "' is not a coordinate system GDAL knows"};
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  *assigned = true;
  return out;
}

std::size_t block_bytes_of(GDALRasterBand& band) {
  int bx = 0, by = 0;
  band.GetBlockSize(&bx, &by);
  return static_cast<std::size_t>(bx) * static_cast<std::size_t>(by) * sizeof(float);
}

}  // namespace

std::array<double, 6> snap_global_columns(const std::array<double, 6>& gt, int columns, bool* wraps) {
  *wraps = false;
  std::array<double, 6> out = gt;
  const double step = std::abs(gt[1]);
  if (gt[2] != 0.0 || gt[4] != 0.0 || step <= 0.0) return out;
  if (std::abs(columns * step - 360.0) > 0.5 * step) return out;
  const double exact = 360.0 / columns;
  const double first_centre = gt[0] + 0.5 * gt[1];
  out[1] = std::copysign(exact, gt[1]);
  out[0] = first_centre - 0.5 * out[1];
  *wraps = true;
  return out;
}

Result<SourceGeoref> describe_source(GDALDataset& ds, const std::string& path, const std::string& source_crs) {
  SourceGeoref g;
  g.path = path;
  g.driver = ds.GetDriver() ? ds.GetDriver()->GetDescription() : "";
  g.width_px = ds.GetRasterXSize();
  g.height_px = ds.GetRasterYSize();
  if (g.width_px < 2 || g.height_px < 2) return Error{path + ": a raster needs at least 2 x 2 samples"};
  if (ds.GetGeoTransform(g.geotransform.data()) != CE_None)
    return Error{path + ": the file has no georeferencing (no geotransform)"};
  const auto& gt = g.geotransform;
  if (!(std::isfinite(gt[0]) && std::isfinite(gt[3])) || gt[1] * gt[5] - gt[2] * gt[4] == 0.0)
    return Error{path + ": the file's geotransform is degenerate"};

  auto wkt = resolve_crs(ds, path, source_crs, &g.crs_assigned);
  if (!wkt) return wkt.take_error();
  g.crs_wkt = *wkt;
  OGRSpatialReference srs;
  srs.importFromWkt(g.crs_wkt.c_str());
  g.geographic = srs.IsGeographic() != 0;
  if (!g.geographic && !srs.IsProjected())
    return Error{path + ": its coordinate system is neither geographic nor projected"};

  if (g.geographic) {
    const auto snapped = snap_global_columns(g.geotransform, g.width_px, &g.wraps_longitude);
    if (snapped != g.geotransform) {
      char note[160];
      std::snprintf(note, sizeof note, "column step %.9g snapped to 360/%d degrees", g.geotransform[1], g.width_px);
      g.correction = note;
      g.geotransform = snapped;
    }
  }

  GDALRasterBand& band = *ds.GetRasterBand(1);
  int has = 0;
  const double scale = band.GetScale(&has);
  if (has && scale != 0.0) g.band_scale = scale;
  const double offset = band.GetOffset(&has);
  if (has) g.band_offset = offset;
  const double nodata = band.GetNoDataValue(&has);
  if (has) g.nodata = nodata;
  auto unit = metres_per_vertical_unit(band.GetUnitType() ? band.GetUnitType() : "");
  if (!unit) return Error{path + ": " + unit.error()};
  g.metres_per_unit = *unit;
  g.block_bytes = block_bytes_of(band);
  return g;
}

}  // namespace fvss::pipeline
