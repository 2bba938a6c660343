// Posts on the source's own samples. The error bound is against the user's samples, each at
// its own position (DESIGN.md, "Error"); posts resampled between samples blend four of them,
// and on real DEMs that clips one-sample crests and pits by tens of metres before the mesher
// sees them (St Helens: a 2125 m crest between neighbours at 2087 and 2084 m became a
// 2103.9 m post in the local transverse Mercator, 0.6 degrees turned against the UTM grid).
// So when one projected source is used, or several on one grid (one CRS, one pixel size,
// origins whole pixels apart: the tiles of a national product), the frame is that projection,
// shifted so that (0, 0) is the pixel centre nearest the centre of their union: the posts are
// then exactly the samples (where tiles overlap, the one the mosaic rules choose), and a bound
// proven on the posts is a bound on the samples. On a 4-tile 30 m UTM mosaic (1.35 M samples,
// --max-error 2, 2 cores) this builds in 10.2 s instead of 45 s with the samples between the
// posts, and every level is within budget of every sample.
//
// When this cannot be done, the build says why, and its samples lie between the posts: they
// are inserted and measured at their own positions (pipeline/assembly/tile_truth.h): sources
// in several CRSs, pixel sizes or grids, a geographic source (its grid is not square in any
// conformal flat frame), a rotated geotransform or non-square pixels (the quadtree's posts are
// square), a unit other than the metre, synthetic detail (posts finer than the samples), a
// frame the user chose.
//
// The runtime places latitudes and longitudes with the local transverse Mercator at the
// frame's origin (formats/geo_frame.h); the frame records the rotation and scale between the
// two at the origin (Frame::grid_rotation_deg, grid_scale), which leaves placement errors of
// the projections' second order: under a metre within 20 km of the origin for UTM.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "pipeline/ingest/crs_transforms.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/source_georef.h"

namespace fvss::pipeline {

struct AlignedFrame {
  formats::Frame frame;
  double spacing_m = 0;  // the source's pixel size: the frame's points (i, j) * spacing_m are its samples
};

// The aligned frame for these sources and options, or nullopt with the reason in `why_not`.
std::optional<AlignedFrame> aligned_frame(const std::vector<SourceGeoref>& sources, const SurfaceOptions& options,
                                          CrsTransforms& transforms, std::string* why_not);

}  // namespace fvss::pipeline
