// The user's own elevation samples, read straight from the source files: what a database's
// error bound is measured against (DESIGN.md, "Error"). Nothing here goes through the build's
// resampling (pipeline/ingest's SourceSampler, void fill, detail synthesis): a sample is one
// pixel of one source, at its pixel centre transformed into the database frame by the PROJ
// operation the build uses for that pair of CRSs (CrsTransforms), its value in metres (band
// scale and offset, then the declared vertical unit, as source_georef.h reads them).
//
// Voids (the band's no-data value, or heights no ground has: vertical_units.h) are not
// samples. They are counted, so a report can say how much of the surface is fill, not data.
//
// Overlaps follow the mosaic rule of open_surface.h: a sample belongs to the mosaic unless a
// source that wins there (finer, or as fine within 2^(1/40) and earlier in the order) has a
// real sample at the pixel nearest to it. (The build decides per post from the four pixels
// around it, so within half a pixel of a source's edge the two rules may pick differently.)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"

namespace fvss::pipeline::truth {

struct SourcePoint {
  double x_m = 0;  // database frame, east
  double y_m = 0;  // north
  double z_m = 0;  // height above the source's vertical datum, metres
};

// A sample on a rectangle's edge is in it: a sample on a tile's border belongs to the tile,
// however the transformation rounds its position (kEdgeSlackM, a tenth of a millimetre).
inline constexpr double kEdgeSlackM = 1e-4;
struct FrameRect {
  double min_x_m = 0, min_y_m = 0, max_x_m = 0, max_y_m = 0;
  bool contains(double x, double y) const {
    return x >= min_x_m - kEdgeSlackM && x <= max_x_m + kEdgeSlackM && y >= min_y_m - kEdgeSlackM &&
           y <= max_y_m + kEdgeSlackM;
  }
};

// Pixels between exactly placed nodes (tried in turn), and the largest position error the
// interpolation may have (a thousandth of the build's vertex lattice unit at 1 m posts).
inline constexpr int kPlacementSteps[] = {16, 4};
inline constexpr double kMaxPlacementErrorM = 1e-6;

struct PointsInRect {
  std::vector<SourcePoint> points;       // source by source in mosaic priority, row by row
  std::vector<SourcePoint> void_points;  // void pixels' centres in the rectangle (z = 0), where no
                                         // winning source has data: the positions the build fills
};

struct SourcePointsOptions {
  std::vector<std::string> inputs;  // files, directories, globs (as given to the build)
  std::string source_crs;           // for sources that declare none
};

class SourcePoints {
 public:
  static Result<std::unique_ptr<SourcePoints>> open(const SourcePointsOptions& options, const formats::Frame& frame);
  ~SourcePoints();

  // How a sample's position reaches the frame.
  //  kExact         PROJ for every sample (what `check --source` measures with).
  //  kInterpolated  PROJ at every 16th pixel centre of each row strip, bilinear in between,
  //                 checked against PROJ at every cell's centre (where a smooth map's bilinear
  //                 error peaks); a strip with a cell off by more than kMaxPlacementErrorM tries
  //                 every 4th, then is placed exactly (as is one with a node PROJ cannot place).
  //                 Cells of tens of metres pass (4096 x 4096 St Helens, 2.4 x 3.4 m pixels, NAD27
  //                 UTM into a WGS-84 frame: 16.8 M samples placed in 7.1 s exactly); pixels of
  //                 30 m and more are placed exactly, and are few. The build's choice.
  enum class Placement { kExact, kInterpolated };
  // Every sample of the mosaic whose position lies in `rect` (edges included). Thread-safe.
  Result<PointsInRect> in_rect(const FrameRect& rect, Placement placement = Placement::kExact) const;
  std::size_t source_count() const;

 private:
  struct Source;
  SourcePoints();
  std::vector<std::unique_ptr<Source>> sources_;  // in mosaic priority
};

}  // namespace fvss::pipeline::truth
