#include "pipeline/mesh/greedy_mesher.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numeric>

#include "pipeline/mesh/plane.h"
#include "pipeline/mesh/row_scan.h"

namespace fvss::pipeline::mesh {
namespace {

std::int32_t cells_per_side(const Candidates& c) { return c.size / c.stride; }

}  // namespace

double quantise_height(double z_m, double step_m) { return std::nearbyint(z_m / step_m) * step_m; }

GreedyMesher::GreedyMesher(Candidates candidates, const BorderVertices& border, double height_step_m)
    : c_(std::move(candidates)),
      step_m_(height_step_m),
      tin_(c_.size, quantise_height(c_.post(0, 0), height_step_m),
           quantise_height(c_.post(cells_per_side(c_), 0), height_step_m),
           quantise_height(c_.post(cells_per_side(c_), cells_per_side(c_)), height_step_m),
           quantise_height(c_.post(0, cells_per_side(c_)), height_step_m)) {
  assert(std::has_single_bit(static_cast<std::uint32_t>(c_.stride)) && c_.size % c_.stride == 0);
  auto insert = [&](const Sample& s) { tin_.insert_on_boundary({s.u, s.v, z_q(s.z)}); };
  for (const Sample& s : border.south) insert(s);
  for (const Sample& s : border.east) insert(s);
  for (const Sample& s : border.north) insert(s);
  for (const Sample& s : border.west) insert(s);
  tin_.take_changed();
  add_extras({});
}

void GreedyMesher::add_extras(const std::vector<Sample>& extras, const std::vector<int>& containing) {
  for (const Sample& s : extras)
    if (s.u > 0 && s.v > 0 && s.u < c_.size && s.v < c_.size) extras_.push_back(s);
  rebuild_extra_index();
  rescan(containing);
}

void GreedyMesher::add_extras(const std::vector<Sample>& extras) {
  std::vector<int> all(static_cast<std::size_t>(tin_.triangle_count()));
  std::iota(all.begin(), all.end(), 0);
  add_extras(extras, all);
}

// A stable counting sort by cell: linear, and the order within a cell (which decides ties in
// scan) is the order of addition, itself deterministic.
void GreedyMesher::rebuild_extra_index() {
  const std::int32_t cells = cells_per_side(c_);
  auto cell = [&](const Sample& s) {
    return static_cast<std::size_t>(std::min(s.v / c_.stride, cells - 1)) * static_cast<std::size_t>(cells) +
           static_cast<std::size_t>(std::min(s.u / c_.stride, cells - 1));
  };
  cell_start_.assign(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells) + 1, 0);
  for (const Sample& s : extras_) ++cell_start_[cell(s) + 1];
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  std::vector<Sample> sorted(extras_.size());
  for (const Sample& s : extras_) sorted[fill[cell(s)]++] = s;
  extras_.swap(sorted);
}

