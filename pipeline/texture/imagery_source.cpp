#include "pipeline/texture/imagery_source.h"

#include <cpl_string.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdalwarper.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {

namespace {

std::string with_gdal_reason(std::string message) {
  const std::string reason = take_gdal_error();
  return reason.empty() ? message : message + ": " + reason;
}

// Bounding box in the frame of the source's outline (21 points a side: a warped rectangle's
// edges are curves) and its mean pixel size there.
Result<std::pair<FrameExtent, double>> warped_outline(GDALDatasetH source, const std::string& frame_wkt,
                                                      const std::string& path) {
  char** options = CSLSetNameValue(nullptr, "DST_SRS", frame_wkt.c_str());
  void* transformer = GDALCreateGenImgProjTransformer2(source, nullptr, options);
  CSLDestroy(options);
  if (!transformer) return Error{with_gdal_reason("imagery " + path + " cannot be transformed to the database frame")};
  const int width = GDALGetRasterXSize(source), height = GDALGetRasterYSize(source);
  std::vector<double> x, y, z;
  constexpr int kSteps = 20;
  for (int k = 0; k <= kSteps; ++k) {
    const double f = static_cast<double>(k) / kSteps;
    for (auto [px, py] : {std::pair{f * width, 0.0}, std::pair{f * width, 1.0 * height}, std::pair{0.0, f * height},
                          std::pair{1.0 * width, f * height}}) {
      x.push_back(px);
      y.push_back(py);
      z.push_back(0);
    }
  }
  // The pixel size: the frame distance of one pixel step at the centre, both axes.
  for (auto [px, py] : {std::pair{width / 2.0, height / 2.0}, std::pair{width / 2.0 + 1, height / 2.0},
                        std::pair{width / 2.0, height / 2.0 + 1}}) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(0);
  }
  std::vector<int> ok(x.size());
  GDALGenImgProjTransform(transformer, FALSE, static_cast<int>(x.size()), x.data(), y.data(), z.data(), ok.data());
  GDALDestroyGenImgProjTransformer(transformer);
  FrameExtent extent{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                     std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  const std::size_t outline = x.size() - 3;
  for (std::size_t i = 0; i < outline; ++i) {
    if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    extent.min_x_m = std::min(extent.min_x_m, x[i]), extent.max_x_m = std::max(extent.max_x_m, x[i]);
    extent.min_y_m = std::min(extent.min_y_m, y[i]), extent.max_y_m = std::max(extent.max_y_m, y[i]);
  }
  const std::size_t c = outline;
  if (!(extent.min_x_m < extent.max_x_m) || !ok[c] || !ok[c + 1] || !ok[c + 2])
    return Error{"imagery " + path + " cannot be placed in the database frame (its corners do not transform)"};
  const double step_x = std::hypot(x[c + 1] - x[c], y[c + 1] - y[c]);
  const double step_y = std::hypot(x[c + 2] - x[c], y[c + 2] - y[c]);
  return std::pair{extent, std::sqrt(step_x * step_y)};
}

std::string describe(const FrameExtent& e) {
  char text[160];
  std::snprintf(text, sizeof text, "x %.0f..%.0f m, y %.0f..%.0f m", e.min_x_m, e.max_x_m, e.min_y_m, e.max_y_m);
  return text;
}

}  // namespace

Result<std::unique_ptr<ImagerySource>> ImagerySource::open(const std::string& path, const formats::Frame& frame,
                                                           const FrameExtent& database) {
  ensure_gdal_ready();
  GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!dataset) return Error{with_gdal_reason("imagery " + path + " is not a raster GDAL can read")};
  std::unique_ptr<ImagerySource> source(new ImagerySource);
  source->path_ = path;
  source->idle_.push_back(dataset);  // owned from here on: the destructor closes it
  const int bands = GDALGetRasterCount(dataset);
  if (bands != 1 && bands != 3 && bands != 4)
    return Error{"imagery " + path + " has " + std::to_string(bands) + " bands (1 grey, 3 RGB or 4 RGBA expected)"};
  for (int b = 1; b <= bands; ++b)
    if (GDALGetRasterDataType(GDALGetRasterBand(dataset, b)) != GDT_Byte)
      return Error{"imagery " + path + " band " + std::to_string(b) + " is " +
                   GDALGetDataTypeName(GDALGetRasterDataType(GDALGetRasterBand(dataset, b))) +
                   ", not 8-bit (scale it first, e.g. gdal_translate -ot Byte -scale)"};
  source->bands_ = bands;
  if (!GDALGetSpatialRef(dataset))
    return Error{"imagery " + path + " declares no CRS (give it one, e.g. gdal_edit.py -a_srs EPSG:4326)"};
  OGRSpatialReference frame_srs;
  if (frame_srs.importFromProj4(frame.proj_definition.c_str()) != OGRERR_NONE)
    return Error{"the database frame '" + frame.proj_definition + "' is not a valid PROJ definition"};
  char* wkt = nullptr;
  frame_srs.exportToWkt(&wkt);
  source->frame_wkt_ = wkt;
  CPLFree(wkt);
  auto outline = warped_outline(dataset, source->frame_wkt_, path);
  if (!outline) return outline.take_error();
  source->extent_ = outline->first;
  source->pixel_size_m_ = outline->second;
  const FrameExtent& e = source->extent_;
  if (e.max_x_m <= database.min_x_m || e.min_x_m >= database.max_x_m || e.max_y_m <= database.min_y_m ||
      e.min_y_m >= database.max_y_m)
    return Error{"imagery " + path + " does not overlap the database (imagery covers " + describe(e) +
                 " of the frame, the database " + describe(database) + ")"};
  return source;
}

