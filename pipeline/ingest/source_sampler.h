// One source, prepared for a region, sampled on any grid of posts of the frame.
//
// Resampling rule: bilinear between the four source samples around a post (pixel-centre
// convention), on the void-filled source (void_fill.h), or, where fractal detail is on, bilinear
// between the finest detail cells (fractal_detail.h). Bilinear keeps every value within the
// range of its neighbours (no overshoot at cliffs, unlike cubic) and is exact at the source's
// own posts. Beyond the crop, a post takes the value at the nearest crop edge (coordinates are
// clamped), so the surface stays continuous however far a grid reaches.
//
// Memory: a window is cut into groups of posts whose source footprint is at most a few hundred
// pixels on a side, so a sparse window over a huge source reads a little around each group, and
// memory follows the window, not the source.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "pipeline/ingest/fractal_detail.h"
#include "pipeline/ingest/source_reader.h"
#include "pipeline/ingest/void_fill.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

enum class PostState : std::uint8_t {
  kOutside,  // beyond the source's crop: value held from its edge
  kFilled,   // inside, but a void of the source touches the post: value from the void fill
  kValid,    // inside, from real samples
};

// Where a window's results go, row-major from the south row (as GridWindow): heights always;
// the state and the distance beyond the crop's edge (0 inside) only when the mosaic needs them;
// coverage alone (cheaper than the state) when asked.
struct PostsOut {
  float* height_m = nullptr;
  PostState* state = nullptr;
  float* outside_m = nullptr;
  std::uint8_t* covered = nullptr;  // 1 where the post is not beyond the crop (state != kOutside)
};

// Everything decided about a source when the surface is opened.
struct SourcePlan {
  SourceGeoref georef;
  CropPlacement crop;
  PixelRect inner;                 // the region's own pixels, in crop coordinates
  double reference_lon_deg = 0;
  double lattice_step_m = 0;
  double pixel_size_m = 0;         // sqrt of the pixel's area in the frame, at the region's centre
  int order = 0;                   // place among the inputs
  DetailParams detail;             // detail.levels == 0: none
  CropStats stats;                 // filled by SourceSampler::open
};

class SourceSampler {
 public:
  // Reads the crop once (statistics, void-fill pyramid).
  static Result<std::unique_ptr<SourceSampler>> open(SourcePlan plan, const OGRSpatialReference& frame,
                                                     CrsTransforms& transforms);

  const SourcePlan& plan() const { return plan_; }
  Status sample(const GridWindow& window, const PostsOut& out) const;

 private:
  SourceSampler(SourcePlan plan, PixelMapper mapper);
  Status sample_group(SourceHandle& h, int stride, const PostPixels& px, const PostsOut& out) const;
  Status sample_group_detail(SourceHandle& h, int stride, const PostPixels& px, const PostsOut& out) const;
  void classify(int stride, const PostPixels& px, std::size_t k, bool touches_void, const PostsOut& out) const;
  int group_side(const SourceHandle& h, const GridWindow& window) const;
  RawReader reader(SourceHandle& h) const;

  SourcePlan plan_;
  ReaderPool pool_;
  VoidFill fill_;
  std::optional<FractalDetail> detail_;
};

}  // namespace fvss::pipeline
