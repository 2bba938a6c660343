#include "pipeline/ingest/region_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "pipeline/ingest/local_frame.h"

namespace fvss::pipeline {
namespace {

constexpr int kDensify = 21;
constexpr int kProbeGrid = 33;

Result<OGRSpatialReference> srs_of(const SourceGeoref& g) {
  OGRSpatialReference s;
  if (s.importFromWkt(g.crs_wkt.c_str()) != OGRERR_NONE) return Error{g.path + ": unreadable coordinate system"};
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

// The box's centre, then kDensify points along each side, anticlockwise from the south-west.
void centre_and_edges(const FrameBox& b, std::vector<double>& xs, std::vector<double>& ys) {
  xs = {0.5 * (b.min_x + b.max_x)};
  ys = {0.5 * (b.min_y + b.max_y)};
  const double w = b.max_x - b.min_x, h = b.max_y - b.min_y;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < kDensify; ++i) {
      const double t = static_cast<double>(i) / kDensify;
      const double x[4] = {b.min_x + t * w, b.max_x, b.max_x - t * w, b.min_x};
      const double y[4] = {b.min_y, b.min_y + t * h, b.max_y, b.max_y - t * h};
      xs.push_back(x[side]);
      ys.push_back(y[side]);
    }
}

// The box around a box's image: its edges densified (a straight edge of one CRS is a curve in
// another). A longitude target keeps the image's longitudes within 180 degrees of its centre's,
// so a box across the antimeridian stays one box, and takes in a pole that lies inside the box.
// (OGR's TransformBounds does the same but searches PROJ's database for two more
// transformations on every call, a tenth of a second before any tile can start.)
Result<FrameBox> transform_box(CrsTransforms& transforms, const OGRSpatialReference& from, const OGRSpatialReference& to,
                               const FrameBox& b, const std::string& what) {
  const Error unplaceable{what + " cannot be placed in the target coordinate system"};
  auto ct = transforms.between(from, to);
  if (!ct) return unplaceable;
  std::vector<double> xs, ys;
  centre_and_edges(b, xs, ys);
  std::vector<int> ok(xs.size(), 0);
  (*ct)->Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
  // Points PROJ cannot place (beyond a projection's domain) are left out, as TransformBounds
  // does; the reference longitude is the centre's, or the first placed point's.
  const auto placed = [&](std::size_t k) { return ok[k] && std::isfinite(xs[k]) && std::isfinite(ys[k]); };
  std::size_t reference = 0;
  while (reference < xs.size() && !placed(reference)) ++reference;
  if (reference == xs.size()) return unplaceable;
  const double ref_x = xs[reference];
  const bool longitudes = to.IsGeographic();
  FrameBox out{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (std::size_t k = 1; k < xs.size(); ++k) {
    if (!placed(k)) continue;
    const double x = longitudes ? xs[k] - 360.0 * std::round((xs[k] - ref_x) / 360.0) : xs[k];
    out = {std::min(out.min_x, x), std::min(out.min_y, ys[k]), std::max(out.max_x, x), std::max(out.max_y, ys[k])};
  }
  if (!(out.min_x <= out.max_x)) return unplaceable;  // no edge point placed
  if (longitudes) {
    std::unique_ptr<OGRCoordinateTransformation> back((*ct)->GetInverse());
    for (double pole_lat : {90.0, -90.0}) {
      double x = ref_x, y = pole_lat;
      if (back && back->Transform(1, &x, &y) && x > b.min_x && x < b.max_x && y > b.min_y && y < b.max_y)
        out = {ref_x - 180.0, std::min(out.min_y, pole_lat), ref_x + 180.0, std::max(out.max_y, pole_lat)};
    }
  }
  return out;
}

// The source's raster rectangle in its own CRS.
FrameBox raster_box(const SourceGeoref& g) {
  const auto& gt = g.geotransform;
  FrameBox b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
             std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (int corner = 0; corner < 4; ++corner) {
    const double c = (corner & 1) ? g.width_px : 0, r = (corner & 2) ? g.height_px : 0;
    const double x = gt[0] + c * gt[1] + r * gt[2], y = gt[3] + c * gt[4] + r * gt[5];
    b = {std::min(b.min_x, x), std::min(b.min_y, y), std::max(b.max_x, x), std::max(b.max_y, y)};
  }
  return b;
}

FrameBox unite(const FrameBox& a, const FrameBox& b) {
  if (a.empty()) return b;
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x), std::max(a.max_y, b.max_y)};
}

Result<FrameBox> sources_geographic_extent(const std::vector<SourceGeoref>& sources, CrsTransforms& transforms) {
  const OGRSpatialReference geo = wgs84_srs();
  FrameBox all;
  for (const SourceGeoref& g : sources) {
    if (g.wraps_longitude)
      return Error{g.path + " covers the whole globe: give the region with --bounds W,S,E,N"};
    auto srs = srs_of(g);
    if (!srs) return srs.take_error();
    auto box = transform_box(transforms, *srs, geo, raster_box(g), g.path);
    if (!box) return box.take_error();
    all = unite(all, *box);
  }
  if (all.max_x - all.min_x > kMaxRegionSpanDeg || all.max_y - all.min_y > kMaxRegionSpanDeg)
    return Error{"the sources span more than " + std::to_string(static_cast<int>(kMaxRegionSpanDeg)) +
                 " degrees: too large for one local frame; give the region with --bounds W,S,E,N"};
  return all;
}

// The user's frame, else the source's own projection when posts can fall on its samples,
// else the local transverse Mercator at (lat, lon).
Status choose_frame(const SurfaceOptions& options, const std::vector<SourceGeoref>& sources, CrsTransforms& transforms,
                    double lat, double lon, Region& r) {
  if (auto aligned = aligned_frame(sources, options, transforms, &r.posts_between_samples)) {
    r.frame = aligned->frame;
    r.sample_lattice_m = aligned->spacing_m;
    return Ok{};
  }
  auto f = options.frame.empty() ? Result<formats::Frame>(local_tmerc_frame(lat, lon)) : frame_from_user(options.frame);
  if (!f) return f.take_error();
  r.frame = *f;
  return Ok{};
}

Status finish_region(Region& r, CrsTransforms& transforms) {
  if (r.box.empty() || !std::isfinite(r.box.min_x) || !std::isfinite(r.box.max_y))
    return Error{"the region is empty in the frame"};
  const OGRSpatialReference geo = wgs84_srs();
  auto ct = transforms.between(r.frame_srs, geo);
  double x = 0.5 * (r.box.min_x + r.box.max_x), y = 0.5 * (r.box.min_y + r.box.max_y);
  if (!ct || !(*ct)->Transform(1, &x, &y)) return Error{"the region's centre has no geographic position"};
  r.centre_lon_deg = x;
  r.centre_lat_deg = y;
  return Ok{};
}

Result<Region> region_from_bounds(const SurfaceOptions& options, const RegionBounds& b,
                                  const std::vector<SourceGeoref>& sources, CrsTransforms& transforms) {
  Region r;
  const FrameBox given{b.min_x, b.min_y, b.max_x, b.max_y};
  if (b.crs == "frame") {
    if (options.frame.empty()) return Error{"--bounds-crs frame needs the frame given with --frame"};
    auto f = frame_from_user(options.frame);
    if (!f) return f.take_error();
    r.frame = *f;
    r.box = given;
    r.posts_between_samples = "the frame was given with --frame";
  } else {
    auto bsrs = srs_from_user(b.crs, "--bounds-crs");
    if (!bsrs) return bsrs.take_error();
    FrameBox geo_box = given;
    if (!bsrs->IsGeographic()) {
      auto t = transform_box(transforms, *bsrs, wgs84_srs(), given, "--bounds");
      if (!t) return t.take_error();
      geo_box = *t;
    }
    if (Status st = choose_frame(options, sources, transforms, 0.5 * (geo_box.min_y + geo_box.max_y),
                                 0.5 * (geo_box.min_x + geo_box.max_x), r);
        !st)
      return st.take_error();
    auto fs = frame_srs(r.frame);
    if (!fs) return fs.take_error();
    auto box = transform_box(transforms, *bsrs, *fs, given, "--bounds");
    if (!box) return box.take_error();
    r.box = *box;
  }
  auto fs = frame_srs(r.frame);
  if (!fs) return fs.take_error();
  r.frame_srs = *fs;
  if (Status st = finish_region(r, transforms); !st) return st.take_error();
  return r;
}

}  // namespace

