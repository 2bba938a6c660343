#include "pipeline/ingest/source_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvss::pipeline {
namespace {

// Target footprint of a group of posts, in source pixels (or finest detail cells) per side.
constexpr double kGroupPixels = 256.0;
constexpr double kGroupDetailCells = 128.0;

struct Footprint {
  long long c0, c1, r0, r1;  // the bilinear taps (c1 = c0 + 1 clamped), in crop pixels
  double fx, fy;
};

Footprint footprint(double col, double row, long long w, long long h) {
  const double cc = std::clamp(col, 0.0, static_cast<double>(w - 1));
  const double rc = std::clamp(row, 0.0, static_cast<double>(h - 1));
  Footprint f;
  f.c0 = static_cast<long long>(std::floor(cc));
  f.r0 = static_cast<long long>(std::floor(rc));
  f.c1 = std::min(f.c0 + 1, w - 1);
  f.r1 = std::min(f.r0 + 1, h - 1);
  f.fx = cc - static_cast<double>(f.c0);
  f.fy = rc - static_cast<double>(f.r0);
  return f;
}

template <class Grid>
double bilinear(const Grid& g, const Footprint& f) {
  return (1 - f.fy) * ((1 - f.fx) * g.at(f.c0, f.r0) + f.fx * g.at(f.c1, f.r0)) +
         f.fy * ((1 - f.fx) * g.at(f.c0, f.r1) + f.fx * g.at(f.c1, f.r1));
}

// Whether a void touches the taps that carry weight.
bool touches_void(const RectGrid<unsigned char>& was_void, const Footprint& f) {
  const bool x1 = f.fx > 0, y1 = f.fy > 0;
  return was_void.at(f.c0, f.r0) || (x1 && was_void.at(f.c1, f.r0)) || (y1 && was_void.at(f.c0, f.r1)) ||
         (x1 && y1 && was_void.at(f.c1, f.r1));
}

bool within_crop(double col, double row, long long w, long long h) {
  return col >= -0.5 && row >= -0.5 && col <= static_cast<double>(w) - 0.5 && row <= static_cast<double>(h) - 0.5;
}

double outside_px(double col, double row, long long w, long long h) {
  const double dx = std::max({0.0, -0.5 - col, col - (static_cast<double>(w) - 0.5)});
  const double dy = std::max({0.0, -0.5 - row, row - (static_cast<double>(h) - 0.5)});
  return std::hypot(dx, dy);
}

}  // namespace

SourceSampler::SourceSampler(SourcePlan plan, PixelMapper mapper)
    : plan_(std::move(plan)), pool_(plan_.georef, std::move(mapper), plan_.crop) {
  if (plan_.detail.levels > 0)
    detail_.emplace(plan_.detail, DetailPlacement{plan_.crop.width, plan_.crop.height, plan_.crop.col0, plan_.crop.row0,
                                                  plan_.georef.wraps_longitude ? plan_.georef.width_px : 0});
}

Result<std::unique_ptr<SourceSampler>> SourceSampler::open(SourcePlan plan, const OGRSpatialReference& frame,
                                                           CrsTransforms& transforms) {
  auto mapper = PixelMapper::create(plan.georef, frame, transforms, plan.reference_lon_deg,
                                    static_cast<double>(plan.crop.col0), static_cast<double>(plan.crop.row0));
  if (!mapper) return mapper.take_error();
  std::unique_ptr<SourceSampler> s(new SourceSampler(std::move(plan), std::move(mapper.value())));
  auto lease = s->pool_.acquire();
  if (!lease) return lease.take_error();
  auto fill = VoidFill::scan(s->reader(**lease), s->plan_.crop.width, s->plan_.crop.height, s->plan_.inner,
                             &s->plan_.stats);
  if (!fill) return fill.take_error();
  s->fill_ = std::move(fill.value());
  return s;
}

RawReader SourceSampler::reader(SourceHandle& h) const {
  return [this, &h](const PixelRect& rect, std::vector<float>& out) { return pool_.read(h, rect, out); };
}

int SourceSampler::group_side(const SourceHandle& h, const GridWindow& window) const {
  const int ic = std::max(0, std::min(window.columns / 2, window.columns - 2));
  const int jc = std::max(0, std::min(window.rows / 2, window.rows - 2));
  PostPixels px;
  map_grid(h.mapper, plan_.lattice_step_m, {window.min_x_m, window.min_y_m, window.spacing_m, ic, jc, ic + 2, jc + 2}, px);
  const double per_post = std::max({std::abs(px.col[1] - px.col[0]), std::abs(px.row[1] - px.row[0]),
                                    std::abs(px.col[2] - px.col[0]), std::abs(px.row[2] - px.row[0])});
  const double scale = detail_ ? std::ldexp(1.0, detail_->levels()) : 1.0;
  const double cells = detail_ ? kGroupDetailCells : kGroupPixels;
  if (!std::isfinite(per_post) || per_post <= 0) return 64;
  // Sparse posts are sampled one by one: a group spanning them would compute every detail cell
  // (or read every pixel) in between. With detail, a lone post costs its cone of ancestors,
  // about 8 cells a level, against (cells per post)^2 cells a post in a dense group.
  const double cells_per_post = per_post * scale;
  const bool sparse = detail_ ? cells_per_post * cells_per_post > 8.0 * (detail_->levels() + 1) : cells_per_post > 16.0;
  if (sparse) return 1;
  return static_cast<int>(std::clamp(std::floor(cells / (per_post * scale)), 1.0, 4096.0));
}

