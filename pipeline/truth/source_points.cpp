#include "pipeline/truth/source_points.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "pipeline/ingest/crs_transforms.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/local_frame.h"
#include "pipeline/ingest/source_files.h"
#include "pipeline/ingest/source_georef.h"
#include "pipeline/ingest/vertical_units.h"

namespace fvss::pipeline::truth {
namespace {

// Spacings within this ratio count as equal, and the order given decides (open_surface.h).
const double kSameSpacing = std::exp2(1.0 / 40.0);
// Rows of a source window read at once: bounds memory whatever the window's size.
constexpr int kStripRows = 128;
// Points per frame-rectangle side transformed into a source's CRS to find its pixel window.
constexpr int kEdgePoints = 16;

using Transform = std::unique_ptr<OGRCoordinateTransformation>;

// One thread's way into a source: GDAL datasets and OGR transformations are not thread-safe.
struct Handle {
  DatasetPtr dataset;
  Transform to_frame, from_frame;
};

struct PixelWindow {
  int c0 = 0, r0 = 0, c1 = 0, r1 = 0;  // half-open
  bool empty() const { return c1 <= c0 || r1 <= r0; }
};

}  // namespace

struct SourcePoints::Source {
  SourceGeoref georef;
  OGRSpatialReference srs;
  OGRSpatialReference frame;
  double spacing_m = 0;
  double inverse[6] = {};  // source coordinates -> pixel
  double lon_centre_deg = 0;

  std::mutex mutex;
  CrsTransforms transforms;  // guarded by mutex
  std::vector<std::unique_ptr<Handle>> idle;

  Result<std::unique_ptr<Handle>> take() {
    std::lock_guard lock(mutex);
    if (!idle.empty()) {
      auto h = std::move(idle.back());
      idle.pop_back();
      return h;
    }
    auto ds = open_raster(georef.path);
    if (!ds) return ds.take_error();
    return make_handle(std::move(*ds));
  }
  // Called with mutex held (take) or before any other thread sees the source (open).
  Result<std::unique_ptr<Handle>> make_handle(DatasetPtr dataset) {
    auto h = std::make_unique<Handle>();
    h->dataset = std::move(dataset);
    auto to = transforms.between(srs, frame);
    auto from = transforms.between(frame, srs);
    if (!to || !from) return Error{georef.path + ": no transformation between its CRS and the database frame"};
    h->to_frame = std::move(*to);
    h->from_frame = std::move(*from);
    return h;
  }
  void give_back(std::unique_ptr<Handle> h) {
    std::lock_guard lock(mutex);
    idle.push_back(std::move(h));
  }

  bool is_void(double raw) const {
    if (georef.nodata && (raw == *georef.nodata || (std::isnan(raw) && std::isnan(*georef.nodata)))) return true;
    return !plausible_height(georef.to_metres(raw));
  }

