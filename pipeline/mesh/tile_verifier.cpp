#include "pipeline/mesh/tile_verifier.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/mesh/row_scan.h"

namespace fvss::pipeline::mesh {
namespace {

constexpr std::int64_t kStripFloats = 1 << 18;  // 1 MiB of samples per read

// The u extent of the closed triangle over the rows y0..y1, rounded outward: the slab's part
// of a triangle is a convex polygon whose corners are the triangle's corners inside the slab
// and its edges' crossings of the slab's two lines.
// Corners in samples (lattice coordinates over the unit: exact, the unit is a power of two).
struct Corner {
  double u = 0, v = 0;
};

void band_extent(const Corner p[3], std::int64_t y0, std::int64_t y1, std::int64_t& u_lo, std::int64_t& u_hi) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 3; ++k) {
    const Corner &a = p[k], &b = p[(k + 1) % 3];
    if (a.v >= static_cast<double>(y0) && a.v <= static_cast<double>(y1)) {
      lo = std::min(lo, a.u);
      hi = std::max(hi, a.u);
    }
    if (a.v == b.v) continue;
    for (const std::int64_t y : {y0, y1}) {
      const double yd = static_cast<double>(y);
      if ((yd - a.v) * (yd - b.v) > 0) continue;
      const double u = a.u + (b.u - a.u) * (yd - a.v) / (b.v - a.v);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
  }
  u_lo = static_cast<std::int64_t>(std::floor(lo));
  u_hi = static_cast<std::int64_t>(std::ceil(hi));
}

}  // namespace

TileVerifier::TileVerifier(const SampleGrid& grid, const TileSamples& tile, const CellDeviations& cells,
                           BorderLines borders, const GreedyMesher& mesher)
    : grid_(grid), tile_(tile), cells_(cells), borders_(borders), mesher_(mesher) {
  for (const auto line : {borders.south_m, borders.east_m, borders.north_m, borders.west_m})
    for (const float z : line) height_scale_m_ = std::max<double>(height_scale_m_, std::abs(z));
  for (const float z : mesher.candidates().post_heights_m) height_scale_m_ = std::max<double>(height_scale_m_, std::abs(z));
  double deviation = 0;
  for (const double d : cells.above_m) deviation = std::max(deviation, d);
  for (const double d : cells.below_m) deviation = std::max(deviation, d);
  height_scale_m_ += deviation;
}

// Covers the rounding of the bound's and of the measurement's arithmetic (a few ulps of the
// magnitudes involved: heights and plane terms up to the slopes times the tile's size), many
// times over; nanometres on real terrain.
double TileVerifier::margin_m(const Plane& p) const {
  const double magnitude = std::abs(p.z0) + (std::abs(p.dz_du) + std::abs(p.dz_dv)) * 2.0 * tile_.size + height_scale_m_;
  return 1e-9 + 1e-12 * magnitude;
}

