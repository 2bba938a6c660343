// Where the build happens: the frame, the region's box in it, and for each source the crop of
// pixels that serves the region (plus a margin, so posts just beyond the region still see real
// data and bilinear taps and detail stencils never hit the crop's edge inside the region).
#pragma once

#include <optional>
#include <vector>

#include <ogr_spatialref.h>

#include "formats/manifest.h"
#include "pipeline/ingest/aligned_frame.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/source_sampler.h"

namespace fvss::pipeline {

// Margin of the crop around the region's pixels.
inline constexpr long long kCropMarginPx = 8;
// A local transverse Mercator frame stays within about 0.1% of true scale to 3 degrees from its
// central meridian and degrades fast beyond 20: regions wider than this need explicit bounds.
inline constexpr double kMaxRegionSpanDeg = 40.0;

struct Region {
  formats::Frame frame;
  OGRSpatialReference frame_srs;
  FrameBox box;                // the region in the frame
  double centre_lon_deg = 0;   // of the box's centre
  double centre_lat_deg = 0;
  // > 0: the frame's points (i, j) * sample_lattice_m are the source's samples (aligned_frame.h);
  // otherwise why posts fall between the samples.
  double sample_lattice_m = 0;
  std::string posts_between_samples;
};

Result<Region> choose_region(const SurfaceOptions& options, const std::vector<SourceGeoref>& sources,
                             CrsTransforms& transforms);

// The plan of one source for the region, or nullopt when the source does not reach it.
Result<std::optional<SourcePlan>> plan_source(const SourceGeoref& source, const Region& region, int order,
                                              const DetailOptions& detail, CrsTransforms& transforms);

// The frame box of a source's pixels `rect` (crop coordinates of `plan`).
Result<FrameBox> footprint_in_frame(const SourcePlan& plan, const PixelRect& rect, const OGRSpatialReference& frame,
                                    CrsTransforms& transforms);

}  // namespace fvss::pipeline
