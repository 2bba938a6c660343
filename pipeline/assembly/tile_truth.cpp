#include "pipeline/assembly/tile_truth.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "pipeline/mesh/plane.h"

namespace fvss::pipeline {

// The triangles of a mesh by square buckets of the tile, to find the one holding a point that
// lies anywhere (off the lattice). About two triangles a bucket.
class TileTruth::TriangleGrid {
 public:
  TriangleGrid(const mesh::DelaunayTin& tin, std::int32_t size) : tin_(tin) {
    const int count = tin.triangle_count();
    buckets_ = std::clamp(static_cast<int>(std::sqrt(count / 2.0)), 1, 1024);
    per_unit_ = buckets_ / static_cast<double>(size);
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(buckets_) * buckets_ + 1, 0);
    auto each_bucket = [&](int t, auto&& fn) {
      const mesh::TinPoint &a = tin.corner(t, 0), &b = tin.corner(t, 1), &c = tin.corner(t, 2);
      const int i0 = index(std::min({a.u, b.u, c.u})), i1 = index(std::max({a.u, b.u, c.u}));
      const int j0 = index(std::min({a.v, b.v, c.v})), j1 = index(std::max({a.v, b.v, c.v}));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) fn(static_cast<std::size_t>(j) * buckets_ + i);
    };
    for (int t = 0; t < count; ++t) each_bucket(t, [&](std::size_t b) { ++counts[b + 1]; });
    for (std::size_t b = 1; b < counts.size(); ++b) counts[b] += counts[b - 1];
    start_ = counts;
    ids_.resize(counts.back());
    for (int t = 0; t < count; ++t) each_bucket(t, [&](std::size_t b) { ids_[counts[b]++] = static_cast<std::uint32_t>(t); });
  }

  // Every triangle whose bounding box may meet the rectangle (some more than once).
  template <class Fn>
  void for_each_near(double u0, double v0, double u1, double v1, Fn&& fn) const {
    for (int j = index(v0); j <= index(v1); ++j)
      for (int i = index(u0); i <= index(u1); ++i) {
        const std::size_t b = static_cast<std::size_t>(j) * buckets_ + i;
        for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) fn(static_cast<int>(ids_[k]));
      }
  }

  // The triangle holding (u, v) (lattice units): the first found that holds it up to rounding,
  // else the one it lies least outside (rounding at an edge).
  int locate(double u, double v) const {
    const std::size_t b = static_cast<std::size_t>(index(v)) * buckets_ + index(u);
    int best = -1;
    double best_outside = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
      const int t = static_cast<int>(ids_[k]);
      double side[3];
      for (int e = 0; e < 3; ++e) {
        const mesh::TinPoint &p = tin_.corner(t, e), &q = tin_.corner(t, (e + 1) % 3);
        side[e] = (q.u - p.u) * (v - p.v) - (q.v - p.v) * (u - p.u);  // >= 0: inside this edge
      }
      if (side[0] >= 0 && side[1] >= 0 && side[2] >= 0) return t;
    }
    // On no triangle (rounding at an edge): the one it lies least outside, in lattice units.
    for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
      const int t = static_cast<int>(ids_[k]);
      double outside = 0;
      for (int e = 0; e < 3; ++e) {
        const mesh::TinPoint &p = tin_.corner(t, e), &q = tin_.corner(t, (e + 1) % 3);
        const double side = (q.u - p.u) * (v - p.v) - (q.v - p.v) * (u - p.u);
        if (side < 0) outside = std::max(outside, -side / std::hypot(q.u - p.u, q.v - p.v));
      }
      if (outside < best_outside) {
        best_outside = outside;
        best = t;
      }
    }
    return best;
  }

 private:
  int index(double x) const { return std::clamp(static_cast<int>(x * per_unit_), 0, buckets_ - 1); }

  const mesh::DelaunayTin& tin_;
  int buckets_ = 1;
  double per_unit_ = 1;
  std::vector<std::uint32_t> start_, ids_;
};