Result<Region> choose_region(const SurfaceOptions& options, const std::vector<SourceGeoref>& sources,
                             CrsTransforms& transforms) {
  if (options.bounds) return region_from_bounds(options, *options.bounds, sources, transforms);
  auto extent = sources_geographic_extent(sources, transforms);
  if (!extent) return extent.take_error();
  Region r;
  if (Status st = choose_frame(options, sources, transforms, 0.5 * (extent->min_y + extent->max_y),
                               0.5 * (extent->min_x + extent->max_x), r);
      !st)
    return st.take_error();
  auto fs = frame_srs(r.frame);
  if (!fs) return fs.take_error();
  r.frame_srs = *fs;
  for (const SourceGeoref& g : sources) {
    auto srs = srs_of(g);
    if (!srs) return srs.take_error();
    auto box = transform_box(transforms, *srs, r.frame_srs, raster_box(g), g.path);
    if (!box) return box.take_error();
    r.box = unite(r.box, *box);
  }
  if (Status st = finish_region(r, transforms); !st) return st.take_error();
  return r;
}

namespace {

struct Span {
  long long lo, hi;  // half-open
};

Span clip(Span s, long long n) { return {std::clamp(s.lo, 0LL, n), std::clamp(s.hi, 0LL, n)}; }

// The columns of a span; wrapping sources keep any placement but never more than the width.
Span clip_columns(Span s, const SourceGeoref& g) {
  if (!g.wraps_longitude) return clip(s, g.width_px);
  if (s.hi - s.lo <= g.width_px) return s;
  const long long mid = (s.lo + s.hi) / 2;
  return {mid - g.width_px / 2, mid - g.width_px / 2 + g.width_px};
}

double pixel_size_m(const PixelMapper& m, double x, double y) {
  constexpr double d = 100.0;
  const double xs[3] = {x, x + d, x}, ys[3] = {y, y, y + d};
  double c[3], r[3];
  m.map_points(3, xs, ys, c, r);
  const double det = ((c[1] - c[0]) * (r[2] - r[0]) - (c[2] - c[0]) * (r[1] - r[0])) / (d * d);
  return std::abs(det) > 0 ? 1.0 / std::sqrt(std::abs(det)) : 0.0;
}

}  // namespace