  // The pixel window whose centres may fall in `rect` (one pixel of margin), clipped.
  PixelWindow window_of(Handle& h, const FrameRect& rect) const {
    std::vector<double> xs, ys;
    for (int side = 0; side < 4; ++side)
      for (int i = 0; i <= kEdgePoints; ++i) {
        const double t = static_cast<double>(i) / kEdgePoints;
        const double w = rect.max_x_m - rect.min_x_m, d = rect.max_y_m - rect.min_y_m;
        const double x[4] = {rect.min_x_m + t * w, rect.max_x_m, rect.max_x_m - t * w, rect.min_x_m};
        const double y[4] = {rect.min_y_m, rect.min_y_m + t * d, rect.max_y_m, rect.max_y_m - t * d};
        xs.push_back(x[side]);
        ys.push_back(y[side]);
      }
    std::vector<int> ok(xs.size(), 0);
    h.from_frame->Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
    double c_lo = INFINITY, c_hi = -INFINITY, r_lo = INFINITY, r_hi = -INFINITY;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      if (!ok[k] || !std::isfinite(xs[k]) || !std::isfinite(ys[k])) continue;
      double x = xs[k];
      if (georef.geographic) x -= 360.0 * std::round((x - lon_centre_deg) / 360.0);
      const double c = inverse[0] + x * inverse[1] + ys[k] * inverse[2];
      const double r = inverse[3] + x * inverse[4] + ys[k] * inverse[5];
      c_lo = std::min(c_lo, c), c_hi = std::max(c_hi, c), r_lo = std::min(r_lo, r), r_hi = std::max(r_hi, r);
    }
    if (!std::isfinite(c_lo)) return {};
    const auto clip = [](double v, int n) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n))); };
    return {clip(std::floor(c_lo) - 1, georef.width_px), clip(std::floor(r_lo) - 1, georef.height_px),
            clip(std::ceil(c_hi) + 1, georef.width_px), clip(std::ceil(r_hi) + 1, georef.height_px)};
  }

  Status read_rows(Handle& h, const PixelWindow& w, std::vector<double>& raw) const {
    const int cols = w.c1 - w.c0, rows = w.r1 - w.r0;
    raw.resize(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
    GDALRasterBand* band = h.dataset->GetRasterBand(1);
    if (band->RasterIO(GF_Read, w.c0, w.r0, cols, rows, raw.data(), cols, rows, GDT_Float64, 0, 0) != CE_None)
      return Error{georef.path + ": reading pixels failed (" + take_gdal_error() + ")"};
    return Ok{};
  }

  // Per point of points[first..], 1 where this source has a real sample at the nearest pixel.
  Result<std::vector<char>> covered_at(const std::vector<SourcePoint>& points, std::size_t first) {
    auto taken = take();
    if (!taken) return taken.take_error();
    std::unique_ptr<Handle> h = std::move(*taken);
    const std::size_t n = points.size() - first;
    std::vector<double> xs(n), ys(n);
    std::vector<int> ok(n, 0);
    for (std::size_t k = 0; k < n; ++k) xs[k] = points[first + k].x_m, ys[k] = points[first + k].y_m;
    h->from_frame->Transform(static_cast<int>(n), xs.data(), ys.data(), nullptr, ok.data());
    std::vector<long long> cs(n, -1), rs(n, -1);
    PixelWindow w{georef.width_px, georef.height_px, 0, 0};
    for (std::size_t k = 0; k < n; ++k) {
      if (!ok[k]) continue;
      double x = xs[k];
      if (georef.geographic) x -= 360.0 * std::round((x - lon_centre_deg) / 360.0);
      const double c = std::floor(inverse[0] + x * inverse[1] + ys[k] * inverse[2]);
      const double r = std::floor(inverse[3] + x * inverse[4] + ys[k] * inverse[5]);
      if (!(c >= 0 && r >= 0 && c < georef.width_px && r < georef.height_px)) continue;
      cs[k] = static_cast<long long>(c), rs[k] = static_cast<long long>(r);
      w = {std::min(w.c0, static_cast<int>(c)), std::min(w.r0, static_cast<int>(r)), std::max(w.c1, static_cast<int>(c) + 1),
           std::max(w.r1, static_cast<int>(r) + 1)};
    }
    std::vector<char> covered(n, 0);
    std::vector<double> raw;
    // One window around every point this source holds; the caller's strips keep it small.
    if (!w.empty()) {
      if (Status st = read_rows(*h, w, raw); !st) {
        give_back(std::move(h));
        return st.take_error();
      }
      const std::size_t cols = static_cast<std::size_t>(w.c1 - w.c0);
      for (std::size_t k = 0; k < n; ++k)
        if (cs[k] >= 0) covered[k] = !is_void(raw[static_cast<std::size_t>(rs[k] - w.r0) * cols + static_cast<std::size_t>(cs[k] - w.c0)]);
    }
    give_back(std::move(h));
    return covered;
  }

  // The frame positions of the strip's pixel centres, row by row, exactly: false where PROJ
  // cannot place one (ok[k] = 0).
  void place_exactly(Handle& h, const PixelWindow& strip, std::vector<double>& xs, std::vector<double>& ys,
                     std::vector<int>& ok) const {
    const int cols = strip.c1 - strip.c0;
    const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(strip.r1 - strip.r0);
    xs.resize(n);
    ys.resize(n);
    ok.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k)
      centre(strip.c0 + static_cast<double>(k % cols), strip.r0 + static_cast<double>(k / cols), &xs[k], &ys[k]);
    h.to_frame->Transform(static_cast<int>(n), xs.data(), ys.data(), nullptr, ok.data());
  }

  // The same through exactly placed nodes every `step` pixels (and on the last row and column),
  // bilinear between them; false when a node cannot be placed or a cell's centre is further
  // than kMaxPlacementErrorM from PROJ's (then nothing is written).
  bool place_interpolated(Handle& h, const PixelWindow& strip, int step, std::vector<double>& xs,
                          std::vector<double>& ys, std::vector<int>& ok) const {
    const auto nodes_of = [step](int first, int end) {
      std::vector<int> at;
      for (int v = first; v < end - 1; v += step) at.push_back(v);
      at.push_back(end - 1);
      return at;
    };
    const std::vector<int> nc = nodes_of(strip.c0, strip.c1), nr = nodes_of(strip.r0, strip.r1);
    if (nc.size() < 2 || nr.size() < 2) return false;  // a single row or column: exactly
    // Nodes, then the centres of the cells (pixel coordinates may be half-integers there).
    std::vector<double> px, py;
    for (int r : nr)
      for (int c : nc) px.push_back(c), py.push_back(r);
    const std::size_t nodes = px.size();
    for (std::size_t j = 0; j + 1 < nr.size(); ++j)
      for (std::size_t i = 0; i + 1 < nc.size(); ++i)
        px.push_back(0.5 * (nc[i] + nc[i + 1])), py.push_back(0.5 * (nr[j] + nr[j + 1]));
    std::vector<double> fx(px.size()), fy(px.size());
    std::vector<int> placed(px.size(), 0);
    for (std::size_t k = 0; k < px.size(); ++k) centre(px[k], py[k], &fx[k], &fy[k]);
    h.to_frame->Transform(static_cast<int>(px.size()), fx.data(), fy.data(), nullptr, placed.data());
    for (std::size_t k = 0; k < px.size(); ++k)
      if (!placed[k] || !std::isfinite(fx[k]) || !std::isfinite(fy[k])) return false;
    const std::size_t w = nc.size();
    // Bilinear in cell (i, j) at fractions (u, v) of its width and height.
    const auto lerp = [&](const std::vector<double>& f, std::size_t i, std::size_t j, double u, double v) {
      const double a = f[j * w + i], b = f[j * w + i + 1], c = f[(j + 1) * w + i], d = f[(j + 1) * w + i + 1];
      return (1 - v) * ((1 - u) * a + u * b) + v * ((1 - u) * c + u * d);
    };
    const auto fraction = [](const std::vector<int>& at, std::size_t i, double p) {
      return at[i + 1] > at[i] ? (p - at[i]) / (at[i + 1] - at[i]) : 0.0;
    };
    for (std::size_t k = nodes, cell = 0; k < px.size(); ++k, ++cell) {
      const std::size_t i = cell % (w - 1), j = cell / (w - 1);
      const double u = fraction(nc, i, px[k]), v = fraction(nr, j, py[k]);
      if (std::hypot(lerp(fx, i, j, u, v) - fx[k], lerp(fy, i, j, u, v) - fy[k]) > kMaxPlacementErrorM) return false;
    }
    const int cols = strip.c1 - strip.c0;
    const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(strip.r1 - strip.r0);
    xs.resize(n);
    ys.resize(n);
    ok.assign(n, 1);
    for (int r = strip.r0, j = 0; r < strip.r1; ++r) {
      while (static_cast<std::size_t>(j) + 2 < nr.size() && r >= nr[static_cast<std::size_t>(j) + 1]) ++j;
      const double v = fraction(nr, static_cast<std::size_t>(j), r);
      for (int c = strip.c0, i = 0; c < strip.c1; ++c) {
        while (static_cast<std::size_t>(i) + 2 < nc.size() && c >= nc[static_cast<std::size_t>(i) + 1]) ++i;
        const double u = fraction(nc, static_cast<std::size_t>(i), c);
        const std::size_t k = static_cast<std::size_t>(r - strip.r0) * static_cast<std::size_t>(cols) +
                              static_cast<std::size_t>(c - strip.c0);
        xs[k] = lerp(fx, static_cast<std::size_t>(i), static_cast<std::size_t>(j), u, v);
        ys[k] = lerp(fy, static_cast<std::size_t>(i), static_cast<std::size_t>(j), u, v);
      }
    }
    return true;
  }

  // Pixel centre (column, row) in the source's CRS.
  void centre(double c, double r, double* x, double* y) const {
    const auto& gt = georef.geotransform;
    *x = gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2];
    *y = gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5];
  }
};

