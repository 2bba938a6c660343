#include "pipeline/ingest/fractal_synth.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <sys/statvfs.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "pipeline/common/atomic_output.h"
#include "pipeline/ingest/fractal_detail.h"
#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {
namespace {

constexpr int kSeedCells = 4;
constexpr long long kBlockRows = 256, kBlockColumns = 4096;
// The seed grid: heights 400 +- 350 m, refined with a rugged but plausible roughness.
constexpr double kBaseM = 400.0, kSeedReliefM = 350.0, kRoughness = 0.3, kHurst = 0.8;

class SyntheticTerrain {
 public:
  SyntheticTerrain(int size, std::uint64_t seed)
      : detail_({levels_for(size), seed, kRoughness, kHurst}, DetailPlacement{kSeedCells, kSeedCells, 0, 0, 0}) {
    seed_.reset({0, 0, kSeedCells, kSeedCells});
    const std::uint64_t key = level_key(seed, -1);
    for (int r = 0; r < kSeedCells; ++r)
      for (int c = 0; c < kSeedCells; ++c) seed_.at(c, r) = static_cast<float>(kBaseM + kSeedReliefM * hash_unit(key, c, r));
  }
  void block(const PixelRect& rect, RectGrid<double>& out) const { detail_.synthesize(seed_, rect, out); }

 private:
  static int levels_for(int size) {
    int m = 0;
    while ((static_cast<long long>(kSeedCells) << m) < size) ++m;
    return m;
  }
  RectGrid<float> seed_;
  FractalDetail detail_;
};

struct Georef {
  OGRSpatialReference srs;
  double gt[6];
};

Georef utm_georef(const SynthOptions& o) {
  Georef g;
  const int zone = static_cast<int>(std::floor((o.centre_lon_deg + 180.0) / 6.0)) % 60 + 1;
  g.srs.importFromEPSG((o.centre_lat_deg >= 0 ? 32600 : 32700) + zone);
  g.srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference geo;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &g.srs));
  double x = o.centre_lon_deg, y = o.centre_lat_deg;
  if (ct) ct->Transform(1, &x, &y);
  // Sample centres on multiples of the spacing, as USGS DEMs have them: GDAL's USGS DEM writer
  // snaps profiles to that lattice, so any other placement would come back shifted half a post.
  const double half = 0.5 * (o.size - 1) * o.spacing_m;
  const double x0 = std::round((x - half) / o.spacing_m) * o.spacing_m - 0.5 * o.spacing_m;
  const double y0 = std::round((y + half) / o.spacing_m) * o.spacing_m + 0.5 * o.spacing_m;
  const double gt[6] = {x0, o.spacing_m, 0, y0, 0, -o.spacing_m};
  std::copy(gt, gt + 6, g.gt);
  return g;
}

Status check_size(const SynthOptions& o, const std::string& format) {
  if (o.size < 2 || o.size > kMaxSynthSize)
    return Error{"--size " + std::to_string(o.size) + " is out of range (2 .. " + std::to_string(kMaxSynthSize) + ")"};
  if (format == "USGSDEM" && o.size > kMaxSynthUsgsDemSize)
    return Error{"--size " + std::to_string(o.size) + " is too large for a USGS DEM (GDAL writes it from memory; at most " +
                 std::to_string(kMaxSynthUsgsDemSize) + ")"};
  if (!(o.spacing_m > 0 && std::isfinite(o.spacing_m))) return Error{"--spacing must be a positive number of metres"};
  return Ok{};
}

std::string megabytes(double bytes) { return std::to_string(static_cast<long long>(std::ceil(bytes / 1e6))) + " MB"; }

Status check_space(const SynthOptions& o, const std::string& format) {
  const double samples = static_cast<double>(o.size) * o.size;
  const double bytes = samples * (format == "USGSDEM" ? 4.0 + 7.0 : 4.0) * 1.01;  // a temporary GeoTIFF, then ASCII
  const std::filesystem::path dir = std::filesystem::path(o.output).has_parent_path()
                                        ? std::filesystem::path(o.output).parent_path()
                                        : std::filesystem::path(".");
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) == 0) {
    const double free_bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
    if (bytes > free_bytes)
      return Error{o.output + ": needs " + megabytes(bytes) + " but only " + megabytes(free_bytes) + " are free there"};
  }
  return Ok{};
}