Result<std::optional<SourcePlan>> plan_source(const SourceGeoref& g, const Region& region, int order,
                                              const DetailOptions& detail, CrsTransforms& transforms) {
  double ref_lon = 0;
  if (g.geographic) {
    const auto& gt = g.geotransform;
    ref_lon = g.wraps_longitude ? region.centre_lon_deg
                                : gt[0] + 0.5 * g.width_px * gt[1] + 0.5 * g.height_px * gt[2];
  }
  auto probe = PixelMapper::create(g, region.frame_srs, transforms, ref_lon, 0, 0);
  if (!probe) return probe.take_error();
  std::vector<double> xs, ys;
  for (int j = 0; j < kProbeGrid; ++j)
    for (int i = 0; i < kProbeGrid; ++i) {
      xs.push_back(region.box.min_x + (region.box.max_x - region.box.min_x) * i / (kProbeGrid - 1));
      ys.push_back(region.box.min_y + (region.box.max_y - region.box.min_y) * j / (kProbeGrid - 1));
    }
  std::vector<double> cs(xs.size()), rs(xs.size());
  probe->map_points(xs.size(), xs.data(), ys.data(), cs.data(), rs.data());
  double c_lo = INFINITY, c_hi = -INFINITY, r_lo = INFINITY, r_hi = -INFINITY;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    if (!std::isfinite(cs[k]) || !std::isfinite(rs[k])) continue;
    c_lo = std::min(c_lo, cs[k]), c_hi = std::max(c_hi, cs[k]);
    r_lo = std::min(r_lo, rs[k]), r_hi = std::max(r_hi, rs[k]);
  }
  if (!std::isfinite(c_lo)) return std::optional<SourcePlan>{};
  const auto fl = [](double v) { return static_cast<long long>(std::floor(std::clamp(v, -1e15, 1e15))); };
  const Span cols = clip_columns({fl(c_lo), fl(c_hi) + 2}, g), rows = clip({fl(r_lo), fl(r_hi) + 2}, g.height_px);
  if (cols.hi <= cols.lo || rows.hi <= rows.lo) return std::optional<SourcePlan>{};
  const Span crop_cols = clip_columns({cols.lo - kCropMarginPx, cols.hi + kCropMarginPx}, g);
  const Span crop_rows = clip({rows.lo - kCropMarginPx, rows.hi + kCropMarginPx}, g.height_px);

  SourcePlan plan;
  plan.georef = g;
  plan.order = order;
  plan.reference_lon_deg = ref_lon;
  plan.crop = {crop_cols.lo, crop_rows.lo, crop_cols.hi - crop_cols.lo, crop_rows.hi - crop_rows.lo};
  plan.inner = clamp_rect({cols.lo - crop_cols.lo, rows.lo - crop_rows.lo, cols.hi - crop_cols.lo, rows.hi - crop_rows.lo},
                          plan.crop.width, plan.crop.height);
  auto mapper = PixelMapper::create(g, region.frame_srs, transforms, ref_lon, static_cast<double>(plan.crop.col0),
                                    static_cast<double>(plan.crop.row0));
  if (!mapper) return mapper.take_error();
  plan.lattice_step_m = choose_lattice_step(*mapper, region.box);
  plan.pixel_size_m = pixel_size_m(*mapper, 0.5 * (region.box.min_x + region.box.max_x),
                                   0.5 * (region.box.min_y + region.box.max_y));
  if (!(plan.pixel_size_m > 0)) return Error{g.path + ": its pixels have no size in the frame"};
  if (detail.enabled && plan.pixel_size_m > detail.spacing_m * (1 + 1e-9)) {
    plan.detail.levels = std::min(20, static_cast<int>(std::ceil(std::log2(plan.pixel_size_m / detail.spacing_m) - 1e-9)));
    plan.detail.seed = detail.seed;
    plan.detail.roughness = detail.roughness;
  }
  return std::optional<SourcePlan>(std::move(plan));
}

