// Feature boundaries made exact edges of a tile's mesh: the greedy mesher's triangulation
// re-triangulated by CGAL's constrained Delaunay triangulation (exact predicates) with the
// feature segments as constraints, then handed back as a DelaunayTin whose constrained edges
// later insertions never flip (delaunay_tin.h).
//
// Why CGAL here and not in the greedy loop: the greedy mesher inserts hundreds of thousands of
// points a tile into our integer triangulation, whose exact predicates and per-triangle change
// tracking the verifier relies on; the constraints are a few hundred segments a tile, inserted
// once. The segments must not cross each other except at shared endpoints (the feature graph
// snap-rounds them so: pipeline/features/feature_graph.h); a crossing that remains is refused,
// never resolved by an inexact intersection point.
//
// CGAL stays inside conform_tin.cpp: this header is plain C++.
#pragma once

#include <vector>

#include "formats/result.h"
#include "pipeline/mesh/delaunay_tin.h"

namespace fvss::pipeline::mesh {

// A constraint between two lattice points of the tile, 0..size; z is the height an endpoint
// gets when it is not a vertex yet (quantised by the caller).
struct LatticeSegment {
  TinPoint a, b;
};

// `tin`'s points plus the segments' endpoints, triangulated with every segment an edge (a
// segment through an existing vertex becomes two edges). Fails with one line when two
// segments cross between their endpoints or an endpoint lies outside the tile.
Result<DelaunayTin> conform_tin(const DelaunayTin& tin, const std::vector<LatticeSegment>& segments);

}  // namespace fvss::pipeline::mesh