SourcePoints::SourcePoints() = default;
SourcePoints::~SourcePoints() = default;
std::size_t SourcePoints::source_count() const { return sources_.size(); }

namespace {

// Square root of a pixel's area in the frame, at the raster's centre.
double frame_pixel_size_m(const SourceGeoref& g, OGRCoordinateTransformation& to_frame) {
  const auto& gt = g.geotransform;
  const double c = 0.5 * g.width_px, r = 0.5 * g.height_px;
  double xs[3] = {gt[0] + c * gt[1] + r * gt[2], gt[0] + (c + 1) * gt[1] + r * gt[2], gt[0] + c * gt[1] + (r + 1) * gt[2]};
  double ys[3] = {gt[3] + c * gt[4] + r * gt[5], gt[3] + (c + 1) * gt[4] + r * gt[5], gt[3] + c * gt[4] + (r + 1) * gt[5]};
  if (!to_frame.Transform(3, xs, ys)) return 0;
  const double area = std::abs((xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]));
  return std::sqrt(area);
}

}  // namespace

Result<std::unique_ptr<SourcePoints>> SourcePoints::open(const SourcePointsOptions& options, const formats::Frame& frame) {
  auto files = expand_inputs(options.inputs);
  if (!files) return files.take_error();
  auto frame_srs = srs_from_user(frame.proj_definition, "the database frame");
  if (!frame_srs) return frame_srs.take_error();
  std::unique_ptr<SourcePoints> out(new SourcePoints());
  for (const std::string& path : *files) {
    auto ds = open_raster(path);
    if (!ds) return ds.take_error();
    auto georef = describe_source(**ds, path, options.source_crs);
    if (!georef) return georef.take_error();
    auto s = std::make_unique<Source>();
    s->georef = std::move(*georef);
    if (s->srs.importFromWkt(s->georef.crs_wkt.c_str()) != OGRERR_NONE) return Error{path + ": unreadable coordinate system"};
    s->srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    s->frame = *frame_srs;
    if (!GDALInvGeoTransform(s->georef.geotransform.data(), s->inverse))
      return Error{path + ": the file's geotransform cannot be inverted"};
    const auto& gt = s->georef.geotransform;
    s->lon_centre_deg = gt[0] + 0.5 * s->georef.width_px * gt[1] + 0.5 * s->georef.height_px * gt[2];
    // The dataset read to describe the source becomes its first handle.
    auto h = s->make_handle(std::move(*ds));
    if (!h) return h.take_error();
    s->spacing_m = frame_pixel_size_m(s->georef, *(*h)->to_frame);
    if (!(s->spacing_m > 0)) return Error{path + ": its pixels have no size in the database frame"};
    s->give_back(std::move(*h));
    out->sources_.push_back(std::move(s));
  }
  if (out->sources_.empty()) return Error{"no source files to measure against"};
  // Mosaic priority: finest first; spacings within kSameSpacing keep the order given.
  std::stable_sort(out->sources_.begin(), out->sources_.end(), [](const auto& a, const auto& b) {
    return a->spacing_m * kSameSpacing < b->spacing_m;
  });
  return out;
}

