#include "pipeline/ingest/pixel_mapper.h"

#include <gdal_alg.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <limits>

namespace fvss::pipeline {

Result<PixelMapper> PixelMapper::create(const SourceGeoref& source, const OGRSpatialReference& frame,
                                        CrsTransforms& transforms, double reference_lon_deg, double crop_col,
                                        double crop_row) {
  OGRSpatialReference src;
  if (src.importFromWkt(source.crs_wkt.c_str()) != OGRERR_NONE)
    return Error{source.path + ": its coordinate system cannot be read back"};
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  PixelMapper m;
  auto to_source = transforms.between(frame, src);
  if (!to_source) return Error{source.path + ": no transformation from the frame to its coordinate system"};
  m.to_source_ = std::move(to_source.value());
  double inv[6];
  if (!GDALInvGeoTransform(const_cast<double*>(source.geotransform.data()), inv))
    return Error{source.path + ": its geotransform cannot be inverted"};
  std::copy(inv, inv + 6, m.to_pixels_.inverse_gt.begin());
  m.to_pixels_.geographic = source.geographic;
  m.to_pixels_.reference_lon_deg = reference_lon_deg;
  m.to_pixels_.crop_col = crop_col;
  m.to_pixels_.crop_row = crop_row;
  return m;
}

Result<PixelMapper> PixelMapper::clone() const {
  PixelMapper m;
  m.to_source_.reset(to_source_->Clone());
  if (!m.to_source_) return Error{"the frame-to-source transformation could not be copied"};
  m.to_pixels_ = to_pixels_;
  return m;
}

PixelMapper::PixelMapper(PixelMapper&&) noexcept = default;
PixelMapper& PixelMapper::operator=(PixelMapper&&) noexcept = default;
PixelMapper::~PixelMapper() = default;

void PixelMapper::map_points(std::size_t n, const double* x, const double* y, double* col, double* row) const {
  std::vector<double> sx(x, x + n), sy(y, y + n);
  std::vector<int> ok(n, 0);
  to_source_->Transform(static_cast<int>(n), sx.data(), sy.data(), nullptr, ok.data());
  const ToPixels& t = to_pixels_;
  const auto& g = t.inverse_gt;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i] || !std::isfinite(sx[i]) || !std::isfinite(sy[i])) {
      col[i] = row[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    double lon = sx[i];
    if (t.geographic) lon -= 360.0 * std::round((lon - t.reference_lon_deg) / 360.0);
    col[i] = g[0] + g[1] * lon + g[2] * sy[i] - 0.5 - t.crop_col;
    row[i] = g[3] + g[4] * lon + g[5] * sy[i] - 0.5 - t.crop_row;
  }
}

namespace {

double lattice_error_px(const PixelMapper& mapper, double step, double px, double py) {
  const double x0 = std::floor(px / step) * step, y0 = std::floor(py / step) * step;
  const double xs[4] = {x0, x0 + step, x0, x0 + step}, ys[4] = {y0, y0, y0 + step, y0 + step};
  double cc[4], rc[4];
  mapper.map_points(4, xs, ys, cc, rc);
  constexpr double kProbe[3] = {0.25, 0.5, 0.75};
  double worst = 0;
  for (double fy : kProbe)
    for (double fx : kProbe) {
      const double x = x0 + fx * step, y = y0 + fy * step;
      double c, r;
      mapper.map_points(1, &x, &y, &c, &r);
      const double ci = (1 - fy) * ((1 - fx) * cc[0] + fx * cc[1]) + fy * ((1 - fx) * cc[2] + fx * cc[3]);
      const double ri = (1 - fy) * ((1 - fx) * rc[0] + fx * rc[1]) + fy * ((1 - fx) * rc[2] + fx * rc[3]);
      const double e = std::max(std::abs(ci - c), std::abs(ri - r));
      worst = std::isfinite(e) ? std::max(worst, e) : std::numeric_limits<double>::infinity();
    }
  return worst;
}

}  // namespace

double choose_lattice_step(const PixelMapper& mapper, const FrameBox& region) {
  constexpr double kMaxErrorPx = 1.0 / 64.0;
  constexpr int kProbes = 5;
  for (double step = 4096.0; step > 1.0; step *= 0.5) {
    double worst = 0;
    for (int j = 0; j < kProbes; ++j)
      for (int i = 0; i < kProbes; ++i) {
        const double px = region.min_x + (region.max_x - region.min_x) * i / (kProbes - 1);
        const double py = region.min_y + (region.max_y - region.min_y) * j / (kProbes - 1);
        worst = std::max(worst, lattice_error_px(mapper, step, px, py));
      }
    if (worst <= kMaxErrorPx) return step;
  }
  return 1.0;
}

void map_grid(const PixelMapper& mapper, double step, const GridRange& g, PostPixels& out) {
  const int columns = g.i1 - g.i0, rows = g.j1 - g.j0;
  std::vector<long long> cell_x(columns), cell_y(rows);
  std::vector<double> frac_x(columns), frac_y(rows);
  for (int i = 0; i < columns; ++i) {
    const double x = snap_position(g.min_x + (g.i0 + i) * g.spacing) / step;
    cell_x[i] = static_cast<long long>(std::floor(x));
    frac_x[i] = x - std::floor(x);
  }
  for (int j = 0; j < rows; ++j) {
    const double y = snap_position(g.min_y + (g.j0 + j) * g.spacing) / step;
    cell_y[j] = static_cast<long long>(std::floor(y));
    frac_y[j] = y - std::floor(y);
  }
  const long long nx0 = cell_x.front(), ny0 = cell_y.front();
  const int nodes_x = static_cast<int>(cell_x.back() - nx0) + 2;
  const int nodes_y = static_cast<int>(cell_y.back() - ny0) + 2;
  const std::size_t node_count = static_cast<std::size_t>(nodes_x) * nodes_y;
  std::vector<double> xs(node_count), ys(node_count), nc(node_count), nr(node_count);
  for (int b = 0; b < nodes_y; ++b)
    for (int a = 0; a < nodes_x; ++a) {
      xs[static_cast<std::size_t>(b) * nodes_x + a] = static_cast<double>(nx0 + a) * step;
      ys[static_cast<std::size_t>(b) * nodes_x + a] = static_cast<double>(ny0 + b) * step;
    }
  mapper.map_points(node_count, xs.data(), ys.data(), nc.data(), nr.data());

  out.i0 = g.i0;
  out.j0 = g.j0;
  out.columns = columns;
  out.rows = rows;
  const std::size_t posts = static_cast<std::size_t>(columns) * rows;
  out.col.resize(posts);
  out.row.resize(posts);
  for (int j = 0; j < rows; ++j) {
    const std::size_t b = static_cast<std::size_t>(cell_y[j] - ny0);
    const double fy = frac_y[j];
    for (int i = 0; i < columns; ++i) {
      const std::size_t n00 = b * nodes_x + static_cast<std::size_t>(cell_x[i] - nx0);
      const std::size_t n01 = n00 + nodes_x;
      const double fx = frac_x[i];
      const std::size_t k = static_cast<std::size_t>(j) * columns + i;
      out.col[k] = (1 - fy) * ((1 - fx) * nc[n00] + fx * nc[n00 + 1]) + fy * ((1 - fx) * nc[n01] + fx * nc[n01 + 1]);
      out.row[k] = (1 - fy) * ((1 - fx) * nr[n00] + fx * nr[n00 + 1]) + fy * ((1 - fx) * nr[n01] + fx * nr[n01 + 1]);
    }
  }
}

}  // namespace fvss::pipeline
