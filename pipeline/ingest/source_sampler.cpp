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

double outside_px(double col, double row, long long w, long long h) {
  const double dx = std::max({0.0, -0.5 - col, col - (static_cast<double>(w) - 0.5)});
  const double dy = std::max({0.0, -0.5 - row, row - (static_cast<double>(h) - 0.5)});
  return std::hypot(dx, dy);
}

}  // namespace

SourceSampler::SourceSampler(SourcePlan plan, const OGRSpatialReference& frame)
    : plan_(std::move(plan)), pool_(plan_.georef, frame, plan_.reference_lon_deg, plan_.crop) {
  if (plan_.detail.levels > 0)
    detail_.emplace(plan_.detail, DetailPlacement{plan_.crop.width, plan_.crop.height, plan_.crop.col0, plan_.crop.row0,
                                                  plan_.georef.wraps_longitude ? plan_.georef.width_px : 0});
}

Result<std::unique_ptr<SourceSampler>> SourceSampler::open(SourcePlan plan, const OGRSpatialReference& frame) {
  std::unique_ptr<SourceSampler> s(new SourceSampler(std::move(plan), frame));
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

int SourceSampler::group_side(const GridWindow& window, const PostPixels& px) const {
  const int ic = std::min(window.columns / 2, window.columns - 2), jc = std::min(window.rows / 2, window.rows - 2);
  double per_post = 1.0;
  if (ic >= 0 && jc >= 0) {
    const std::size_t k = static_cast<std::size_t>(jc) * window.columns + ic;
    per_post = std::max({std::abs(px.col[k + 1] - px.col[k]), std::abs(px.row[k + 1] - px.row[k]),
                         std::abs(px.col[k + window.columns] - px.col[k]), std::abs(px.row[k + window.columns] - px.row[k])});
  }
  const double cells = detail_ ? kGroupDetailCells / std::ldexp(1.0, detail_->levels()) : kGroupPixels;
  if (!std::isfinite(per_post) || per_post <= 0) return 64;
  return static_cast<int>(std::clamp(std::floor(cells / per_post), 1.0, 4096.0));
}

Status SourceSampler::sample(const GridWindow& window, SourcePosts& out) const {
  auto lease = pool_.acquire();
  if (!lease) return lease.take_error();
  PostPixels px;
  map_grid((*lease)->mapper, plan_.lattice_step_m, window.min_x_m, window.min_y_m, window.spacing_m, window.columns,
           window.rows, px);
  const std::size_t posts = px.col.size();
  out.height_m.assign(posts, 0.0f);
  out.state.assign(posts, PostState::kOutside);
  out.outside_m.assign(posts, std::numeric_limits<float>::infinity());
  const int side = group_side(window, px);
  for (int j0 = 0; j0 < window.rows; j0 += side)
    for (int i0 = 0; i0 < window.columns; i0 += side) {
      const Group g{i0, j0, std::min(i0 + side, window.columns), std::min(j0 + side, window.rows)};
      Status st = detail_ ? sample_group_detail(**lease, window, px, g, out) : sample_group(**lease, window, px, g, out);
      if (!st) return st;
    }
  return Ok{};
}

Status SourceSampler::sample_group(SourceHandle& h, const GridWindow& window, const PostPixels& px, const Group& g,
                                   SourcePosts& out) const {
  const long long w = plan_.crop.width, ht = plan_.crop.height;
  PixelRect rect{std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max(), 0, 0};
  bool any = false;
  for (int j = g.j0; j < g.j1; ++j)
    for (int i = g.i0; i < g.i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * window.columns + i;
      if (std::isnan(px.col[k]) || std::isnan(px.row[k])) continue;
      const Footprint f = footprint(px.col[k], px.row[k], w, ht);
      rect = {std::min(rect.c0, f.c0), std::min(rect.r0, f.r0), std::max(rect.c1, f.c1 + 1), std::max(rect.r1, f.r1 + 1)};
      any = true;
    }
  if (!any) return Ok{};
  RectGrid<float> heights;
  RectGrid<unsigned char> was_void;
  if (Status st = fill_.filled(reader(h), rect, heights, &was_void); !st) return st;
  for (int j = g.j0; j < g.j1; ++j)
    for (int i = g.i0; i < g.i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * window.columns + i;
      if (std::isnan(px.col[k]) || std::isnan(px.row[k])) continue;
      const Footprint f = footprint(px.col[k], px.row[k], w, ht);
      out.height_m[k] = static_cast<float>(bilinear(heights, f));
      const double beyond = outside_px(px.col[k], px.row[k], w, ht);
      out.outside_m[k] = static_cast<float>(beyond * plan_.pixel_size_m);
      out.state[k] = beyond > 0 ? PostState::kOutside : touches_void(was_void, f) ? PostState::kFilled : PostState::kValid;
    }
  return Ok{};
}

Status SourceSampler::sample_group_detail(SourceHandle& h, const GridWindow& window, const PostPixels& px,
                                          const Group& g, SourcePosts& out) const {
  const long long w = plan_.crop.width, ht = plan_.crop.height;
  const long long fw = detail_->fine_width(), fh = detail_->fine_height();
  const double scale = std::ldexp(1.0, detail_->levels());
  const auto fine_of = [&](std::size_t k) {
    return footprint((px.col[k] + 0.5) * scale - 0.5, (px.row[k] + 0.5) * scale - 0.5, fw, fh);
  };
  PixelRect fine{std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max(), 0, 0};
  bool any = false;
  for (int j = g.j0; j < g.j1; ++j)
    for (int i = g.i0; i < g.i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * window.columns + i;
      if (std::isnan(px.col[k]) || std::isnan(px.row[k])) continue;
      const Footprint f = fine_of(k);
      fine = {std::min(fine.c0, f.c0), std::min(fine.r0, f.r0), std::max(fine.c1, f.c1 + 1), std::max(fine.r1, f.r1 + 1)};
      any = true;
    }
  if (!any) return Ok{};
  RectGrid<float> coarse;
  RectGrid<unsigned char> was_void;
  if (Status st = fill_.filled(reader(h), detail_->coarse_needed(fine), coarse, &was_void); !st) return st;
  RectGrid<double> detailed;
  detail_->synthesize(coarse, fine, detailed);
  for (int j = g.j0; j < g.j1; ++j)
    for (int i = g.i0; i < g.i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * window.columns + i;
      if (std::isnan(px.col[k]) || std::isnan(px.row[k])) continue;
      out.height_m[k] = static_cast<float>(bilinear(detailed, fine_of(k)));
      const double beyond = outside_px(px.col[k], px.row[k], w, ht);
      out.outside_m[k] = static_cast<float>(beyond * plan_.pixel_size_m);
      const Footprint c = footprint(px.col[k], px.row[k], w, ht);
      out.state[k] = beyond > 0 ? PostState::kOutside : touches_void(was_void, c) ? PostState::kFilled : PostState::kValid;
    }
  return Ok{};
}

}  // namespace fvss::pipeline