// Every cell that triangle t meets gets its bound; keep(bound) says whether to measure it.
// Measured cells go to `runs`, consecutive ones of a band as one run.
template <class Keep>
void TileVerifier::collect_cells(int t, Keep&& keep, std::vector<Run>& runs) {
  if (cells_.cells == 0) return;
  const DelaunayTin& tin = mesher_.tin();
  const double unit = tile_.unit;
  Corner p[3];
  for (int k = 0; k < 3; ++k) p[k] = {tin.corner(t, k).u / unit, tin.corner(t, k).v / unit};
  const Plane& plane = planes_[static_cast<std::size_t>(t)];
  const double margin = margin_m(plane);
  const std::int32_t s = cells_.stride, last = tile_.size - 1;
  const Candidates& posts = mesher_.candidates();
  auto up = [](double x) { return static_cast<std::int64_t>(std::ceil(x)); };
  auto down = [](double x) { return static_cast<std::int64_t>(std::floor(x)); };
  const std::int64_t vmin = std::max<std::int64_t>(up(std::min({p[0].v, p[1].v, p[2].v})), 1);
  const std::int64_t vmax = std::min<std::int64_t>(down(std::max({p[0].v, p[1].v, p[2].v})), last);
  const std::int64_t umin = std::max<std::int64_t>(up(std::min({p[0].u, p[1].u, p[2].u})), 1);
  const std::int64_t umax = std::min<std::int64_t>(down(std::max({p[0].u, p[1].u, p[2].u})), last);
  for (std::int64_t cj = vmin / s; cj <= vmax / s; ++cj) {
    std::int64_t u_lo = 0, u_hi = 0;
    band_extent(p, std::max(vmin, cj * s), std::min(vmax, cj * s + s - 1), u_lo, u_hi);
    const std::int64_t c0 = std::max(u_lo, umin) / s, c1 = std::min(u_hi, umax) / s;
    const double base0 = plane.row_base(cj * s), base1 = plane.row_base(cj * s + s);
    const auto j = static_cast<std::int32_t>(cj);
    auto d_at = [&](std::int64_t ci, double base, std::int32_t row) {
      return static_cast<double>(posts.post(static_cast<std::int32_t>(ci), row)) - plane.at_row(base, ci * s);
    };
    double d0 = d_at(c0, base0, j), d1 = d_at(c0, base1, j + 1);
    std::int64_t run_start = -1;
    for (std::int64_t ci = c0; ci <= c1; ++ci) {
      const double e0 = d_at(ci + 1, base0, j), e1 = d_at(ci + 1, base1, j + 1);
      const std::size_t k = static_cast<std::size_t>(cj * cells_.cells + ci);
      const double bound = std::max(cells_.above_m[k] + std::max({d0, d1, e0, e1}),
                                    cells_.below_m[k] - std::min({d0, d1, e0, e1})) + margin;
      d0 = e0;
      d1 = e1;
      const bool measure = keep(bound);
      if (measure && run_start < 0) run_start = ci;
      if (run_start >= 0 && (!measure || ci == c1)) {
        const std::int64_t run_end = measure ? ci : ci - 1;
        runs.push_back({j, t, static_cast<std::int32_t>(std::max<std::int64_t>(run_start * s, 1)),
                        static_cast<std::int32_t>(std::min<std::int64_t>(run_end * s + s - 1, last))});
        run_start = -1;
      }
    }
  }
}

// Measures the runs band by band, reading each band's rows once over the columns its runs need.
Status TileVerifier::measure_runs(std::vector<Run>& runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.band < b.band; });
  const DelaunayTin& tin = mesher_.tin();
  const std::int32_t s = cells_.stride, last = tile_.size - 1;
  SampleBlock block;
  for (std::size_t first = 0; first < runs.size();) {
    std::size_t end = first;
    std::int32_t u_min = runs[first].u_lo, u_max = runs[first].u_hi;
    while (end < runs.size() && runs[end].band == runs[first].band) {
      u_min = std::min(u_min, runs[end].u_lo);
      u_max = std::max(u_max, runs[end].u_hi);
      ++end;
    }
    const std::int32_t width = u_max - u_min + 1;
    const std::int32_t y_first = std::max(runs[first].band * s, 1), y_last = std::min(runs[first].band * s + s - 1, last);
    const std::int32_t chunk = static_cast<std::int32_t>(std::max<std::int64_t>(1, kStripFloats / width));
    for (std::int32_t y0 = y_first; y0 <= y_last; y0 += chunk) {
      const std::int32_t y1 = std::min(y_last, y0 + chunk - 1);
      block = {tile_.first_column + u_min, tile_.first_row + y0, width, y1 - y0 + 1, {}};
      if (Status st = grid_.read(block); !st) return st;
      for (std::size_t r = first; r < end; ++r) {
        const Run& run = runs[r];
        Record& rec = records_[static_cast<std::size_t>(run.triangle)];
        const Plane& plane = planes_[static_cast<std::size_t>(run.triangle)];
        for_each_sample_row(tin.corner(run.triangle, 0), tin.corner(run.triangle, 1), tin.corner(run.triangle, 2), y0, y1,
                            tile_.unit, [&](std::int64_t v, std::int64_t lo, std::int64_t hi) {
                       lo = std::max<std::int64_t>(lo, run.u_lo);
                       hi = std::min<std::int64_t>(hi, run.u_hi);
                       if (lo > hi) return;
                       const float* z = block.heights_m.data() + static_cast<std::size_t>(v - y0) * static_cast<std::size_t>(width) +
                                        static_cast<std::size_t>(lo - u_min);
                       samples_measured_ += static_cast<std::uint64_t>(hi - lo + 1);
                       const RowFarthest f = farthest_in_row(z, hi - lo + 1, lo, 1, plane.row_base(v), plane.dz_du, rec.exact_m);
                       if (f.index < 0) return;
                       rec.exact_m = f.error;
                       rec.worst = {static_cast<std::int32_t>((lo + f.index) * tile_.unit),
                                    static_cast<std::int32_t>(v * tile_.unit), z[f.index]};
                     });
      }
    }
    first = end;
  }
  return Ok{};
}

