// The model optimiser's per-mesh steps, each a pure function on a quantised mesh:
// quantisation to the stored vertex format, merging vertices that are identical at the stored
// precision, dropping degenerate and repeated triangles, and meshoptimizer's three GPU orders
// (post-transform cache, overdraw, vertex fetch), in the order meshoptimizer prescribes.
#pragma once

#include <vector>

#include "formats/model.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

// Positions on a 16-bit grid over the mesh's bounding box (per axis; a 10 m fuselage gets
// 0.15 mm steps), octahedral snorm8 normals, 16-bit texture coordinates over their range.
formats::ModelMesh quantise_mesh(const SourceMesh& mesh);

// Positions (x, y, z floats) of every vertex, dequantised.
std::vector<float> dequantised_positions(const formats::ModelMesh& mesh);

// Vertices whose stored records are identical become one (meshopt_generateVertexRemap).
void merge_duplicate_vertices(formats::ModelMesh& mesh);

// Drops triangles with a repeated corner or collinear (zero-area) quantised corners, and
// triangles that repeat another with the same corners and winding. A triangle and its
// reverse are both kept: that is a two-sided surface, not redundancy.
void remove_degenerate_and_redundant_triangles(formats::ModelMesh& mesh);

void optimise_vertex_cache(formats::ModelMesh& mesh);
// Threshold 1.05: up to 5% more cache misses for less overdraw (meshoptimizer's advice).
void optimise_overdraw(formats::ModelMesh& mesh);
// Reorders vertices by first use and drops unused ones.
void optimise_vertex_fetch(formats::ModelMesh& mesh);

}  // namespace fvss::pipeline