namespace {

// The largest |a(u, v) - b(u, v)| over the closed rectangle, where a is the mesh's surface and b
// a plane: on each triangle the difference is linear, so its extremes over the rectangle are at
// the corners of the triangle clipped to it.
struct Rect {
  double u0, v0, u1, v1;
};

double max_distance_to_plane(const mesh::DelaunayTin& tin, const TileTruth::TriangleGrid& grid,
                             const std::vector<mesh::Plane>& planes, const Rect& r,
                             const std::function<double(double, double)>& plane) {
  double worst = -1;
  struct P {
    double u, v;
  };
  grid.for_each_near(r.u0, r.v0, r.u1, r.v1, [&](int t) {
    P poly[12], next[12];
    int n = 3;
    for (int k = 0; k < 3; ++k) poly[k] = {static_cast<double>(tin.corner(t, k).u), static_cast<double>(tin.corner(t, k).v)};
    // Sutherland-Hodgman against u >= u0, u <= u1, v >= v0, v <= v1.
    for (int side = 0; side < 4 && n > 0; ++side) {
      const auto inside = [&](const P& p) {
        return side == 0 ? p.u >= r.u0 : side == 1 ? p.u <= r.u1 : side == 2 ? p.v >= r.v0 : p.v <= r.v1;
      };
      const auto cross = [&](const P& a, const P& b) {
        const double edge = side == 0 ? r.u0 : side == 1 ? r.u1 : side == 2 ? r.v0 : r.v1;
        const double f = side < 2 ? (edge - a.u) / (b.u - a.u) : (edge - a.v) / (b.v - a.v);
        return side < 2 ? P{edge, a.v + f * (b.v - a.v)} : P{a.u + f * (b.u - a.u), edge};
      };
      int m = 0;
      for (int k = 0; k < n; ++k) {
        const P &a = poly[k], &b = poly[(k + 1) % n];
        if (inside(a)) next[m++] = a;
        if (inside(a) != inside(b)) next[m++] = cross(a, b);
      }
      std::copy(next, next + m, poly);
      n = m;
    }
    const mesh::Plane& f = planes[static_cast<std::size_t>(t)];
    for (int k = 0; k < n; ++k) {
      const double z = f.z0 + f.dz_du * (poly[k].u - f.u0) + f.dz_dv * (poly[k].v - f.v0);
      worst = std::max(worst, std::abs(z - plane(poly[k].u, poly[k].v)));
    }
  });
  return worst;  // -1: no triangle met it (outside the mesh)
}

}  // namespace

TileTruth::TileTruth(const truth::SourceCache& cache, const QuadtreePlan& plan, const formats::TileKey& key,
                     const FeatureField* features)
    : cache_(cache),
      key_(key),
      unit_(plan.vertex_units),
      size_(static_cast<std::int32_t>(plan.tile_units(key.level))),
      origin_x_m_(plan.tile_origin_x_m(key)),
      origin_y_m_(plan.tile_origin_y_m(key)),
      size_m_(plan.tile_size_m(key.level)),
      unit_m_(plan.vertex_unit_m()),
      plan_x_m_(plan.origin_x_m),
      plan_y_m_(plan.origin_y_m),
      first_u_(plan.first_column(key) * plan.vertex_units),
      first_v_(plan.first_row(key) * plan.vertex_units),
      coarse_(key.level < plan.finest_level),
      first_block_x_(plan.first_column(key) / truth::kBlockPosts),
      first_block_y_(plan.first_row(key) / truth::kBlockPosts),
      blocks_per_side_(plan.tile_samples(key.level) / truth::kBlockPosts) {
  if (!features) return;
  const double margin = kHeldMarginUnits * unit_m_;
  const FrameBox box{origin_x_m_ - margin, origin_y_m_ - margin, origin_x_m_ + size_m_ + margin, origin_y_m_ + size_m_ + margin};
  if (!features->features_meeting(box).empty()) features_ = features;
}

truth::SourceCache::Chunk TileTruth::outside_features(const truth::SourceCache::Chunk& chunk) const {
  if (!features_) return chunk;
  return [this, chunk](std::span<const truth::SourcePoint> points) -> Status {
    std::vector<truth::SourcePoint> kept;
    kept.reserve(points.size());
    for (const truth::SourcePoint& p : points)
      if (!features_->reaches({p.x_m, p.y_m})) kept.push_back(p);
    return chunk(kept);
  };
}