Result<std::vector<Violation>> TileVerifier::violators(double budget_m) {
  const DelaunayTin& tin = mesher_.tin();
  const std::size_t n = static_cast<std::size_t>(tin.triangle_count());
  records_.resize(n);
  planes_.resize(n);
  std::vector<int> fresh;
  std::vector<Run> runs;
  for (std::size_t t = 0; t < n; ++t) {
    Record& rec = records_[t];
    const int ti = static_cast<int>(t);
    if (rec.verified && rec.version == mesher_.version(ti)) continue;
    const GreedyMesher::Worst& w = mesher_.worst(ti);
    rec = {mesher_.version(ti), true, w.error, -1, w.at};
    planes_[t] = plane_in_samples(tin.corner(ti, 0), tin.corner(ti, 1), tin.corner(ti, 2), tile_.unit);
    fresh.push_back(ti);
    collect_cells(ti, [&](double bound) {
      if (bound > budget_m) return true;
      rec.skipped_bound_m = std::max(rec.skipped_bound_m, bound);
      return false;
    }, runs);
  }
  if (Status st = measure_runs(runs); !st) return st.take_error();
  std::vector<Violation> out;
  for (int t : fresh)
    if (records_[static_cast<std::size_t>(t)].exact_m > budget_m) out.push_back({t, records_[static_cast<std::size_t>(t)].worst});
  return out;
}

Result<double> TileVerifier::max_error(double budget_m) {
  double largest = border_error();
  for (const Record& rec : records_) largest = std::max(largest, rec.exact_m);
  // Cells left unmeasured whose bound exceeds the largest error found may hold a larger one.
  const double found = largest;
  std::vector<Run> runs;
  std::vector<int> reopened;
  for (std::size_t t = 0; t < records_.size(); ++t) {
    if (!(records_[t].skipped_bound_m > found)) continue;
    reopened.push_back(static_cast<int>(t));
    collect_cells(static_cast<int>(t), [&](double bound) { return bound > found && bound <= budget_m; }, runs);
  }
  if (Status st = measure_runs(runs); !st) return st.take_error();
  for (int t : reopened) largest = std::max(largest, records_[static_cast<std::size_t>(t)].exact_m);
  return largest;
}

// Border samples lie in a triangle only on its corners and on its edges along the border.
// Border vertices are posts, or source samples along the edge (whose error tile_truth.h
// measures); posts are lattice coordinates over the unit, in samples.
double TileVerifier::border_error() const {
  const DelaunayTin& tin = mesher_.tin();
  const std::int32_t size = tile_.size * tile_.unit, unit = tile_.unit;
  auto sample = [&](std::int32_t u, std::int32_t v) -> double {  // in samples
    if (v == 0) return borders_.south_m[static_cast<std::size_t>(u)];
    if (v == tile_.size) return borders_.north_m[static_cast<std::size_t>(u)];
    if (u == 0) return borders_.west_m[static_cast<std::size_t>(v)];
    return borders_.east_m[static_cast<std::size_t>(v)];
  };
  auto on_border = [&](const TinPoint& q) { return q.u == 0 || q.v == 0 || q.u == size || q.v == size; };
  double largest = -1;
  for (int t = 0; t < tin.triangle_count(); ++t) {
    const Plane& plane = planes_[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      const TinPoint &a = tin.corner(t, k), &b = tin.corner(t, (k + 1) % 3);
      if (!on_border(a)) continue;
      const bool post = a.u % unit == 0 && a.v % unit == 0;  // else a source sample (tile_truth.h measures it)
      if (post) largest = std::max(largest, std::abs(sample(a.u / unit, a.v / unit) - plane.at(a.u / unit, a.v / unit)));
      const bool along_u = a.v == b.v && (a.v == 0 || a.v == size), along_v = a.u == b.u && (a.u == 0 || a.u == size);
      if (!along_u && !along_v) continue;
      // The posts strictly between the edge's ends (which are posts or samples along it).
      const std::int32_t lo = along_u ? std::min(a.u, b.u) : std::min(a.v, b.v);
      const std::int32_t hi = along_u ? std::max(a.u, b.u) : std::max(a.v, b.v);
      for (std::int32_t x = lo / unit + 1; x * unit < hi; ++x) {
        const std::int32_t u = along_u ? x : a.u / unit, v = along_u ? a.v / unit : x;
        largest = std::max(largest, std::abs(sample(u, v) - plane.at(u, v)));
      }
    }
  }
  return largest;
}

}  // namespace fvss::pipeline::mesh