Status SourceSampler::sample(const GridWindow& window, const PostsOut& out) const {
  auto lease = pool_.acquire();
  if (!lease) return lease.take_error();
  const int side = group_side(**lease, window);
  PostPixels px;
  for (int j0 = 0; j0 < window.rows; j0 += side)
    for (int i0 = 0; i0 < window.columns; i0 += side) {
      const GridRange range{window.min_x_m, window.min_y_m, window.spacing_m, i0, j0,
                            std::min(i0 + side, window.columns), std::min(j0 + side, window.rows)};
      map_grid((*lease)->mapper, plan_.lattice_step_m, range, px);
      Status st = detail_ ? sample_group_detail(**lease, window.columns, px, out) : sample_group(**lease, window.columns, px, out);
      if (!st) return st;
    }
  return Ok{};
}

void SourceSampler::classify(int stride, const PostPixels& px, std::size_t k, bool void_touched,
                             const PostsOut& out) const {
  const std::size_t at = static_cast<std::size_t>(px.j0 + static_cast<int>(k) / px.columns) * stride + px.i0 +
                         static_cast<int>(k) % px.columns;
  const double beyond = outside_px(px.col[k], px.row[k], plan_.crop.width, plan_.crop.height);
  out.outside_m[at] = static_cast<float>(beyond * plan_.pixel_size_m);
  out.state[at] = beyond > 0 ? PostState::kOutside : void_touched ? PostState::kFilled : PostState::kValid;
}

namespace {

// Index in the window's arrays of post k of a group.
std::size_t window_index(const PostPixels& px, int stride, std::size_t k) {
  return static_cast<std::size_t>(px.j0 + static_cast<int>(k) / px.columns) * stride + px.i0 + static_cast<int>(k) % px.columns;
}

bool unplaced(const PostPixels& px, std::size_t k) { return std::isnan(px.col[k]) || std::isnan(px.row[k]); }

void mark_unplaced(const PostPixels& px, int stride, std::size_t k, const PostsOut& out) {
  const std::size_t at = window_index(px, stride, k);
  out.height_m[at] = NAN;
  if (out.covered) out.covered[at] = 0;
  if (out.state) {
    out.state[at] = PostState::kOutside;
    out.outside_m[at] = INFINITY;
  }
}

}  // namespace

Status SourceSampler::sample_group(SourceHandle& h, int stride, const PostPixels& px, const PostsOut& out) const {
  const long long w = plan_.crop.width, ht = plan_.crop.height;
  const std::size_t n = px.col.size();
  std::vector<Footprint> taps(n);
  PixelRect rect{std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max(), 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    if (unplaced(px, k)) continue;
    const Footprint& f = taps[k] = footprint(px.col[k], px.row[k], w, ht);
    rect = {std::min(rect.c0, f.c0), std::min(rect.r0, f.r0), std::max(rect.c1, f.c1 + 1), std::max(rect.r1, f.r1 + 1)};
  }
  RectGrid<float> heights;
  RectGrid<unsigned char> was_void;
  if (!rect.empty())
    if (Status st = fill_.filled(reader(h), rect, heights, out.state ? &was_void : nullptr); !st) return st;
  for (std::size_t k = 0; k < n; ++k) {
    if (unplaced(px, k)) {
      mark_unplaced(px, stride, k, out);
      continue;
    }
    const std::size_t at = window_index(px, stride, k);
    out.height_m[at] = static_cast<float>(bilinear(heights, taps[k]));
    if (out.covered) out.covered[at] = within_crop(px.col[k], px.row[k], w, ht);
    if (out.state) classify(stride, px, k, touches_void(was_void, taps[k]), out);
  }
  return Ok{};
}

Status SourceSampler::sample_group_detail(SourceHandle& h, int stride, const PostPixels& px, const PostsOut& out) const {
  const long long w = plan_.crop.width, ht = plan_.crop.height;
  const long long fw = detail_->fine_width(), fh = detail_->fine_height();
  const double scale = std::ldexp(1.0, detail_->levels());
  const std::size_t n = px.col.size();
  std::vector<Footprint> taps(n);
  PixelRect fine{std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max(), 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    if (unplaced(px, k)) continue;
    const Footprint& f = taps[k] = footprint((px.col[k] + 0.5) * scale - 0.5, (px.row[k] + 0.5) * scale - 0.5, fw, fh);
    fine = {std::min(fine.c0, f.c0), std::min(fine.r0, f.r0), std::max(fine.c1, f.c1 + 1), std::max(fine.r1, f.r1 + 1)};
  }
  RectGrid<float> coarse;
  RectGrid<unsigned char> was_void;
  RectGrid<double> detailed;
  if (!fine.empty()) {
    if (Status st = fill_.filled(reader(h), detail_->coarse_needed(fine), coarse, out.state ? &was_void : nullptr); !st)
      return st;
    detail_->synthesize(coarse, fine, detailed);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (unplaced(px, k)) {
      mark_unplaced(px, stride, k, out);
      continue;
    }
    const std::size_t at = window_index(px, stride, k);
    out.height_m[at] = static_cast<float>(bilinear(detailed, taps[k]));
    if (out.covered) out.covered[at] = within_crop(px.col[k], px.row[k], w, ht);
    if (out.state) classify(stride, px, k, touches_void(was_void, footprint(px.col[k], px.row[k], w, ht)), out);
  }
  return Ok{};
}

}  // namespace fvss::pipeline
