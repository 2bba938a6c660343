// What check proves of a database built with features (pipeline/features/), from the user's
// vector file, not from anything the build kept:
//  - every outline segment of a finest tile is a chain of the tile's mesh edges: the lattice
//    points on the segment that are vertices run from one end to the other, each consecutive
//    pair an edge (exact integer arithmetic);
//  - (with the sources) the surface is within budget of the featured posts, so inside a
//    feature of the feature's rule, by the tile audit over the featured grid; and the
//    manifest's figures of the change (posts, cut, fill) are those found afresh.
#pragma once

#include <string>
#include <vector>

#include "formats/tile.h"
#include "pipeline/features/feature_graph.h"
#include "pipeline/plan/quadtree_plan.h"

namespace fvss::pipeline {

// One line per outline segment of `tile` (a finest tile) that is not made of its mesh edges.
std::vector<std::string> outline_failures(const formats::Tile& tile, const FeatureGraph& graph, const QuadtreePlan& plan);

}  // namespace fvss::pipeline
