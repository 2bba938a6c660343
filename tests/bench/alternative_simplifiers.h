// The simplifiers the greedy-insertion mesher was chosen against, kept so the choice can be
// re-measured (tests/bench/simplifier_bench.cpp), not used by the build:
//  - RTIN (right-triangulated irregular network, as in Mapbox's Martini): a binary hierarchy
//    of right triangles over a 2^k + 1 grid, split where the accumulated midpoint error
//    exceeds a threshold;
//  - meshoptimizer's edge collapse (meshopt_simplify, quadric error, tile border locked).
// Neither bounds the maximum vertical error of the result, so each is wrapped in a search for
// the largest threshold whose exactly measured error is within the budget.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/mesh/delaunay_tin.h"

namespace fvss::pipeline::mesh {

struct SimpleMesh {
  std::vector<TinPoint> points;  // tile-local (u, v), heights in metres
  std::vector<std::int32_t> triangles;
};

// A full-resolution tile grid: `size` + 1 samples a side, row-major from the south.
struct GridTile {
  std::int32_t size = 0;
  std::vector<float> heights_m;
  float at(std::int32_t u, std::int32_t v) const {
    return heights_m[static_cast<std::size_t>(v) * static_cast<std::size_t>(size + 1) + static_cast<std::size_t>(u)];
  }
};

class Rtin {
 public:
  explicit Rtin(const GridTile& grid);  // precondition: size is a power of two
  SimpleMesh mesh(double threshold_m, double height_step_m) const;

 private:
  const GridTile& grid_;
  std::vector<float> errors_;
};

// Precondition: size is a power of two. `spacing_m` scales u/v to metres for the quadrics.
SimpleMesh meshopt_edge_collapse(const GridTile& grid, double spacing_m, float target_error, double height_step_m);

}  // namespace fvss::pipeline::mesh
