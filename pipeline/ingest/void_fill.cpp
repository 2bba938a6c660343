#include "pipeline/ingest/void_fill.h"

#include <cmath>
#include <limits>

namespace fvss::pipeline {
namespace {

constexpr int kMinStoredLevel = 3;
constexpr long long kMaxStoredCells = 1LL << 20;
// Scan chunks: whole numbers of level-K blocks, a few MiB at most, large enough that GDAL reads
// efficiently.
constexpr long long kScanRows = 128, kScanColumns = 2048;

struct Level {
  RectGrid<float> value;   // pulled mean of the valid samples below
  RectGrid<float> weight;  // in [0, 1]
};

// Level-0 arrays from raw heights: voids get weight 0.
void seed_level(const PixelRect& rect, const std::vector<float>& raw, Level& out) {
  out.value.reset(rect);
  out.weight.reset(rect);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const bool valid = !std::isnan(raw[i]);
    out.value.v[i] = valid ? raw[i] : 0.0f;
    out.weight.v[i] = valid ? 1.0f : 0.0f;
  }
}

// Pull: parents on `rect` from children (which must cover children_of(rect)).
void pull(const Level& child, long long child_w, long long child_h, const PixelRect& rect, Level& parent) {
  parent.value.reset(rect);
  parent.weight.reset(rect);
  for (long long r = rect.r0; r < rect.r1; ++r)
    for (long long c = rect.c0; c < rect.c1; ++c) {
      double sum_w = 0, sum_v = 0;
      for (long long dr = 0; dr < 2; ++dr)
        for (long long dc = 0; dc < 2; ++dc) {
          const long long cc = 2 * c + dc, cr = 2 * r + dr;
          if (cc >= child_w || cr >= child_h) continue;
          const double w = child.weight.at(cc, cr);
          sum_w += w;
          sum_v += w * child.value.at(cc, cr);
        }
      parent.weight.at(c, r) = static_cast<float>(std::min(1.0, sum_w));
      parent.value.at(c, r) = sum_w > 0 ? static_cast<float>(sum_v / sum_w) : 0.0f;
    }
}

// Parents a child index blends when upsampled, and their weights (child centre at i/2 - 1/4).
struct Taps {
  long long lo, hi;
  double w_lo, w_hi;
};
Taps taps(long long i, long long parent_n) {
  const long long lo = (i % 2 == 0) ? i / 2 - 1 : i / 2;
  const double w_lo = (i % 2 == 0) ? 0.25 : 0.75;
  return {std::clamp(lo, 0LL, parent_n - 1), std::clamp(lo + 1, 0LL, parent_n - 1), w_lo, 1.0 - w_lo};
}

PixelRect upsample_parents(const PixelRect& r, long long parent_w, long long parent_h) {
  return clamp_rect({floor_half(r.c0) - 1, floor_half(r.r0) - 1, floor_half(r.c1 - 1) + 2, floor_half(r.r1 - 1) + 2},
                    parent_w, parent_h);
}

// Push: filled cells on `rect` from the pulled level and the filled level above.
void push(const Level& level, const RectGrid<float>& filled_parent, long long parent_w, long long parent_h,
          const PixelRect& rect, RectGrid<float>& out) {
  out.reset(rect);
  for (long long r = rect.r0; r < rect.r1; ++r) {
    const Taps ty = taps(r, parent_h);
    for (long long c = rect.c0; c < rect.c1; ++c) {
      const float w = level.weight.at(c, r);
      if (w >= 1.0f) {
        out.at(c, r) = level.value.at(c, r);
        continue;
      }
      const Taps tx = taps(c, parent_w);
      const double up = ty.w_lo * (tx.w_lo * filled_parent.at(tx.lo, ty.lo) + tx.w_hi * filled_parent.at(tx.hi, ty.lo)) +
                        ty.w_hi * (tx.w_lo * filled_parent.at(tx.lo, ty.hi) + tx.w_hi * filled_parent.at(tx.hi, ty.hi));
      out.at(c, r) = static_cast<float>(w * static_cast<double>(level.value.at(c, r)) + (1.0 - w) * up);
    }
  }
}

void level_sizes(long long w, long long h, std::vector<long long>& ws, std::vector<long long>& hs) {
  ws = {w};
  hs = {h};
  while (ws.back() > 1 || hs.back() > 1) {
    ws.push_back(half_up(ws.back()));
    hs.push_back(half_up(hs.back()));
  }
}

// Pulls a level-0 block up to `levels` levels; the block's rows and columns start at multiples of
// 2^levels so every parent it yields is complete.
Level pull_block(Level base, const std::vector<long long>& ws, const std::vector<long long>& hs, int levels) {
  for (int k = 1; k <= levels; ++k) {
    const PixelRect& cr = base.value.rect;
    const PixelRect pr = clamp_rect({cr.c0 / 2, cr.r0 / 2, half_up(cr.c1), half_up(cr.r1)}, ws[k], hs[k]);
    Level up;
    pull(base, ws[k - 1], hs[k - 1], pr, up);
    base = std::move(up);
  }
  return base;
}

void accumulate_stats(const PixelRect& rect, const std::vector<float>& raw, const PixelRect& inner, CropStats& s) {
  for (long long r = rect.r0; r < rect.r1; ++r)
    for (long long c = rect.c0; c < rect.c1; ++c) {
      const float v = raw[static_cast<std::size_t>(r - rect.r0) * rect.width() + (c - rect.c0)];
      if (std::isnan(v)) {
        ++s.voids;
        continue;
      }
      if (c < inner.c0 || c >= inner.c1 || r < inner.r0 || r >= inner.r1) continue;
      s.min_m = std::min<double>(s.min_m, v);
      s.max_m = std::max<double>(s.max_m, v);
      ++s.valid;
    }
}

}  // namespace