Result<FrameBox> footprint_in_frame(const SourcePlan& plan, const PixelRect& rect, const OGRSpatialReference& frame,
                                    CrsTransforms& transforms) {
  auto srs = srs_of(plan.georef);
  if (!srs) return srs.take_error();
  auto ct = transforms.between(srs.value(), frame);
  if (!ct) return Error{plan.georef.path + ": no transformation to the frame"};
  const auto& gt = plan.georef.geotransform;
  std::vector<double> xs, ys;
  constexpr int n = 32;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const double u = side < 2 ? rect.c0 + t * rect.width() : (side == 2 ? rect.c0 : rect.c1);
      const double v = side < 2 ? (side == 0 ? rect.r0 : rect.r1) : rect.r0 + t * rect.height();
      const double col = u + plan.crop.col0, row = v + plan.crop.row0;
      xs.push_back(gt[0] + col * gt[1] + row * gt[2]);
      ys.push_back(gt[3] + col * gt[4] + row * gt[5]);
    }
  std::vector<int> ok(xs.size());
  (*ct)->Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
  FrameBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (std::size_t k = 0; k < xs.size(); ++k)
    if (ok[k]) box = {std::min(box.min_x, xs[k]), std::min(box.min_y, ys[k]), std::max(box.max_x, xs[k]), std::max(box.max_y, ys[k])};
  if (box.empty()) return Error{plan.georef.path + ": its footprint cannot be placed in the frame"};
  return box;
}

}  // namespace fvss::pipeline