// The candidate of triangle t farthest from its plane: the posts on its rows, then the extras
// of the cells its bounding box meets. Ties keep the first found, so the choice is deterministic.
GreedyMesher::Worst GreedyMesher::scan(int t) const {
  const TinPoint &a = tin_.corner(t, 0), &b = tin_.corner(t, 1), &c = tin_.corner(t, 2);
  const Plane plane = plane_through(a, b, c);
  Worst worst;
  auto consider = [&](const Sample& x) {
    const double e = std::abs(static_cast<double>(x.z) - plane.at_offset(x.u, x.v, x.du, x.dv));
    if (e > worst.error) worst = {e, x};
  };
  // A source sample on a vertex's lattice point is that vertex's business already: it cannot be
  // inserted again (a post or lattice sample there has only its quantisation error left).
  auto taken = [&](const Sample& x) {
    return (x.du != 0 || x.dv != 0) &&
           ((x.u == a.u && x.v == a.v) || (x.u == b.u && x.v == b.v) || (x.u == c.u && x.v == c.v));
  };
  const std::int32_t s = c_.stride, last = c_.size - 1;
  const int shift = std::countr_zero(static_cast<std::uint32_t>(s));
  const std::size_t pitch = static_cast<std::size_t>(c_.size / s + 1);
  // Post rows only (v a multiple of the stride), strictly inside the tile. Rows keep only
  // their largest error; the sample is located once, in the first row that has the largest.
  struct {
    std::int64_t row = -1, i_lo = 0;
    double base = 0;
  } best;
  for_each_row(a, b, c, 1, last, [&](std::int64_t row, std::int64_t lo, std::int64_t hi) {
    const std::int64_t i_lo = (std::max<std::int64_t>(lo, 1) + s - 1) >> shift, i_hi = std::min<std::int64_t>(hi, last) >> shift;
    if (i_lo > i_hi) return;
    const float* z = &c_.post_heights_m[static_cast<std::size_t>(row >> shift) * pitch + static_cast<std::size_t>(i_lo)];
    const double base = plane.row_base(row);
    const double e = row_max_error(z, i_hi - i_lo + 1, i_lo, s, base, plane.dz_du, worst.error);
    if (!(e > worst.error)) return;
    worst.error = e;
    best = {row, i_lo, base};
  }, s);
  if (best.row >= 0) {
    const float* z = &c_.post_heights_m[static_cast<std::size_t>(best.row >> shift) * pitch + static_cast<std::size_t>(best.i_lo)];
    const std::int64_t k = first_with_error(z, best.i_lo, s, best.base, plane.dz_du, worst.error);
    worst.at = {static_cast<std::int32_t>((best.i_lo + k) * s), static_cast<std::int32_t>(best.row), z[k]};
  }
  if (extras_.empty()) return worst;
  const std::int32_t cells = cells_per_side(c_);
  const std::int32_t cu0 = std::min({a.u, b.u, c.u}) / s, cu1 = std::min(std::max({a.u, b.u, c.u}) / s, cells - 1);
  const std::int32_t cv0 = std::min({a.v, b.v, c.v}) / s, cv1 = std::min(std::max({a.v, b.v, c.v}) / s, cells - 1);
  // Extras are sorted by cell, row-major: those of cells cu0..cu1 of a row are one run.
  for (std::int32_t cv = cv0; cv <= cv1; ++cv) {
    const std::uint32_t end = cell_start_[static_cast<std::size_t>(cv) * cells + cu1 + 1];
    for (std::uint32_t x = cell_start_[static_cast<std::size_t>(cv) * cells + cu0]; x < end; ++x) {
      const Sample& e = extras_[x];
      const TinPoint p{e.u, e.v, 0};
      if (orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0 && !taken(e)) consider(e);
    }
  }
  return worst;
}

void GreedyMesher::rescan(const std::vector<int>& triangles) {
  worst_.resize(static_cast<std::size_t>(tin_.triangle_count()));
  stamp_.resize(static_cast<std::size_t>(tin_.triangle_count()), 0);
  for (int t : triangles) {
    worst_[t] = scan(t);
    stamp_[t] = ++last_stamp_;
    if (worst_[t].error >= 0) queue_.push({worst_[t].error, t, stamp_[t]});
  }
}

int GreedyMesher::refine(double budget_m) {
  int inserted = 0;
  while (!queue_.empty()) {
    const QueueEntry top = queue_.top();
    if (top.stamp != stamp_[top.triangle]) {
      queue_.pop();
      continue;
    }
    if (top.error <= budget_m) break;  // the largest error left is within budget
    queue_.pop();
    const Sample& s = worst_[top.triangle].at;
    tin_.insert_in_triangle(top.triangle, {s.u, s.v, z_q(s.z)});
    ++inserted;
    rescan(tin_.take_changed());
  }
  return inserted;
}

void GreedyMesher::replace_tin(DelaunayTin tin) {
  tin_ = std::move(tin);
  tin_.take_changed();
  queue_ = {};
  std::vector<int> all(static_cast<std::size_t>(tin_.triangle_count()));
  std::iota(all.begin(), all.end(), 0);
  rescan(all);
}

bool GreedyMesher::insert_now(const Sample& s) {
  const TinPoint p{s.u, s.v, z_q(s.z)};
  for (int t = 0; t < tin_.triangle_count(); ++t) {
    const TinPoint &a = tin_.corner(t, 0), &b = tin_.corner(t, 1), &c = tin_.corner(t, 2);
    if (orient(a, b, p) < 0 || orient(b, c, p) < 0 || orient(c, a, p) < 0) continue;
    for (const TinPoint* q : {&a, &b, &c})
      if (q->u == p.u && q->v == p.v) return false;
    tin_.insert_in_triangle(t, p);
    rescan(tin_.take_changed());
    return true;
  }
  return false;
}

}  // namespace fvss::pipeline::mesh
