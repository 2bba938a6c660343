// Voids filled by pull-push (Gortler, Grzeszczuk, Szeliski, Cohen, "The Lumigraph", SIGGRAPH
// 1996, section 3.3): a pyramid of 2:1 levels where each coarse cell is the weighted mean of its
// four children (weight = number of valid children, capped at 1), then from the top down every
// cell that is not fully known blends in the bilinear upsampling of the filled level above.
// A void gets a smooth surface that meets its valid surroundings; valid samples never change;
// the result is deterministic and needs no parameter.
//
// Bounded memory, window by window: the levels from K up (K >= 3, chosen so level K holds at most
// 2^20 cells) are computed once, by streaming the crop, and kept; levels below K are recomputed
// for each window from the source pixels around it. Every cell is always computed from the
// same cells in the same order, so a pixel's filled value is the same whichever window asks.
#pragma once

#include <functional>
#include <vector>

#include "formats/result.h"
#include "pipeline/ingest/pixel_rect.h"

namespace fvss::pipeline {

// Reads source heights in metres (NaN = void) for a rectangle inside the crop, row-major.
using RawReader = std::function<Status(const PixelRect& rect, std::vector<float>& heights_m)>;

struct CropStats {
  double min_m = 0, max_m = 0;
  long long valid = 0;  // valid samples inside the region's rectangle
  long long voids = 0;  // voids anywhere in the crop
};

class VoidFill {
 public:
  // One pass over the crop (width x height pixels) in strips: statistics of `inner` (the
  // region's own pixels) and, when the crop has voids, the stored coarse levels.
  static Result<VoidFill> scan(const RawReader& read, long long width, long long height, const PixelRect& inner,
                               CropStats* stats);

  bool has_voids() const { return has_voids_; }

  // Heights on `rect` (inside the crop) with every void filled; `was_void` (optional) marks the
  // pixels that were voids in the source.
  Status filled(const RawReader& read, const PixelRect& rect, RectGrid<float>& out,
                RectGrid<unsigned char>* was_void) const;

 private:
  bool window_has_voids(const PixelRect& rect) const;

  bool has_voids_ = false;
  int stored_level_ = 0;
  std::vector<long long> level_w_, level_h_;  // size of every level, 0 = the crop
  RectGrid<float> stored_;                    // the filled level K
  RectGrid<unsigned char> void_blocks_;       // per level-K cell: a void among its pixels
};

}  // namespace fvss::pipeline