Status write_blocks(GDALDataset& ds, const SynthOptions& o, const std::function<void(double)>& progress) {
  const SyntheticTerrain terrain(o.size, o.seed);
  GDALRasterBand* band = ds.GetRasterBand(1);
  RectGrid<double> cells;
  std::vector<float> out;
  const long long n = o.size;
  for (long long r0 = 0; r0 < n; r0 += kBlockRows) {
    for (long long c0 = 0; c0 < n; c0 += kBlockColumns) {
      const PixelRect rect{c0, r0, std::min(n, c0 + kBlockColumns), std::min(n, r0 + kBlockRows)};
      terrain.block(rect, cells);
      out.assign(cells.v.begin(), cells.v.end());
      if (band->RasterIO(GF_Write, static_cast<int>(c0), static_cast<int>(r0), static_cast<int>(rect.width()),
                         static_cast<int>(rect.height()), out.data(), static_cast<int>(rect.width()),
                         static_cast<int>(rect.height()), GDT_Float32, 0, 0) != CE_None)
        return Error{o.output + ": write failed (" + take_gdal_error() + ")"};
    }
    if (progress) progress(static_cast<double>(std::min(n, r0 + kBlockRows)) / n);
  }
  return Ok{};
}

Result<DatasetPtr> create_float_raster(const std::string& driver, const std::string& path, const SynthOptions& o) {
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName(driver.c_str());
  if (!drv) return Error{"GDAL has no " + driver + " driver"};
  const char* tiff_options[] = {"TILED=YES", "BIGTIFF=IF_SAFER", nullptr};
  DatasetPtr ds(drv->Create(path.c_str(), o.size, o.size, 1, GDT_Float32,
                            driver == "GTiff" ? const_cast<char**>(tiff_options) : nullptr));
  if (!ds) return Error{o.output + ": cannot create (" + take_gdal_error() + ")"};
  Georef g = utm_georef(o);
  ds->SetGeoTransform(g.gt);
  ds->SetSpatialRef(&g.srs);
  ds->GetRasterBand(1)->SetUnitType("m");
  return ds;
}

}  // namespace

Result<std::string> synth_format(const SynthOptions& o) {
  if (!o.format.empty()) {
    for (const char* f : {"GTiff", "HFA", "USGSDEM"})
      if (o.format == f) return std::string(f);
    return Error{"--format '" + o.format + "' is not one of GTiff, HFA, USGSDEM"};
  }
  const std::string ext = std::filesystem::path(o.output).extension().string();
  if (ext == ".tif" || ext == ".tiff") return std::string("GTiff");
  if (ext == ".img") return std::string("HFA");
  if (ext == ".dem") return std::string("USGSDEM");
  return Error{o.output + ": cannot tell the format from the name; use .tif, .img or .dem, or --format"};
}

Status write_synthetic_dem(const SynthOptions& o, const std::function<void(double)>& progress) {
  ensure_gdal_ready();
  auto format = synth_format(o);
  if (!format) return format.take_error();
  if (Status st = check_size(o, *format); !st) return st;
  AtomicOutputs outputs;
  auto tmp = outputs.add(o.output);
  if (!tmp) return tmp.take_error();
  if (Status st = check_space(o, *format); !st) return st;
  if (*format != "USGSDEM") {
    auto ds = create_float_raster(*format, *tmp, o);
    if (!ds) return ds.take_error();
    if (Status st = write_blocks(**ds, o, progress); !st) return st;
    ds.value().reset();
    return outputs.commit();
  }
  // USGS DEM: GDAL only writes it as a copy of another raster, so write a GeoTIFF first.
  AtomicOutputs scratch;
  auto tiff = scratch.add(*tmp + ".tif");
  if (!tiff) return tiff.take_error();
  auto ds = create_float_raster("GTiff", *tiff, o);
  if (!ds) return ds.take_error();
  if (Status st = write_blocks(**ds, o, progress); !st) return st;
  GDALDriver* dem = GetGDALDriverManager()->GetDriverByName("USGSDEM");
  DatasetPtr copy(dem->CreateCopy(tmp->c_str(), ds->get(), FALSE, nullptr, nullptr, nullptr));
  if (!copy) return Error{o.output + ": the USGS DEM writer failed (" + take_gdal_error() + ")"};
  copy.reset();
  return outputs.commit();
}

}  // namespace fvss::pipeline
