// The feature outlines as a planar graph on the build's vertex lattice, split where they cross
// each other and the finest tiles' borders: what each finest tile makes exact edges of its
// mesh (pipeline/mesh/conform_tin.h).
//
// Why snap rounding (CGAL's iterated snap rounding, Snap_rounding_2): mesh vertices are lattice
// points (pipeline/mesh/plane.h), so a crossing of two outlines, or of an outline and a tile
// border, must become a lattice point, and rounding it must not make new crossings or let an
// edge cross another without a shared vertex. ISR guarantees both, with exact arithmetic, and
// keeps every rounded polyline within a few lattice units of its input (a few centimetres: the
// lattice is about 3 cm at 30 m posts). The finest tiles' border lines go in as segments too, so
// every outline is split at a lattice point on each border it crosses; both tiles along the
// border then lock that point into their shared border polyline, which keeps them identical.
//
// Only the finest level is cut: coarser levels keep the features within their budgets through
// the featured posts alone (feature_field.h), as they keep any terrain.
// CGAL stays inside feature_graph.cpp.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "formats/result.h"
#include "pipeline/features/feature_field.h"

namespace fvss::pipeline {

// The vertex lattice in the frame: lattice point (u, v) is at origin + (u, v) * unit_m; finest
// tile (x, y) spans u in [x * tile_units, (x + 1) * tile_units], v alike.
struct FeatureLattice {
  double origin_x_m = 0, origin_y_m = 0, unit_m = 1;
  std::int64_t tile_units = 256;
  std::int64_t tiles_x = 1, tiles_y = 1;  // finest tiles of the plan
};

struct GraphPoint {
  std::int64_t u = 0, v = 0;  // lattice
  double z_m = 0;             // the featured surface there (feature_field.h)
};

struct TileFeatures {
  std::vector<std::pair<int, int>> segments;  // point indices: outlines inside the tile or on its border
  std::vector<int> border_points;             // points on the tile's border, corners excluded
};

class FeatureGraph {
 public:
  // Heights from `terrain` with the field laid over it; without terrain (a check of the
  // outlines alone) every height is 0.
  static Result<FeatureGraph> make(const FeatureField& field, const SampleGrid* terrain, const GridPlacement& placement,
                                   const FeatureLattice& lattice);

  // Null when no outline reaches finest tile (x, y).
  const TileFeatures* tile(std::int64_t x, std::int64_t y) const;
  const std::vector<GraphPoint>& points() const { return points_; }
  std::size_t segment_count() const { return segment_count_; }

 private:
  std::vector<GraphPoint> points_;
  std::unordered_map<std::uint64_t, TileFeatures> tiles_;
  std::size_t segment_count_ = 0;
};

}  // namespace fvss::pipeline
