#include "pipeline/ingest/source_vrt.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <vrtdataset.h>

#include <cmath>
#include <memory>

#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {
namespace {

// Columns [c0, c1) and rows [r0, r1) of source pixels covering the bounds; columns of a source
// that wraps in longitude may run past either edge (read modulo the width).
Result<PixelRect> window_of(const SourceGeoref& g, const RegionBounds& b) {
  auto bsrs = srs_from_user(b.crs, "--bounds-crs");
  if (!bsrs) return bsrs.take_error();
  OGRSpatialReference src;
  src.importFromWkt(g.crs_wkt.c_str());
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&bsrs.value(), &src));
  double x0, y0, x1, y1;
  if (!ct || !ct->TransformBounds(b.min_x, b.min_y, b.max_x, b.max_y, &x0, &y0, &x1, &y1, 21))
    return Error{"--bounds cannot be placed in the source's coordinate system"};
  const auto& gt = g.geotransform;
  if (gt[2] != 0 || gt[4] != 0) return Error{g.path + ": cropping a rotated raster is not supported; convert it whole"};
  if (g.geographic && g.wraps_longitude) {  // bring the box next to the raster's first column
    const double shift = 360.0 * std::floor((x0 - gt[0]) / 360.0);
    x0 -= shift, x1 -= shift;
  }
  double c0 = (x0 - gt[0]) / gt[1], c1 = (x1 - gt[0]) / gt[1], r0 = (y0 - gt[3]) / gt[5], r1 = (y1 - gt[3]) / gt[5];
  if (c0 > c1) std::swap(c0, c1);
  if (r0 > r1) std::swap(r0, r1);
  // Every pixel the box touches (a box edge on a sample centre keeps that sample).
  PixelRect w{static_cast<long long>(std::floor(c0)), static_cast<long long>(std::floor(r0)),
              static_cast<long long>(std::ceil(c1)), static_cast<long long>(std::ceil(r1))};
  if (g.wraps_longitude) {
    w.c1 = std::min(w.c1, w.c0 + g.width_px);
    w.r0 = std::clamp(w.r0, 0LL, static_cast<long long>(g.height_px));
    w.r1 = std::clamp(w.r1, 0LL, static_cast<long long>(g.height_px));
  } else {
    w = clamp_rect(w, g.width_px, g.height_px);
  }
  if (w.width() < 2 || w.height() < 2) return Error{"--bounds lie outside " + g.path};
  return w;
}

}  // namespace

Result<SourceVrt> open_source_vrt(const std::string& path, const std::string& source_crs,
                                  const std::optional<RegionBounds>& bounds) {
  SourceVrt out;
  auto ds = open_raster(path);
  if (!ds) return ds.take_error();
  auto g = describe_source(**ds, path, source_crs);
  if (!g) return g.take_error();
  out.source = std::move(ds.value());
  out.georef = std::move(g.value());
  const SourceGeoref& sg = out.georef;
  PixelRect w{0, 0, sg.width_px, sg.height_px};
  if (bounds) {
    auto win = window_of(sg, *bounds);
    if (!win) return win.take_error();
    w = *win;
  }
  out.vrt.reset(static_cast<GDALDataset*>(GDALDataset::FromHandle(VRTCreate(static_cast<int>(w.width()), static_cast<int>(w.height())))));
  auto* vrt = static_cast<VRTDataset*>(out.vrt.get());
  const auto& gt = sg.geotransform;
  double vgt[6] = {gt[0] + w.c0 * gt[1] + w.r0 * gt[2], gt[1], gt[2], gt[3] + w.c0 * gt[4] + w.r0 * gt[5], gt[4], gt[5]};
  vrt->SetGeoTransform(vgt);
  OGRSpatialReference srs;
  srs.importFromWkt(sg.crs_wkt.c_str());
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // the geotransform's x is the longitude
  vrt->SetSpatialRef(&srs);
  vrt->AddBand(GDT_Float32, nullptr);
  auto* band = static_cast<VRTSourcedRasterBand*>(vrt->GetRasterBand(1));
  band->SetNoDataValue(kVoidValue);
  band->SetUnitType("m");
  GDALRasterBand* src = out.source->GetRasterBand(1);
  // Int16 sources without a declared no-data use the SRTM/DTED void convention, -32768.
  const double src_nodata = sg.nodata ? *sg.nodata : (src->GetRasterDataType() == GDT_Int16 ? -32768.0 : VRT_NODATA_UNSET);
  const double ratio = sg.band_scale * sg.metres_per_unit, offset = sg.band_offset * sg.metres_per_unit;
  // One source per contiguous run of columns (two when a wrapped window crosses the seam).
  for (long long done = 0; done < w.width();) {
    const long long col = ((w.c0 + done) % sg.width_px + sg.width_px) % sg.width_px;
    const long long run = std::min(w.width() - done, sg.width_px - col);
    band->AddComplexSource(src, static_cast<double>(col), static_cast<double>(w.r0), static_cast<double>(run),
                           static_cast<double>(w.height()), static_cast<double>(done), 0.0, static_cast<double>(run),
                           static_cast<double>(w.height()), offset, ratio, src_nodata);
    done += run;
  }
  return out;
}

}  // namespace fvss::pipeline
