#include "pipeline/features/feature_graph.h"

#include <CGAL/Cartesian.h>
#include <CGAL/MP_Float.h>
#include <CGAL/Quotient.h>
#include <CGAL/Snap_rounding_2.h>
#include <CGAL/Snap_rounding_traits_2.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <string>

namespace fvss::pipeline {
namespace {

using Number = CGAL::Quotient<CGAL::MP_Float>;  // exact: the predicates and the crossings
using Kernel = CGAL::Cartesian<Number>;
using Traits = CGAL::Snap_rounding_traits_2<Kernel>;
using Segment = Kernel::Segment_2;
using Polyline = std::list<Kernel::Point_2>;

std::uint64_t tile_index(std::int64_t x, std::int64_t y) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32 | static_cast<std::uint32_t>(y);
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Snap rounding's pixels are [k, k + 1) with int_output giving k: half a unit added first makes
// pixel k the lattice point nearest to its points.
Kernel::Point_2 lattice_point(const formats::FramePoint& p, const FeatureLattice& l) {
  return {Number((p.x_m - l.origin_x_m) / l.unit_m + 0.5), Number((p.y_m - l.origin_y_m) / l.unit_m + 0.5)};
}

void add_ring(const std::vector<formats::FramePoint>& pts, bool closed, const FeatureLattice& l, std::list<Segment>& out) {
  for (std::size_t i = 1; i < pts.size(); ++i) out.emplace_back(lattice_point(pts[i - 1], l), lattice_point(pts[i], l));
  if (closed && pts.size() >= 3) out.emplace_back(lattice_point(pts.back(), l), lattice_point(pts.front(), l));
}

}  // namespace

Result<FeatureGraph> FeatureGraph::make(const FeatureField& field, const SampleGrid* terrain,
                                        const GridPlacement& placement, const FeatureLattice& lattice) {
  std::list<Segment> input;
  double min_u = INFINITY, min_v = INFINITY, max_u = -INFINITY, max_v = -INFINITY;
  for (const Feature& f : field.features()) {
    for (const Ring& r : f.polygon) add_ring(r, true, lattice, input);
    if (f.kind == FeatureClass::kShore) add_ring(f.line, false, lattice, input);
  }
  const std::size_t outline_segments = input.size();
  for (const Segment& s : input)
    for (const auto& p : {s.source(), s.target()}) {
      min_u = std::min(min_u, CGAL::to_double(p.x()));
      max_u = std::max(max_u, CGAL::to_double(p.x()));
      min_v = std::min(min_v, CGAL::to_double(p.y()));
      max_v = std::max(max_v, CGAL::to_double(p.y()));
    }
  FeatureGraph graph;
  if (input.empty()) return graph;
  // The finest tiles' border lines across the outlines' extent, a tile beyond it each way.
  const std::int64_t T = lattice.tile_units;
  const std::int64_t x0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(min_u / T))),
                     x1 = std::min<std::int64_t>(lattice.tiles_x, static_cast<std::int64_t>(std::floor(max_u / T)) + 1);
  const std::int64_t y0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(min_v / T))),
                     y1 = std::min<std::int64_t>(lattice.tiles_y, static_cast<std::int64_t>(std::floor(max_v / T)) + 1);
  auto at = [](std::int64_t u, std::int64_t v) { return Kernel::Point_2(Number(u + 0.5), Number(v + 0.5)); };
  for (std::int64_t x = x0; x <= x1; ++x) input.emplace_back(at(x * T, y0 * T), at(x * T, y1 * T));
  for (std::int64_t y = y0; y <= y1; ++y) input.emplace_back(at(x0 * T, y * T), at(x1 * T, y * T));

  std::list<Polyline> output;
  CGAL::snap_rounding_2<Traits, std::list<Segment>::const_iterator, std::list<Polyline>>(input.begin(), input.end(),
                                                                                         output, Number(1), true, true, 1);
  // The outlines' polylines come first, in input order; the border lines' are dropped.
  std::map<std::pair<std::int64_t, std::int64_t>, int> index;
  std::set<std::pair<int, int>> segments;
  auto point = [&](const Kernel::Point_2& p) -> Result<int> {
    const double u = CGAL::to_double(p.x()), v = CGAL::to_double(p.y());
    const auto key = std::pair{static_cast<std::int64_t>(std::llround(u)), static_cast<std::int64_t>(std::llround(v))};
    auto [it, fresh] = index.try_emplace(key, static_cast<int>(graph.points_.size()));
    if (fresh) {
      const formats::FramePoint f{lattice.origin_x_m + static_cast<double>(key.first) * lattice.unit_m,
                                  lattice.origin_y_m + static_cast<double>(key.second) * lattice.unit_m};
      double z = 0;
      if (terrain) {
        auto terrain_m = terrain_height_m(*terrain, placement, f);
        if (!terrain_m) return terrain_m.take_error();
        z = field.height_m(f, *terrain_m);
      }
      graph.points_.push_back({key.first, key.second, z});
    }
    return it->second;
  };
  std::size_t k = 0;
  for (auto line = output.begin(); line != output.end() && k < outline_segments; ++line, ++k) {
    int previous = -1;
    for (const auto& p : *line) {
      auto id = point(p);
      if (!id) return id.take_error();
      if (previous >= 0 && previous != *id) segments.insert({std::min(previous, *id), std::max(previous, *id)});
      previous = *id;
    }
  }
  // Each segment to the finest tiles whose closed square holds it: one, or two along a border.
  for (const auto& [a, b] : segments) {
    const GraphPoint &p = graph.points_[static_cast<std::size_t>(a)], &q = graph.points_[static_cast<std::size_t>(b)];
    const std::int64_t lo_u = std::min(p.u, q.u), hi_u = std::max(p.u, q.u), lo_v = std::min(p.v, q.v), hi_v = std::max(p.v, q.v);
    for (std::int64_t y = std::max<std::int64_t>(0, ceil_div(hi_v, T) - 1); y <= std::min(floor_div(lo_v, T), lattice.tiles_y - 1); ++y)
      for (std::int64_t x = std::max<std::int64_t>(0, ceil_div(hi_u, T) - 1); x <= std::min(floor_div(lo_u, T), lattice.tiles_x - 1); ++x)
        graph.tiles_[tile_index(x, y)].segments.push_back({a, b});
  }
  graph.segment_count_ = segments.size();
  // Points on a border line: locked into the border polyline of every tile along it.
  for (std::size_t i = 0; i < graph.points_.size(); ++i) {
    const GraphPoint& p = graph.points_[i];
    const bool on_u = p.u % T == 0, on_v = p.v % T == 0;
    if (!on_u && !on_v) continue;
    if (on_u && on_v) continue;  // a tile corner: a vertex of every tile already
    for (std::int64_t y = floor_div(p.v - (on_v ? 1 : 0), T); y <= floor_div(p.v, T); ++y)
      for (std::int64_t x = floor_div(p.u - (on_u ? 1 : 0), T); x <= floor_div(p.u, T); ++x)
        if (x >= 0 && y >= 0 && x < lattice.tiles_x && y < lattice.tiles_y)
          graph.tiles_[tile_index(x, y)].border_points.push_back(static_cast<int>(i));
  }
  return graph;
}

const TileFeatures* FeatureGraph::tile(std::int64_t x, std::int64_t y) const {
  const auto it = tiles_.find(tile_index(x, y));
  return it == tiles_.end() ? nullptr : &it->second;
}

}  // namespace fvss::pipeline