// A block's bound: the largest distance of the mesh from the block's plane over its square,
// plus the plane's residual. NaN where there is nothing to prove (no samples, or a cell that
// did not change); infinite where no triangle meets the square (it cannot be proven).
std::vector<double> TileTruth::block_bounds(const mesh::DelaunayTin& tin, const TriangleGrid& grid,
                                            const std::vector<mesh::Plane>& planes, const std::vector<char>& dirty) const {
  const std::size_t n = static_cast<std::size_t>(blocks_per_side_) * static_cast<std::size_t>(blocks_per_side_);
  std::vector<double> bound(n, std::nan(""));
  const double block_units = static_cast<double>(truth::kBlockPosts) * unit_;
  const double per_unit = kCells / static_cast<double>(size_);
  const std::int64_t columns = cache_.block_columns();
  for (std::int64_t j = 0; j < blocks_per_side_; ++j)
    for (std::int64_t i = 0; i < blocks_per_side_; ++i) {
      const std::int64_t bx = first_block_x_ + i, by = first_block_y_ + j;
      if (bx >= columns || by >= cache_.block_rows()) continue;  // past the grid's edge
      const truth::SampleBlock& b = cache_.block(bx + by * columns);
      if (b.samples == 0) continue;
      const Rect r{static_cast<double>(i) * block_units, static_cast<double>(j) * block_units,
                   static_cast<double>(i + 1) * block_units, static_cast<double>(j + 1) * block_units};
      // A block inside one cell (coarse tiles' cells are at least a block): measured only when dirty.
      const int ci = std::clamp(static_cast<int>((r.u0 + r.u1) / 2 * per_unit), 0, kCells - 1);
      const int cj = std::clamp(static_cast<int>((r.v0 + r.v1) / 2 * per_unit), 0, kCells - 1);
      if (!dirty[static_cast<std::size_t>(cj) * kCells + ci]) continue;
      const double uc = (r.u0 + r.u1) / 2, vc = (r.v0 + r.v1) / 2;
      const double d = max_distance_to_plane(tin, grid, planes, r, [&](double u, double v) {
        return b.z_m + b.dz_dx * (u - uc) * unit_m_ + b.dz_dy * (v - vc) * unit_m_;
      });
      bound[static_cast<std::size_t>(j * blocks_per_side_ + i)] = d >= 0 ? d + b.residual_m : std::numeric_limits<double>::infinity();
    }
  return bound;
}

// The finest tiles' samples are read once (with the edge margin) and held: their builds read
// them for the candidates, the edges and every measuring pass.
Status TileTruth::each_sample(const truth::SourceCache::Chunk& chunk, double margin_m,
                              const truth::SourceCache::TileFilter& wanted) const {
  if (coarse_) return cache_.for_each_in_tile(key_, outside_features(chunk), margin_m, wanted);
  if (!held_) {
    std::vector<truth::SourcePoint> all;
    Status read = cache_.for_each_in_tile(key_, outside_features([&](std::span<const truth::SourcePoint> points) -> Status {
      all.insert(all.end(), points.begin(), points.end());
      return Ok{};
    }), kHeldMarginUnits * unit_m_);
    if (!read) return read;
    held_ = std::move(all);
  }
  if (margin_m >= kHeldMarginUnits * unit_m_) return chunk(*held_);
  // As for_each_in_tile's square (the held samples are already within the data box).
  const truth::FrameRect square{origin_x_m_ - margin_m, origin_y_m_ - margin_m, origin_x_m_ + size_m_ + margin_m,
                                origin_y_m_ + size_m_ + margin_m};
  std::vector<truth::SourcePoint> in;
  for (const truth::SourcePoint& p : *held_)
    if (square.contains(p.x_m, p.y_m)) in.push_back(p);
  return chunk(in);
}

Result<std::array<std::vector<mesh::BorderPoint>, 4>> TileTruth::edge_samples() const {
  std::array<std::vector<mesh::BorderPoint>, 4> edges;  // south, east, north, west
  const double west = static_cast<double>(first_u_), east = static_cast<double>(first_u_ + size_);
  const double south = static_cast<double>(first_v_), north = static_cast<double>(first_v_ + size_);
  auto along = [&](double t_local, std::vector<mesh::BorderPoint>& edge, float z) {
    std::int32_t at = std::clamp(static_cast<std::int32_t>(std::lround(t_local)), 1, size_ - 1);
    if (at % unit_ == 0) at += at + 1 < size_ ? 1 : -1;  // off the posts
    edge.push_back({t_local, z, at});
  };
  // Only the finest tiles along the edges hold samples within a unit of them.
  const std::int64_t span = blocks_per_side_ / truth::kBlocksPerTile;
  const truth::SourceCache::TileFilter along_the_edges = [&](std::int64_t column, std::int64_t row) {
    const std::int64_t c = column - key_.x * span, r = row - key_.y * span;
    return c == 0 || r == 0 || c == span - 1 || r == span - 1;
  };
  Status read = each_sample([&](std::span<const truth::SourcePoint> points) -> Status {
    for (const truth::SourcePoint& p : points) {
      // Global lattice coordinates: the same doubles in every tile.
      const double gu = (p.x_m - plan_x_m_) / unit_m_, gv = (p.y_m - plan_y_m_) / unit_m_;
      const float z = static_cast<float>(p.z_m);
      // The nearest vertical and horizontal tile lines (multiples of the tile's own size are
      // lines of every finer level too); a sample within a unit of both joins the nearer.
      const double dv_line = std::min(std::abs(gu - west), std::abs(gu - east));
      const double dh_line = std::min(std::abs(gv - south), std::abs(gv - north));
      const bool on_vertical = dv_line < 1 && dv_line <= dh_line, on_horizontal = dh_line < 1 && dh_line < dv_line;
      if (on_vertical && gv >= south && gv <= north)
        along(gv - south, edges[std::abs(gu - west) < std::abs(gu - east) ? 3 : 1], z);
      else if (on_horizontal && gu >= west && gu <= east)
        along(gu - west, edges[std::abs(gv - south) < std::abs(gv - north) ? 0 : 2], z);
    }
    return Ok{};
  }, unit_m_, along_the_edges);
  if (!read) return read.take_error();
  return edges;
}

