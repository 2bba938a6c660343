// From a finished triangulation to the stored mesh: quantised heights on the level's height
// grid, normals from the DEM, skirts, GPU-friendly order (meshoptimizer), and each triangle's
// rotation canonical for the tile codec.
//
// Heights: q = (z - height_offset) / step with the level's power-of-two step and an offset
// that is a multiple of it, so every tile of a level decodes a shared border vertex to the
// very same double. Normals come from the source posts (central differences at the level's
// post spacing, bilinear between posts), never from the simplified mesh, so lighting does not
// betray the simplification. Skirts hang from every border edge by `skirt_depth_m`.
#pragma once

#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/assembly/tile_inputs.h"
#include "pipeline/mesh/delaunay_tin.h"

namespace fvss::pipeline {

struct AssemblyParams {
  double height_step_m = 0;
  double skirt_depth_m = 0;  // a multiple of height_step_m
  double post_spacing_m = 0;
  std::int32_t vertex_units = 1;  // lattice units per finest sample: the TIN's coordinates
};

// Precondition: every point of `tin` has a height that is a multiple of height_step_m. Fails
// when the heights do not fit 16 bits above the offset (the surface broke its declared range).
Result<formats::TileMesh> assemble_mesh(const mesh::DelaunayTin& tin, const TileInputs& inputs, const AssemblyParams& params);

}  // namespace fvss::pipeline
