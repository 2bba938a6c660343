#include "pipeline/ingest/dted_cells.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "pipeline/ingest/raster_warp.h"

namespace fvss::pipeline {
namespace {

// Metres of one arc-second of latitude (a nautical mile, 1852 m, is one arc-minute).
constexpr double kMetresPerArcSecond = 1852.0 / 60.0;

struct GeoBox {
  double west, south, east, north;
};

std::string wgs84_wkt() {
  OGRSpatialReference s;
  s.SetWellKnownGeogCS("WGS84");
  char* wkt = nullptr;
  s.exportToWkt(&wkt);
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  return out;
}

Result<GeoBox> region_in_degrees(SourceVrt& src, const ConvertOptions& o) {
  if (o.bounds && o.bounds->crs == "EPSG:4326") return GeoBox{o.bounds->min_x, o.bounds->min_y, o.bounds->max_x, o.bounds->max_y};
  const OGRSpatialReference* from = src.vrt->GetSpatialRef();
  OGRSpatialReference geo;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference vrt_srs(*from);
  vrt_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&vrt_srs, &geo));
  // The extent of the sample centres, not of the pixels' outer edges: a source whose samples
  // end at 126 E covers no part of the 126 E cell.
  double gt[6];
  src.vrt->GetGeoTransform(gt);
  const double x0 = gt[0] + 0.5 * gt[1], y0 = gt[3] + 0.5 * gt[5];
  const double x1 = gt[0] + gt[1] * (src.vrt->GetRasterXSize() - 0.5), y1 = gt[3] + gt[5] * (src.vrt->GetRasterYSize() - 0.5);
  GeoBox b{};
  if (!ct || !ct->TransformBounds(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1), &b.west,
                                  &b.south, &b.east, &b.north, 21))
    return Error{o.input + ": its extent has no geographic position"};
  return b;
}

std::string cell_name(const ConvertOptions& o, int lon, int lat, bool single) {
  if (single) return o.output;
  const std::filesystem::path out(o.output);
  char tag[32];
  std::snprintf(tag, sizeof tag, "_%c%03d%c%02d", lon < 0 ? 'w' : 'e', std::abs(lon), lat < 0 ? 's' : 'n', std::abs(lat));
  return (out.parent_path() / (out.stem().string() + tag + out.extension().string())).string();
}

bool has_data(GDALDataset& cell) {
  const int w = cell.GetRasterXSize(), h = cell.GetRasterYSize();
  std::vector<std::int16_t> row(static_cast<std::size_t>(w));
  for (int r = 0; r < h; ++r) {
    if (cell.GetRasterBand(1)->RasterIO(GF_Read, 0, r, w, 1, row.data(), w, 1, GDT_Int16, 0, 0) != CE_None) return false;
    for (std::int16_t v : row)
      if (v != static_cast<std::int16_t>(kVoidValue)) return true;
  }
  return false;
}

}  // namespace

int dted_rows(int level) { return level == 0 ? 121 : level == 1 ? 1201 : 3601; }

int dted_columns(int level, int south_deg) {
  const int rows = dted_rows(level), a = std::abs(south_deg);
  const int factor = a >= 80 ? 6 : a >= 75 ? 4 : a >= 70 ? 3 : a >= 50 ? 2 : 1;
  return (rows - 1) / factor + 1;
}

int dted_level_for(const SourceGeoref& g) {
  const double step = std::abs(g.geotransform[5]);
  const double arc_seconds = g.geographic ? step * 3600.0 : step * g.metres_per_unit / kMetresPerArcSecond;
  return arc_seconds >= 30.0 * (1 - 1e-6) ? 0 : arc_seconds >= 3.0 * (1 - 1e-6) ? 1 : 2;
}

Result<std::vector<std::string>> write_dted_cells(SourceVrt& src, const ConvertOptions& o, int level,
                                                  AtomicOutputs& outputs) {
  auto box = region_in_degrees(src, o);
  if (!box) return box.take_error();
  // Cells the region overlaps with a positive area (1e-7 degree, 1 cm, absorbs rounding).
  constexpr double eps = 1e-7;
  const int w0 = static_cast<int>(std::floor(box->west + eps)), e0 = static_cast<int>(std::ceil(box->east - eps));
  const int s0 = static_cast<int>(std::floor(box->south + eps)), n0 = static_cast<int>(std::ceil(box->north - eps));
  const long long cells = static_cast<long long>(e0 - w0) * (n0 - s0);
  if (cells > kMaxDtedCells)
    return Error{"the region covers " + std::to_string(cells) + " DTED cells (at most " + std::to_string(kMaxDtedCells) +
                 "); give a smaller --bounds"};
  const std::string wkt = wgs84_wkt();
  std::vector<std::string> written;
  GDALDriver* dted = GetGDALDriverManager()->GetDriverByName("DTED");
  for (int lat = s0; lat < n0; ++lat)
    for (int lon = w0; lon < e0; ++lon) {
      const int rows = dted_rows(level), cols = dted_columns(level, lat);
      const double dx = 1.0 / (cols - 1), dy = 1.0 / (rows - 1);
      const TargetGrid grid{wkt, lon - dx / 2, lat - dy / 2, lon + 1 + dx / 2, lat + 1 + dy / 2, cols, rows};
      auto cell = warp_to_grid(*src.vrt, grid, true, "");
      if (!cell) return cell.take_error();
      if (!has_data(**cell)) continue;
      const std::string name = cell_name(o, lon, lat, cells == 1);
      auto tmp = outputs.add(name);
      if (!tmp) return tmp.take_error();
      DatasetPtr out(dted->CreateCopy(tmp->c_str(), cell->get(), FALSE, nullptr, nullptr, nullptr));
      if (!out) return Error{name + ": the DTED writer failed (" + take_gdal_error() + ")"};
      written.push_back(name);
    }
  if (written.empty()) return Error{o.input + ": no data in any DTED cell of the region"};
  return written;
}

}  // namespace fvss::pipeline