bool TileTruth::place(const truth::SourcePoint& p, mesh::Sample& s) const {
  const double u = (p.x_m - origin_x_m_) / unit_m_, v = (p.y_m - origin_y_m_) / unit_m_;
  const bool inside = u >= 1 && v >= 1 && u <= size_ - 1 && v <= size_ - 1;
  const std::int32_t lo = inside ? 1 : 0, hi = inside ? size_ - 1 : size_;
  s.u = std::clamp(static_cast<std::int32_t>(std::lround(u)), lo, hi);
  s.v = std::clamp(static_cast<std::int32_t>(std::lround(v)), lo, hi);
  if (inside && s.u % unit_ == 0 && s.v % unit_ == 0) s.u += s.u + 1 < size_ ? 1 : -1;  // off the posts' points
  s.z = static_cast<float>(p.z_m);
  s.du = static_cast<float>(u - s.u);
  s.dv = static_cast<float>(v - s.v);
  return inside;
}

Result<std::vector<mesh::Sample>> TileTruth::inside() const {
  std::vector<mesh::Sample> out;
  Status read = each_sample([&](std::span<const truth::SourcePoint> points) -> Status {
    mesh::Sample s;
    for (const truth::SourcePoint& p : points)
      if (place(p, s)) out.push_back(s);
    return Ok{};
  });
  if (!read) return read.take_error();
  return out;
}