Result<VoidFill> VoidFill::scan(const RawReader& read, long long width, long long height, const PixelRect& inner,
                                CropStats* stats) {
  VoidFill f;
  level_sizes(width, height, f.level_w_, f.level_h_);
  const int top = static_cast<int>(f.level_w_.size()) - 1;
  int k = std::min(kMinStoredLevel, top);
  while (k < top && f.level_w_[k] * f.level_h_[k] > kMaxStoredCells) ++k;
  f.stored_level_ = k;

  CropStats s{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0, 0};
  f.void_blocks_.reset({0, 0, f.level_w_[k], f.level_h_[k]});
  const long long block = 1LL << k;
  const long long chunk_rows = std::max(block, kScanRows), chunk_cols = std::max(block * 64, kScanColumns);
  const auto for_each_chunk = [&](const std::function<void(const PixelRect&, const std::vector<float>&)>& visit) -> Status {
    std::vector<float> raw;
    for (long long r0 = 0; r0 < height; r0 += chunk_rows)
      for (long long c0 = 0; c0 < width; c0 += chunk_cols) {
        const PixelRect rect{c0, r0, std::min(width, c0 + chunk_cols), std::min(height, r0 + chunk_rows)};
        if (Status st = read(rect, raw); !st) return st;
        visit(rect, raw);
      }
    return Ok{};
  };
  // First pass: statistics and where the voids are. Most sources have none and stop here.
  Status first = for_each_chunk([&](const PixelRect& rect, const std::vector<float>& raw) {
    const long long voids_before = s.voids;
    accumulate_stats(rect, raw, inner, s);
    if (s.voids == voids_before) return;
    for (long long r = rect.r0; r < rect.r1; ++r)
      for (long long c = rect.c0; c < rect.c1; ++c)
        if (std::isnan(raw[static_cast<std::size_t>(r - rect.r0) * rect.width() + (c - rect.c0)]))
          f.void_blocks_.at(c >> k, r >> k) = 1;
  });
  if (!first) return first.take_error();
  *stats = s;
  f.has_voids_ = s.voids > 0;
  if (!f.has_voids_) {
    f.void_blocks_ = {};
    return f;
  }
  // Second pass: the pulled level K.
  Level coarse;
  coarse.value.reset({0, 0, f.level_w_[k], f.level_h_[k]});
  coarse.weight.reset(coarse.value.rect);
  Status second = for_each_chunk([&](const PixelRect& rect, const std::vector<float>& raw) {
    Level base;
    seed_level(rect, raw, base);
    const Level up = pull_block(std::move(base), f.level_w_, f.level_h_, k);
    for (long long r = up.value.rect.r0; r < up.value.rect.r1; ++r)
      for (long long c = up.value.rect.c0; c < up.value.rect.c1; ++c) {
        coarse.value.at(c, r) = up.value.at(c, r);
        coarse.weight.at(c, r) = up.weight.at(c, r);
      }
  });
  if (!second) return second.take_error();
  // Pull the stored level up to the top, then push back down to K: only filled level K is kept.
  std::vector<Level> levels;
  levels.push_back(std::move(coarse));
  for (int j = k + 1; j <= top; ++j) {
    Level up;
    pull(levels.back(), f.level_w_[j - 1], f.level_h_[j - 1], {0, 0, f.level_w_[j], f.level_h_[j]}, up);
    levels.push_back(std::move(up));
  }
  RectGrid<float> filled = levels.back().value;
  for (int j = top - 1; j >= k; --j) {
    RectGrid<float> down;
    push(levels[j - k], filled, f.level_w_[j + 1], f.level_h_[j + 1], {0, 0, f.level_w_[j], f.level_h_[j]}, down);
    filled = std::move(down);
  }
  f.stored_ = std::move(filled);
  return f;
}

