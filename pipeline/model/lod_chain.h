// Levels of detail of a model: each coarser level simplifies every mesh of level 0 with
// meshoptimizer's edge collapse (meshopt_simplify) to a geometric error target, then measures
// the error it really has (mesh_distance.h: a proven bound of the two-sided Hausdorff distance
// to level 0) and records that. Switch distances follow from the errors: a level is drawn from
// where its error projects to at most `pixel_error` pixels on the reference display.
#pragma once

#include <vector>

#include "formats/model.h"

namespace fvss::pipeline {

struct LodOptions {
  int max_levels = 4;                   // including level 0
  // Error targets relative to the model's bounding radius, level 1 first: 0.4%, 1.6%, 6.4%
  // (2 cm, 8 cm, 32 cm for the 10 m aircraft).
  std::vector<double> relative_errors{0.004, 0.016, 0.064};
  double min_reduction = 0.2;           // a level must drop at least 20% of the triangles
  double pixel_error = 1.0;             // on the reference display below
  double reference_height_px = 1080;
  double reference_fov_deg = 60;        // vertical
};

// Pixels per radian at the reference display's centre: height / (2 tan(fov / 2)).
double reference_pixels_per_radian(const LodOptions& options);

struct LodMesh {
  formats::ModelMesh mesh;
  double error_m = 0;  // bound of the distance to the level-0 mesh (0 at level 0)
};

// For each level l >= 1: every mesh of `level0` simplified (indices of the result match
// level0's), and the level's error: the largest bound of its meshes. Stops early when a level
// would not drop min_reduction of the previous one's triangles. `radius_m` is the model's
// bounding radius.
struct LodChain {
  std::vector<std::vector<LodMesh>> levels;  // levels[0] is level0 itself, error 0
  std::vector<double> level_errors_m;
};
LodChain build_lod_chain(const std::vector<formats::ModelMesh>& level0, double radius_m, const LodOptions& options);

// Switch-out distances for the chain's errors: level l is drawn until level l + 1's error
// projects to `pixel_error`; the last level until the whole model (radius r) would span that
// many pixels.
std::vector<formats::ModelLod> lod_switch_distances(const std::vector<double>& level_errors_m, double radius_m,
                                                    const LodOptions& options);

}  // namespace fvss::pipeline
