// The contract between ingest (GDAL: sources, mosaic, units, voids, reprojection, detail
// synthesis) and the database build (planning, meshing, tiles, visuals): the build sees one
// continuous elevation surface in the database frame and asks it for regular grids of posts.
// Header-only and free of GDAL, so the rooms that read a surface need not link ingest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"

namespace fvss::pipeline {

// A regular grid of posts in the database frame (metres, x east, y north): post (i, j) is at
// (min_x_m + i * spacing_m, min_y_m + j * spacing_m); j = 0 is the southern row.
struct GridWindow {
  double min_x_m = 0;
  double min_y_m = 0;
  double spacing_m = 0;
  int columns = 0;
  int rows = 0;
};

struct HeightGrid {
  GridWindow window;
  std::vector<float> heights_m;  // row-major from the south row; every value finite (voids filled)

  float at(int i, int j) const { return heights_m[static_cast<std::size_t>(j) * window.columns + i]; }
};

struct SurfaceInfo {
  formats::Frame frame;
  // Where real data is, in the frame; grids may be asked beyond it (values are then held at
  // the nearest data, so borders stay continuous) but the build writes no tile wholly outside.
  double data_min_x_m = 0, data_min_y_m = 0, data_max_x_m = 0, data_max_y_m = 0;
  double native_spacing_m = 0;  // the sources' own post spacing in the frame (finest source)
  // Range of the source samples in the region; synthetic detail can reach slightly beyond it.
  double min_height_m = 0, max_height_m = 0;
  bool synthetic_detail = false;
  // With synthetic detail: the size of the finest detail cells (the spacing asked for, or finer);
  // posts closer than native_spacing_m then still meet new relief down to this spacing.
  double detail_spacing_m = 0;
  std::vector<formats::SourceInfo> sources;
  // > 0: the frame's points (i, j) * sample_lattice_m are the source's own samples, and the
  // data box's corners are among them (pipeline/ingest/aligned_frame.h); otherwise the reason
  // posts fall between the samples.
  double sample_lattice_m = 0;
  std::string posts_between_samples;
};

// Thread-safe: the build samples windows from several worker threads at once. Memory of a
// sample() call is proportional to the window asked, not to the sources' size.
class ElevationSurface {
 public:
  virtual ~ElevationSurface() = default;
  virtual const SurfaceInfo& info() const = 0;
  virtual Result<HeightGrid> sample(const GridWindow& window) const = 0;
  // As sample(), and per post (the grid's order) whether a source's raster covers it (1) or its
  // value is held from the nearest source's edge (0): where tiles are worth building. A surface
  // without edges (an analytic one) covers every post.
  virtual Result<HeightGrid> sample_covered(const GridWindow& window, std::vector<std::uint8_t>& covered) const {
    covered.assign(static_cast<std::size_t>(window.columns) * static_cast<std::size_t>(window.rows), 1);
    return sample(window);
  }
};

}  // namespace fvss::pipeline
