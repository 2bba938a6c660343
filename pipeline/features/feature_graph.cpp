#include "pipeline/features/feature_graph.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Snap_rounding_2.h>
#include <CGAL/Snap_rounding_traits_2.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <string>

#include "pipeline/features/feature_groups.h"

namespace fvss::pipeline {
namespace {

// Exact constructions, evaluated lazily behind interval filters: the crossings exact, and
// fast where the intervals decide.
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Number = Kernel::FT;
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

// Lattice units between features' boxes below which they are snap-rounded together: snapping
// moves a point by half a unit, iterated snap rounding reroutes through hot pixels a unit away.
constexpr double kGroupMargin = 4;

struct Box {
  double u0, v0, u1, v1;
  void add(double u, double v) {
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u);
    v1 = std::max(v1, v);
  }
};

void add_ring(const std::vector<formats::FramePoint>& pts, bool closed, const FeatureLattice& l, std::list<Segment>& out) {
  for (std::size_t i = 1; i < pts.size(); ++i) out.emplace_back(lattice_point(pts[i - 1], l), lattice_point(pts[i], l));
  if (closed && pts.size() >= 3) out.emplace_back(lattice_point(pts.back(), l), lattice_point(pts.front(), l));
}

}  // namespace

Result<FeatureGraph> FeatureGraph::make(const FeatureField& field, const SampleGrid* terrain,
                                        const GridPlacement& placement, const FeatureLattice& lattice) {
  // Each feature's segments and box, in snap rounding's coordinates.
  std::vector<std::vector<Segment>> outlines;
  std::vector<Box> boxes;
  for (const Feature& f : field.features()) {
    std::list<Segment> mine;
    for (const Ring& r : f.polygon) add_ring(r, true, lattice, mine);
    if (f.kind == FeatureClass::kShore) add_ring(f.line, false, lattice, mine);
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Segment& sg : mine)
      for (const auto& p : {sg.source(), sg.target()}) b.add(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    outlines.emplace_back(mine.begin(), mine.end());
    boxes.push_back(b);
  }
  FeatureGraph graph;
  std::map<std::pair<std::int64_t, std::int64_t>, int> index;
  std::set<std::pair<int, int>> segments;
  auto point = [&](const std::pair<std::int64_t, std::int64_t>& key) -> Result<int> {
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
  const std::int64_t T = lattice.tile_units;
  // Snap rounding is run per group of features whose boxes come within kGroupMargin of each
  // other: groups so apart share no hot pixel, so their outputs never cross, and the cost stays
  // that of the largest group instead of growing with every feature of the database.
  std::vector<FrameBox> group_boxes;  // in lattice units
  for (const Box& b : boxes) group_boxes.push_back({b.u0, b.v0, b.u1, b.v1});
  const std::vector<std::vector<int>> groups = groups_of(group_boxes, kGroupMargin);
  // Each group's rounded outline polylines, in lattice points: rounded on every core, then taken
  // into the graph in group order, so the graph is the same whatever the thread count.
  using LatticeLine = std::vector<std::pair<std::int64_t, std::int64_t>>;
  std::vector<std::vector<LatticeLine>> rounded(groups.size());
  auto round_group = [&](std::size_t g) {
    const std::vector<int>& group = groups[g];
    std::list<Segment> input;
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k : group) {
      input.insert(input.end(), outlines[static_cast<std::size_t>(k)].begin(), outlines[static_cast<std::size_t>(k)].end());
      b.add(boxes[static_cast<std::size_t>(k)].u0, boxes[static_cast<std::size_t>(k)].v0);
      b.add(boxes[static_cast<std::size_t>(k)].u1, boxes[static_cast<std::size_t>(k)].v1);
    }
    const std::size_t outline_segments = input.size();
    // The finest tiles' border lines across the group's box (and a margin): a line along which
    // an outline is cut must be in the same rounding as the outline.
    const double m = kGroupMargin;
    auto line_at = [](double a, double b0, double b1, bool vertical) {
      return vertical ? Segment(Kernel::Point_2(Number(a), Number(b0)), Kernel::Point_2(Number(a), Number(b1)))
                      : Segment(Kernel::Point_2(Number(b0), Number(a)), Kernel::Point_2(Number(b1), Number(a)));
    };
    for (std::int64_t x = std::max<std::int64_t>(0, ceil_div(static_cast<std::int64_t>(std::floor(b.u0 - m)), T));
         x * T <= static_cast<std::int64_t>(std::ceil(b.u1 + m)) && x <= lattice.tiles_x; ++x)
      input.push_back(line_at(static_cast<double>(x * T) + 0.5, b.v0 - m, b.v1 + m, true));
    for (std::int64_t y = std::max<std::int64_t>(0, ceil_div(static_cast<std::int64_t>(std::floor(b.v0 - m)), T));
         y * T <= static_cast<std::int64_t>(std::ceil(b.v1 + m)) && y <= lattice.tiles_y; ++y)
      input.push_back(line_at(static_cast<double>(y * T) + 0.5, b.u0 - m, b.u1 + m, false));
    std::list<Polyline> output;
    CGAL::snap_rounding_2<Traits, std::list<Segment>::const_iterator, std::list<Polyline>>(input.begin(), input.end(),
                                                                                           output, Number(1), true, true, 1);
    // The outlines' polylines come first, in input order; the border lines' are dropped.
    std::size_t k = 0;
    for (auto line = output.begin(); line != output.end() && k < outline_segments; ++line, ++k) {
      LatticeLine points;
      for (const auto& p : *line)
        points.push_back({std::llround(CGAL::to_double(p.x())), std::llround(CGAL::to_double(p.y()))});
      rounded[g].push_back(std::move(points));
    }
  };
  on_every_core(groups.size(), round_group);
  for (const auto& lines : rounded)
    for (const LatticeLine& line : lines) {
      int previous = -1;
      for (const auto& p : line) {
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
