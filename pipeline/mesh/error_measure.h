// Exact vertical error of a tile mesh: every finest-grid sample the tile covers is compared
// with the mesh triangle(s) containing it, streaming the samples in row strips so a coarse
// tile (up to (256 * 2^L + 1)^2 samples) never holds more than about 1 MiB of them.
// Used by the build (to find violators and record the tile's error) and by `fvss-db check`.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/result.h"
#include "pipeline/plan/sample_grid.h"
#include "pipeline/mesh/delaunay_tin.h"
#include "pipeline/mesh/greedy_mesher.h"

namespace fvss::pipeline::mesh {

struct TileSamples {
  std::int64_t first_column = 0;  // the tile's south-west sample in the finest grid
  std::int64_t first_row = 0;
  std::int32_t size = 0;          // samples 0..size on each side
  std::int32_t unit = 1;          // vertex lattice units per sample (plane.h); points are in these
};

struct MeshError {
  double max_error_m = 0;
  // Per triangle, the sample of largest error (error -1 when a triangle covers no sample).
  std::vector<double> triangle_error_m;
  std::vector<Sample> triangle_worst;
};

// `points` are tile-local (u, v) on the vertex lattice with heights in metres; the per-triangle
// worst samples are in samples; `triangles` counter-clockwise triples.
// Precondition: the triangles tile the square [0, size]^2 (every sample lies in one).
Result<MeshError> measure_mesh_error(const SampleGrid& grid, const TileSamples& tile,
                                     const std::vector<TinPoint>& points,
                                     const std::vector<std::int32_t>& triangles);

}  // namespace fvss::pipeline::mesh
