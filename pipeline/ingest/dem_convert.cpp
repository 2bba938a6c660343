#include "pipeline/ingest/dem_convert.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "pipeline/common/atomic_output.h"
#include "pipeline/ingest/dted_cells.h"
#include "pipeline/ingest/raster_warp.h"
#include "pipeline/ingest/source_vrt.h"

namespace fvss::pipeline {
namespace {

// GDAL's USGS DEM writer holds the whole grid as 16-bit integers.
constexpr long long kMaxUsgsDemSamples = 128LL << 20;

enum class Target { kCopy, kUsgsDem, kDted };

struct TargetFormat {
  Target kind;
  std::string driver;
  int dted_level = -1;  // -1: from the source (.ded)
};

Result<TargetFormat> target_of(const std::string& output) {
  std::string ext = std::filesystem::path(output).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".tif" || ext == ".tiff") return TargetFormat{Target::kCopy, "GTiff"};
  if (ext == ".img") return TargetFormat{Target::kCopy, "HFA"};
  if (ext == ".nc") return TargetFormat{Target::kCopy, "netCDF"};
  if (ext == ".dem") return TargetFormat{Target::kUsgsDem, "USGSDEM"};
  if (ext == ".dt0" || ext == ".dt1" || ext == ".dt2") return TargetFormat{Target::kDted, "DTED", ext[3] - '0'};
  if (ext == ".ded") return TargetFormat{Target::kDted, "DTED", -1};
  return Error{output + ": unknown output format (use .tif, .img, .nc, .dem, .dt0, .dt1, .dt2 or .ded)"};
}

Status copy_with(GDALDataset& vrt, const std::string& driver, const std::string& path, const std::string& shown) {
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver.c_str());
  if (!drv) return Error{"GDAL has no " + driver + " driver"};
  const char* tiff[] = {"TILED=YES", "BIGTIFF=IF_SAFER", nullptr};
  DatasetPtr out(drv->CreateCopy(path.c_str(), &vrt, FALSE, driver == "GTiff" ? const_cast<char**>(tiff) : nullptr,
                                 nullptr, nullptr));
  if (!out) return Error{shown + ": the " + driver + " writer failed (" + take_gdal_error() + ")"};
  return Ok{};
}

// USGS DEMs are geographic (on one of four datums) or UTM, with posts on multiples of the spacing.
bool usgs_ready(GDALDataset& vrt) {
  const OGRSpatialReference* srs = vrt.GetSpatialRef();
  if (!srs) return false;
  int north = 0;
  bool crs_ok = srs->GetUTMZone(&north) != 0;
  if (srs->IsGeographic()) {
    for (const char* datum : {"NAD27", "WGS72", "WGS84", "NAD83"}) {
      OGRSpatialReference d;
      d.SetWellKnownGeogCS(datum);
      crs_ok = crs_ok || srs->IsSameGeogCS(&d);
    }
  }
  double gt[6];
  vrt.GetGeoTransform(gt);
  const auto on_lattice = [](double corner, double step) {
    const double k = (corner + 0.5 * step) / step;
    return std::abs(k - std::round(k)) < 1e-6;
  };
  return crs_ok && gt[2] == 0 && gt[4] == 0 && std::abs(std::abs(gt[1]) - std::abs(gt[5])) < 1e-9 * std::abs(gt[1]) &&
         on_lattice(gt[0], gt[1]) && on_lattice(gt[3], gt[5]);
}

// The source resampled onto an aligned WGS 84 geographic grid at (about) its own resolution,
// in whole arc-seconds as USGS geographic DEMs are.
Result<TargetGrid> usgs_grid(SourceVrt& src) {
  OGRSpatialReference geo;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference from(*src.vrt->GetSpatialRef());
  from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&from, &geo));
  double gt[6];
  src.vrt->GetGeoTransform(gt);
  const int w = src.vrt->GetRasterXSize(), h = src.vrt->GetRasterYSize();
  const double x1 = gt[0] + gt[1] * w + gt[2] * h, y1 = gt[3] + gt[4] * w + gt[5] * h;
  double west, south, east, north;
  if (!ct || !ct->TransformBounds(std::min(gt[0], x1), std::min(gt[3], y1), std::max(gt[0], x1), std::max(gt[3], y1),
                                  &west, &south, &east, &north, 21))
    return Error{src.georef.path + ": its extent has no geographic position"};
  const double step = std::max(1.0, std::round((north - south) * 3600.0 / h)) / 3600.0;
  const double c0 = std::floor(west / step), c1 = std::ceil(east / step), r0 = std::floor(south / step), r1 = std::ceil(north / step);
  char* wkt = nullptr;
  geo.exportToWkt(&wkt);
  TargetGrid g{wkt ? wkt : "", (c0 - 0.5) * step, (r0 - 0.5) * step, (c1 + 0.5) * step, (r1 + 0.5) * step,
               static_cast<int>(c1 - c0 + 1), static_cast<int>(r1 - r0 + 1)};
  CPLFree(wkt);
  return g;
}

Status write_usgs_dem(SourceVrt& src, const std::string& tmp, const std::string& shown) {
  AtomicOutputs scratch;
  DatasetPtr regridded;
  GDALDataset* from = src.vrt.get();
  if (!usgs_ready(*src.vrt)) {
    auto grid = usgs_grid(src);
    if (!grid) return grid.take_error();
    if (static_cast<long long>(grid->columns) * grid->rows > kMaxUsgsDemSamples)
      return Error{shown + ": too large for a USGS DEM (" + std::to_string(grid->columns) + " x " + std::to_string(grid->rows) + " posts)"};
    auto tiff = scratch.add(tmp + ".tif");
    if (!tiff) return tiff.take_error();
    auto warped = warp_to_grid(*src.vrt, *grid, false, *tiff);
    if (!warped) return Error{shown + ": " + warped.error()};
    regridded = std::move(warped.value());
    from = regridded.get();
  }
  if (static_cast<long long>(from->GetRasterXSize()) * from->GetRasterYSize() > kMaxUsgsDemSamples)
    return Error{shown + ": too large for a USGS DEM (GDAL's writer holds it in memory); crop it with --bounds"};
  return copy_with(*from, "USGSDEM", tmp, shown);
}

}  // namespace

Result<std::vector<std::string>> convert_dem(const ConvertOptions& o) {
  auto target = target_of(o.output);
  if (!target) return target.take_error();
  auto src = open_source_vrt(o.input, o.source_crs, o.bounds);
  if (!src) return src.take_error();
  AtomicOutputs outputs;
  std::vector<std::string> written;
  if (target->kind == Target::kDted) {
    const int level = o.dted_level >= 0 ? o.dted_level : target->dted_level >= 0 ? target->dted_level : dted_level_for(src->georef);
    if (level > 2) return Error{"--dted-level must be 0, 1 or 2"};
    auto cells = write_dted_cells(*src, o, level, outputs);
    if (!cells) return cells.take_error();
    written = *cells;
  } else {
    auto tmp = outputs.add(o.output);
    if (!tmp) return tmp.take_error();
    Status st = target->kind == Target::kUsgsDem ? write_usgs_dem(*src, *tmp, o.output)
                                                 : copy_with(*src->vrt, target->driver, *tmp, o.output);
    if (!st) return st.take_error();
    written.push_back(o.output);
  }
  if (Status st = outputs.commit(); !st) return st.take_error();
  return written;
}

}  // namespace fvss::pipeline
