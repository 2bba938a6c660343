#include "pipeline/truth/source_error.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "pipeline/common/progress.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/truth/tile_surface.h"

namespace fvss::pipeline::truth {
namespace {

struct TileTruth {
  std::vector<float> errors_m;
  std::uint64_t voids = 0, unplaced = 0, over = 0, by_design = 0;
  double recorded_m = 0;
  double fill_deviation_m = 0;  // at the void positions, with TruthOptions::fill_at
  SampleMiss worst;
};

// The tile's square within the data box: beyond the box a tile that hangs over the data's
// edge holds the posts' clamped edge, not data, whatever samples a source has there.
FrameRect measured_area(const formats::Manifest& m, double x0, double y0, double size) {
  return {std::max(x0, m.data_min_x_m), std::max(y0, m.data_min_y_m), std::min(x0 + size, m.data_max_x_m),
          std::min(y0 + size, m.data_max_y_m)};
}

Result<TileTruth> measure_tile(const formats::Database& db, const formats::TileKey& key, const SourcePoints& points,
                               double limit_m, const TruthOptions& options) {
  auto tile = db.read_tile(key);
  if (!tile) return tile.take_error();
  const TileSurface surface(*tile);
  const double size = tile->size_m();
  auto in = points.in_rect(measured_area(db.manifest(), tile->origin_x_m, tile->origin_y_m, size));
  if (!in) return in.take_error();
  TileTruth t;
  t.recorded_m = tile->measured_error_m;
  t.voids = in->void_points.size();
  if (options.fill_at)
    for (const SourcePoint& p : in->void_points) {
      const auto z = surface.height_at(p.x_m, p.y_m);
      auto fill = options.fill_at(p.x_m, p.y_m);
      if (!fill) return fill.take_error();
      if (z) t.fill_deviation_m = std::max(t.fill_deviation_m, std::abs(*z - *fill));
    }
  t.worst.key = key;
  t.errors_m.reserve(in->points.size());
  for (const SourcePoint& p : in->points) {
    if (options.by_design && options.by_design(p.x_m, p.y_m)) {
      ++t.by_design;
      continue;
    }
    const auto z = surface.height_at(p.x_m, p.y_m);
    if (!z) {
      ++t.unplaced;
      continue;
    }
    const double e = std::abs(*z - p.z_m);
    t.errors_m.push_back(static_cast<float>(e));
    if (e > limit_m) ++t.over;
    if (e > t.worst.error_m) t.worst = {key, p, *z, e};
  }
  return t;
}

// A sample on the budget's edge is within it: the tile's heights are float32 in its header
// and the surface is interpolated in double, so a distance can exceed an exact budget by
// rounding: 2 ulps of float32 at the largest height, plus a micrometre (as db_check.cpp).
double measurement_tolerance_m(double largest_height_m) { return 1e-6 + std::ldexp(largest_height_m, -22); }

double quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

Result<TruthReport> measure_against_sources(const formats::Database& db, const SourcePoints& points,
                                            const TruthOptions& options) {
  auto plan = plan_from_manifest(db.manifest());
  if (!plan) return Error{"manifest.json: " + plan.error()};
  std::vector<std::vector<formats::TileKey>> keys(static_cast<std::size_t>(plan->level_count()));
  std::int64_t total = 0;
  for (int level = 0; level < plan->level_count(); ++level) {
    keys[static_cast<std::size_t>(level)] = plan->tiles_of_level(level);
    total += static_cast<std::int64_t>(keys[static_cast<std::size_t>(level)].size());
  }
  const formats::Manifest& m = db.manifest();
  const double tolerance = measurement_tolerance_m(std::max(std::abs(m.min_height_m), std::abs(m.max_height_m)));
  Progress progress("measuring against the source samples", "tiles", total, options.progress);
  std::atomic<std::int64_t> done{0};
  WorkerPool pool(options.threads);
  TruthReport report;
  for (int level = 0; level < plan->level_count(); ++level) {
    const auto& level_keys = keys[static_cast<std::size_t>(level)];
    const double budget = plan->error_budget_m(level);
    const double limit = budget + tolerance;
    std::vector<TileTruth> tiles(level_keys.size());
    Status ran = pool.run(static_cast<std::int64_t>(level_keys.size()), [&](std::int64_t k) -> Status {
      auto t = measure_tile(db, level_keys[static_cast<std::size_t>(k)], points, limit, options);
      if (!t) return Error{formats::tile_path(level_keys[static_cast<std::size_t>(k)]) + ": " + t.error()};
      tiles[static_cast<std::size_t>(k)] = std::move(*t);
      progress.update(++done);
      return Ok{};
    });
    if (!ran) return ran.take_error();
    LevelTruth l;
    l.level = level;
    l.budget_m = budget;
    l.tiles = level_keys.size();
    std::vector<float> all;
    for (TileTruth& t : tiles) {
      l.samples += t.errors_m.size();
      l.over_budget += t.over;
      l.max_recorded_m = std::max(l.max_recorded_m, t.recorded_m);
      report.unplaced += t.unplaced;
      if (level == plan->finest_level) report.void_pixels += t.voids;
      l.void_positions += t.voids;
      l.feature_samples += t.by_design;
      l.max_fill_deviation_m = std::max(l.max_fill_deviation_m, t.fill_deviation_m);
      if (t.worst.error_m > l.worst.error_m) l.worst = t.worst;
      if (t.worst.error_m > limit) {
        ++l.tiles_over;
        ++report.tiles_over_count;
        if (report.tiles_over.size() < options.max_listed) report.tiles_over.push_back(t.worst);
      }
      all.insert(all.end(), t.errors_m.begin(), t.errors_m.end());
      t.errors_m = {};
    }
    l.max_error_m = std::max(0.0, l.worst.error_m);
    l.p99_error_m = quantile(all, 0.99);
    l.median_error_m = quantile(all, 0.5);
    report.levels.push_back(l);
  }
  progress.finish();
  return report;
}

}  // namespace fvss::pipeline::truth
