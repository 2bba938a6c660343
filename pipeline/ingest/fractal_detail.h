// Deterministic fractal detail below a coarse source's resolution, honouring the source: each
// coarse sample is taken as the mean height of its cell, and every subdivision keeps it so.
//
// A cell splits into 2 x 2 children, m times (until children are no larger than the detail
// spacing). A child is its parent plus the average-interpolating quartic correction (Donoho
// 1992, "Interpolating wavelet transforms": the quartic whose means over the five cells around
// the parent are theirs, averaged over the child's half: child = p0 +/- (11/64 (p1 - p-1)
// - 3/128 (p2 - p-2)) per axis, tensor product in 2-D). It keeps the parent's mean exactly and
// continues the surface smoothly (the quadratic scheme's creases along cell edges show in
// shaded relief; the quartic's do not). To it is added a displacement whose four values sum to
// zero (so the mean still holds) with amplitude roughness * relief * 2^(-level * hurst), relief
// being the height range of the coarse 3 x 3 neighbourhood, interpolated bilinearly between
// coarse cells so the texture has no seams: rugged terrain gets rugged detail, plains gentle. The
// relief counts as at least kMinReliefM: coarse land data was compiled from contours (ETOPO5
// steps by 100 ft, about 30 m, around Shenyang), so a coarse plane hides up to half a step of
// real relief; a perfectly flat plain would be the one shape the source cannot vouch for. Displacements come from a hash of (seed, level, absolute cell index), so the
// detail is reproducible, the same whichever window asks, and the same for a place whatever
// region is built around it.
#pragma once

#include <cstdint>

#include "formats/result.h"
#include "pipeline/ingest/pixel_rect.h"

namespace fvss::pipeline {

inline constexpr double kMinReliefM = 15.0;

struct DetailParams {
  int levels = 0;             // m: fine cells are 2^-m of a coarse cell
  std::uint64_t seed = 1;
  double roughness = 0.2;     // displacement per unit of relief at the first level
  double hurst = 0.8;         // amplitude halves every 1/hurst levels (fractal dimension 3 - H)
};

// Where the coarse grid sits among the source's absolute indices (for the hash): the crop's
// origin in source pixels, and the source width for sources that wrap in longitude (0 = none).
struct DetailPlacement {
  long long coarse_width = 0, coarse_height = 0;  // the crop
  long long origin_col = 0, origin_row = 0;
  long long wrap_columns = 0;
};

// A reproducible number in [-1, 1) for (seed, level, col, row): the detail's displacements.
// One 64-bit mix of the level's key and the packed cell index (distinct for |col| < 2^32).
std::uint64_t level_key(std::uint64_t seed, long long level);
double hash_unit(std::uint64_t key, long long col, long long row);

class FractalDetail {
 public:
  FractalDetail(DetailParams params, DetailPlacement placement) : p_(params), at_(placement) {}

  int levels() const { return p_.levels; }
  long long fine_width() const { return at_.coarse_width << p_.levels; }
  long long fine_height() const { return at_.coarse_height << p_.levels; }

  // The coarse cells that `fine` (a rectangle of finest cells) depends on.
  PixelRect coarse_needed(const PixelRect& fine) const;

  // Finest-level heights on `fine`; `coarse` must cover coarse_needed(fine).
  void synthesize(const RectGrid<float>& coarse, const PixelRect& fine, RectGrid<double>& out) const;

 private:
  void split_level(int level, const RectGrid<double>& parents, const RectGrid<double>& relief, const PixelRect& children,
                   RectGrid<double>& out) const;
  DetailParams p_;
  DetailPlacement at_;
};

}  // namespace fvss::pipeline