// A cell of the tile whose triangles are all as in the last pass holds samples whose errors
// are as then: only the others are measured again (after the first pass, the rounds change a
// few triangles of a coarse tile's hundreds of thousands). Cells are compared by an
// order-independent hash of the corners of the triangles their squares meet.
Result<SourceSamplePass> TileTruth::measure(const mesh::DelaunayTin& tin, double budget_m) {
  const TriangleGrid grid(tin, size_);
  std::vector<mesh::Plane> planes(static_cast<std::size_t>(tin.triangle_count()));
  for (int t = 0; t < tin.triangle_count(); ++t) planes[t] = mesh::plane_through(tin.corner(t, 0), tin.corner(t, 1), tin.corner(t, 2));
  const std::size_t cells = static_cast<std::size_t>(kCells) * kCells;
  const double per_unit = kCells / static_cast<double>(size_);
  auto cell_of = [&](double x) { return std::clamp(static_cast<int>(x * per_unit), 0, kCells - 1); };
  std::vector<std::uint64_t> hash(cells, 0);
  for (int t = 0; t < tin.triangle_count(); ++t) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int k = 0; k < 3; ++k) {
      const mesh::TinPoint& q = tin.corner(t, k);
      std::uint64_t z;
      std::memcpy(&z, &q.z, sizeof z);
      const std::uint64_t x = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(q.u)) << 32 | static_cast<std::uint32_t>(q.v)) ^ z;
      h += (x ^ (x >> 31)) * 0xbf58476d1ce4e5b9ull;  // a sum over corners: the triangle's rotation does not matter
    }
    h ^= h >> 29;
    const mesh::TinPoint &a = tin.corner(t, 0), &b = tin.corner(t, 1), &c = tin.corner(t, 2);
    const int i0 = cell_of(std::min({a.u, b.u, c.u})), i1 = cell_of(std::max({a.u, b.u, c.u}));
    const int j0 = cell_of(std::min({a.v, b.v, c.v})), j1 = cell_of(std::max({a.v, b.v, c.v}));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) hash[static_cast<std::size_t>(j) * kCells + i] += h;
  }
  if (cells_.size() != cells) cells_.assign(cells, {});
  std::vector<char> dirty(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    dirty[k] = !cells_[k].measured || cells_[k].over || cells_[k].hash != hash[k];
    if (dirty[k]) cells_[k] = {true, false, hash[k], 0, 0, 0, 0, 0, {}};
  }
  SourceSamplePass pass;
  // Coarser tiles: blocks proven within budget are not measured sample by sample; their bound
  // stands for their samples' errors (an upper bound, recorded as such), and the finest tiles
  // whose blocks are all proven (or in unchanged cells) are not read.
  const std::vector<double> bound = coarse_ ? block_bounds(tin, grid, planes, dirty) : std::vector<double>{};
  const auto is_proven = [&](std::size_t k) { return bound[k] <= budget_m; };  // false for NaN and inf
  const auto needs_reading = [&](std::size_t k) { return !std::isnan(bound[k]) && !is_proven(k); };
  std::vector<char> wanted;  // per finest tile of this tile, row by row
  const std::int64_t finest_per_side = blocks_per_side_ / truth::kBlocksPerTile;
  if (coarse_) {
    wanted.assign(static_cast<std::size_t>(finest_per_side * finest_per_side), 0);
    const double block_units = static_cast<double>(truth::kBlockPosts) * unit_;
    for (std::int64_t j = 0; j < blocks_per_side_; ++j)
      for (std::int64_t i = 0; i < blocks_per_side_; ++i) {
        const std::size_t k = static_cast<std::size_t>(j * blocks_per_side_ + i);
        if (needs_reading(k))
          wanted[static_cast<std::size_t>((j / truth::kBlocksPerTile) * finest_per_side + i / truth::kBlocksPerTile)] = 1;
        if (!is_proven(k)) continue;
        const truth::SampleBlock& b = cache_.block(first_block_x_ + i + (first_block_y_ + j) * cache_.block_columns());
        CellState& cell = cells_[static_cast<std::size_t>(cell_of((static_cast<double>(j) + 0.5) * block_units)) * kCells +
                                 cell_of((static_cast<double>(i) + 0.5) * block_units)];
        cell.samples += b.samples;
        cell.proven_samples += b.samples;
        cell.max_m = std::max(cell.max_m, bound[k]);
      }
  }
  const auto block_proven = [&](const truth::SourcePoint& p) {
    if (bound.empty()) return false;
    const std::int64_t b = cache_.block_of(p.x_m, p.y_m);
    const std::int64_t i = b % cache_.block_columns() - first_block_x_, j = b / cache_.block_columns() - first_block_y_;
    if (i < 0 || j < 0 || i >= blocks_per_side_ || j >= blocks_per_side_) return false;  // a neighbour's
    return is_proven(static_cast<std::size_t>(j * blocks_per_side_ + i));
  };
  const std::int64_t first_column = key_.x * finest_per_side, first_row = key_.y * finest_per_side;
  const truth::SourceCache::TileFilter read_only = [&](std::int64_t column, std::int64_t row) {
    return wanted[static_cast<std::size_t>((row - first_row) * finest_per_side + (column - first_column))] != 0;
  };
  Status read = each_sample([&](std::span<const truth::SourcePoint> points) -> Status {
    mesh::Sample s;
    for (const truth::SourcePoint& p : points) {
      const bool inside = place(p, s);
      const double u = s.u + static_cast<double>(s.du), v = s.v + static_cast<double>(s.dv);
      CellState& cell = cells_[static_cast<std::size_t>(cell_of(v)) * kCells + cell_of(u)];
      if (!dirty[static_cast<std::size_t>(&cell - cells_.data())] || block_proven(p)) continue;
      const int t = grid.locate(u, v);
      if (t < 0) return Error{"internal: a source sample lies on no triangle of its tile"};
      const double e = std::abs(p.z_m - planes[t].at_offset(s.u, s.v, s.du, s.dv));
      if (!inside) {
        ++cell.border_samples;
        if (e > cell.border_max_m) {
          cell.border_max_m = e;
          cell.border_worst = p;
        }
        if (e > budget_m) {
          cell.over = true;
          pass.border_over.push_back(s);
        }
        continue;
      }
      ++cell.samples;
      cell.max_m = std::max(cell.max_m, e);
      if (e > budget_m) {
        cell.over = true;
        pass.over.push_back(s);
        pass.over_triangle.push_back(t);
        pass.over_error_m.push_back(e);
      }
    }
    return Ok{};
  }, 0, coarse_ ? read_only : truth::SourceCache::TileFilter{});
  if (!read) return read.take_error();
  for (const CellState& c : cells_) {
    pass.samples += c.samples;
    pass.proven_samples += c.proven_samples;
    pass.border_samples += c.border_samples;
    pass.max_error_m = std::max(pass.max_error_m, c.max_m);
    if (c.border_max_m > pass.border_max_error_m) {
      pass.border_max_error_m = c.border_max_m;
      pass.border_worst = c.border_worst;
    }
  }
  return pass;
}

}  // namespace fvss::pipeline
