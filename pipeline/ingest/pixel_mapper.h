// Where a frame position falls in a source raster: frame (x, y) in metres to the source's
// pixel coordinates (column, row), pixel-centre convention (column 0.0 is the centre of the
// first column), relative to a crop origin. Exact (PROJ for every point) or through a lattice.
//
// The lattice: PROJ is exact but costs about a microsecond a point, too slow for tens of
// millions of posts, so the mapping is evaluated exactly at the nodes of a square lattice of
// step L metres anchored at the frame origin and interpolated bilinearly in between. L is the
// largest power of two (<= 4096 m) whose interpolation error, measured over the region, stays
// below 1/64 pixel. Because the lattice is anchored on the frame and not on the window asked,
// a post maps to the same pixel coordinates whichever window contains it.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "formats/result.h"
#include "pipeline/ingest/crs_transforms.h"
#include "pipeline/ingest/source_georef.h"

class OGRSpatialReference;
class OGRCoordinateTransformation;

namespace fvss::pipeline {

struct FrameBox {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool empty() const { return !(max_x > min_x && max_y > min_y); }
};

// Post positions are snapped to 1/1024 m before mapping: two windows that compute the same post
// with different rounding (origin + i * spacing) then map it identically.
inline double snap_position(double v) { return std::round(v * 1024.0) / 1024.0; }

class PixelMapper {
 public:
  // `reference_lon_deg`: geographic sources bring every longitude to within 180 degrees of it.
  static Result<PixelMapper> create(const SourceGeoref& source, const OGRSpatialReference& frame,
                                    CrsTransforms& transforms, double reference_lon_deg, double crop_col,
                                    double crop_row);
  // The same mapping with a transformation of its own (for another thread).
  Result<PixelMapper> clone() const;
  PixelMapper(PixelMapper&&) noexcept;
  PixelMapper& operator=(PixelMapper&&) noexcept;
  ~PixelMapper();

  // Exact mapping of n points; a point PROJ cannot transform gets NaN.
  void map_points(std::size_t n, const double* x, const double* y, double* col, double* row) const;

 private:
  PixelMapper() = default;
  std::unique_ptr<OGRCoordinateTransformation> to_source_;
  // From the source's own coordinates to crop pixels.
  struct ToPixels {
    std::array<double, 6> inverse_gt{};
    bool geographic = false;
    double reference_lon_deg = 0;
    double crop_col = 0, crop_row = 0;
  } to_pixels_;
};

// Pixel coordinates of posts [i0, i1) x [j0, j1) of a grid (post (i, j) at min + (i, j) * spacing,
// computed from the whole grid's origin so a post is the same number in every sub-range).
struct PostPixels {
  int i0 = 0, j0 = 0, columns = 0, rows = 0;
  std::vector<double> col, row;  // row-major over the sub-range, j0 first (the southern row)
};

struct GridRange {
  double min_x, min_y, spacing;
  int i0, j0, i1, j1;
};

// Chooses the lattice step for a mapper over a region of the frame.
double choose_lattice_step(const PixelMapper& mapper, const FrameBox& region);

void map_grid(const PixelMapper& mapper, double lattice_step_m, const GridRange& range, PostPixels& out);

}  // namespace fvss::pipeline