ImagerySource::~ImagerySource() {
  for (void* dataset : idle_) GDALClose(static_cast<GDALDatasetH>(dataset));
}

void* ImagerySource::borrow() const {
  {
    std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      void* dataset = idle_.back();
      idle_.pop_back();
      return dataset;
    }
  }
  return GDALOpenEx(path_.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
}

void ImagerySource::give_back(void* dataset) const {
  std::lock_guard lock(mutex_);
  idle_.push_back(dataset);
}

Result<RgbaImage> ImagerySource::sample(const TileFootprint& tile, std::uint32_t n) const {
  GDALDatasetH source = static_cast<GDALDatasetH>(borrow());
  if (!source) return Error{with_gdal_reason("imagery " + path_ + " could not be reopened")};
  const double spacing = texel_spacing_m(tile, n);
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDatasetH target = GDALCreate(mem, "", static_cast<int>(n), static_cast<int>(n), 4, GDT_Byte, nullptr);
  // GDAL's rows run north to south and its geotransform names pixel corners: texel centres sit
  // on the tile's texel grid, the first row is the northern one.
  double transform[6] = {tile.origin_x_m - spacing / 2, spacing, 0, tile.origin_y_m + (n - 0.5) * spacing, 0, -spacing};
  GDALSetGeoTransform(target, transform);
  GDALSetProjection(target, frame_wkt_.c_str());

  GDALWarpOptions* warp = GDALCreateWarpOptions();
  warp->hSrcDS = source;
  warp->hDstDS = target;
  const int colour_bands = bands_ == 1 ? 1 : 3;
  warp->nBandCount = colour_bands;
  warp->panSrcBands = static_cast<int*>(CPLMalloc(sizeof(int) * colour_bands));
  warp->panDstBands = static_cast<int*>(CPLMalloc(sizeof(int) * colour_bands));
  for (int b = 0; b < colour_bands; ++b) warp->panSrcBands[b] = warp->panDstBands[b] = b + 1;
  if (bands_ == 4) warp->nSrcAlphaBand = 4;
  warp->nDstAlphaBand = 4;
  warp->eResampleAlg = pixel_size_m_ < spacing / 1.5 ? GRA_Average : GRA_Bilinear;
  warp->pfnTransformer = GDALGenImgProjTransform;
  warp->pTransformerArg = GDALCreateGenImgProjTransformer2(source, target, nullptr);
  Status status = Ok{};
  if (!warp->pTransformerArg) {
    status = Error{with_gdal_reason("imagery " + path_ + " cannot be warped to the tile")};
  } else {
    GDALWarpOperation operation;
    if (operation.Initialize(warp) != CE_None ||
        operation.ChunkAndWarpImage(0, 0, static_cast<int>(n), static_cast<int>(n)) != CE_None)
      status = Error{with_gdal_reason("imagery " + path_ + " could not be warped")};
    GDALDestroyGenImgProjTransformer(warp->pTransformerArg);
  }
  GDALDestroyWarpOptions(warp);
  give_back(source);

  RgbaImage image(n, n);
  if (status.ok()) {
    std::vector<std::uint8_t> row(n);
    for (int band = 1; band <= 4 && status.ok(); ++band) {
      const int from_band = band <= 3 && colour_bands == 1 ? 1 : band;
      for (std::uint32_t r = 0; r < n; ++r) {
        if (GDALRasterIO(GDALGetRasterBand(target, from_band), GF_Read, 0, static_cast<int>(r), static_cast<int>(n), 1,
                         row.data(), static_cast<int>(n), 1, GDT_Byte, 0, 0) != CE_None) {
          status = Error{with_gdal_reason("imagery " + path_ + " warp result could not be read")};
          break;
        }
        const std::uint32_t y = n - 1 - r;
        for (std::uint32_t x = 0; x < n; ++x) image.at(x, y)[band - 1] = row[x];
      }
    }
  }
  GDALClose(target);
  if (!status) return status.take_error();
  return image;
}

}  // namespace fvss::pipeline