Result<PointsInRect> SourcePoints::in_rect(const FrameRect& rect, Placement placement) const {
  PointsInRect out;
  for (std::size_t s = 0; s < sources_.size(); ++s) {
    Source& src = *sources_[s];
    auto taken = src.take();
    if (!taken) return taken.take_error();
    std::unique_ptr<Handle> h = std::move(*taken);
    const PixelWindow window = src.window_of(*h, rect);
    std::vector<double> raw, xs, ys;
    std::vector<int> ok;
    for (int r0 = window.r0; !window.empty() && r0 < window.r1; r0 += kStripRows) {
      const PixelWindow strip{window.c0, r0, window.c1, std::min(window.r1, r0 + kStripRows)};
      if (Status st = src.read_rows(*h, strip, raw); !st) {
        src.give_back(std::move(h));
        return st.take_error();
      }
      bool placed = false;
      for (int step : kPlacementSteps)
        if (!placed && placement == Placement::kInterpolated) placed = src.place_interpolated(*h, strip, step, xs, ys, ok);
      if (!placed) src.place_exactly(*h, strip, xs, ys, ok);
      const std::size_t first = out.points.size(), first_void = out.void_points.size();
      for (std::size_t k = 0; k < raw.size(); ++k) {
        if (!ok[k] || !rect.contains(xs[k], ys[k])) continue;
        if (src.is_void(raw[k])) out.void_points.push_back({xs[k], ys[k], 0});
        else out.points.push_back({xs[k], ys[k], src.georef.to_metres(raw[k])});
      }
      // Samples (and voids) where a winning source has real data are that source's, not this one's.
      for (auto [list, from] : {std::pair{&out.points, first}, std::pair{&out.void_points, first_void}})
        for (std::size_t w = 0; w < s && from < list->size(); ++w) {
          auto mask = sources_[w]->covered_at(*list, from);
          if (!mask) {
            src.give_back(std::move(h));
            return mask.take_error();
          }
          std::size_t kept = from;
          for (std::size_t k = from; k < list->size(); ++k)
            if (!(*mask)[k - from]) (*list)[kept++] = (*list)[k];
          list->resize(kept);
        }
    }
    src.give_back(std::move(h));
  }
  return out;
}

}  // namespace fvss::pipeline::truth