bool VoidFill::window_has_voids(const PixelRect& rect) const {
  if (!has_voids_) return false;
  const int k = stored_level_;
  for (long long r = rect.r0 >> k; r <= (rect.r1 - 1) >> k; ++r)
    for (long long c = rect.c0 >> k; c <= (rect.c1 - 1) >> k; ++c)
      if (void_blocks_.at(c, r)) return true;
  return false;
}

Status VoidFill::filled(const RawReader& read, const PixelRect& rect, RectGrid<float>& out,
                        RectGrid<unsigned char>* was_void) const {
  if (!window_has_voids(rect)) {
    out.rect = rect;
    if (Status st = read(rect, out.v); !st) return st;
    if (was_void) was_void->reset(rect, 0);
    return Ok{};
  }
  const int k = stored_level_;
  // Rectangles each level must fill (R) and must pull (Q), from the window up to level K.
  std::vector<PixelRect> need(k + 1), pulled(k);
  need[0] = rect;
  for (int j = 1; j <= k; ++j) need[j] = upsample_parents(need[j - 1], level_w_[j], level_h_[j]);
  pulled[k - 1] = need[k - 1];
  for (int j = k - 2; j >= 0; --j)
    pulled[j] = union_rect(need[j], children_of(pulled[j + 1], level_w_[j], level_h_[j]));

  std::vector<float> raw;
  if (Status st = read(pulled[0], raw); !st) return st;
  std::vector<Level> levels(k);
  seed_level(pulled[0], raw, levels[0]);
  if (was_void) {
    was_void->reset(rect, 0);
    for (long long r = rect.r0; r < rect.r1; ++r)
      for (long long c = rect.c0; c < rect.c1; ++c) was_void->at(c, r) = levels[0].weight.at(c, r) == 0.0f;
  }
  for (int j = 1; j < k; ++j) pull(levels[j - 1], level_w_[j - 1], level_h_[j - 1], pulled[j], levels[j]);
  RectGrid<float> down;
  const RectGrid<float>* above = &stored_;
  for (int j = k - 1; j >= 0; --j) {
    push(levels[j], *above, level_w_[j + 1], level_h_[j + 1], need[j], out);
    std::swap(out, down);
    above = &down;
  }
  std::swap(out, down);
  return Ok{};
}

}  // namespace fvss::pipeline
