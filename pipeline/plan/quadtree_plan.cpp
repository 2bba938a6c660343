#include "pipeline/plan/quadtree_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fvss::pipeline {
namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

std::string metres(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g m", v);
  return text;
}

// Samples spanned by an extent, rounding away float noise so that an extent of exactly
// n spacings gives n (not n - 1 after 4.9999999).
std::int64_t samples_spanned(double extent_m, double spacing_m) {
  return static_cast<std::int64_t>(std::floor(extent_m / spacing_m + 1e-6));
}

std::int64_t round_up_to(std::int64_t value, std::int64_t multiple) {
  return (value + multiple - 1) / multiple * multiple;
}

double significant_digits_scale(double v, int digits) {
  return std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(v))));
}

// The finest level that a data extent of `intervals` finest intervals needs (kMaxPlanLevel + 1
// when none may).
int levels_below_root(std::int64_t intervals) {
  int level = 0;
  while (level <= kMaxPlanLevel && (std::int64_t{kTileIntervals} << level) < intervals) ++level;
  return level;
}

}  // namespace

double default_spacing_m(double native_spacing_m, double width_m, double height_m) {
  if (!finite_positive(native_spacing_m)) return native_spacing_m;
  const double scale = significant_digits_scale(native_spacing_m, 3);
  const double spacing = std::round(native_spacing_m * scale) / scale;
  const double extent_m = std::max(width_m, height_m);
  const int level = levels_below_root(samples_spanned(extent_m, spacing));
  if (level == 0 || level > kMaxPlanLevel) return spacing;
  // The extent over the intervals of one level fewer, rounded up to 4 significant digits (a
  // figure to read; rounding up keeps the extent within those intervals).
  const double fitted = extent_m / static_cast<double>(std::int64_t{kTileIntervals} << (level - 1));
  const double fitted_scale = significant_digits_scale(fitted, 4);
  const double readable = std::ceil(fitted * fitted_scale) / fitted_scale;
  return readable <= spacing * kSpacingFitTolerance ? readable : spacing;
}

double QuadtreePlan::tile_origin_x_m(const formats::TileKey& key) const {
  return origin_x_m + static_cast<double>(first_column(key)) * spacing_m;
}

double QuadtreePlan::tile_origin_y_m(const formats::TileKey& key) const {
  return origin_y_m + static_cast<double>(first_row(key)) * spacing_m;
}

bool QuadtreePlan::has_data(const formats::TileKey& key) const {
  if (key.level < 0 || key.level > finest_level) return false;
  const std::int64_t side = std::int64_t{1} << key.level;
  if (key.x >= side || key.y >= side) return false;
  return first_column(key) < last_data_column && first_row(key) < last_data_row && (!coverage || coverage->covers(key));
}

std::vector<formats::TileKey> QuadtreePlan::tiles_of_level(int level) const {
  std::vector<formats::TileKey> keys;
  const std::int64_t step = tile_samples(level);
  const std::int64_t columns = (last_data_column + step - 1) / step;
  const std::int64_t rows = (last_data_row + step - 1) / step;
  keys.reserve(static_cast<std::size_t>(columns * rows));
  for (std::int64_t y = 0; y < rows; ++y)
    for (std::int64_t x = 0; x < columns; ++x) {
      const formats::TileKey key{level, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)};
      if (!coverage || coverage->covers(key)) keys.push_back(key);
    }
  return keys;
}

std::vector<formats::TileKey> QuadtreePlan::children_with_data(const formats::TileKey& key) const {
  std::vector<formats::TileKey> children;
  if (key.level >= finest_level) return children;
  for (const formats::TileKey& child : key.children())
    if (has_data(child)) children.push_back(child);
  return children;
}

std::int32_t vertex_units_for(const SurfaceInfo& surface, double spacing_m, int finest_level) {
  const bool on_samples = surface.sample_lattice_m > 0 && spacing_m == surface.sample_lattice_m;
  if (on_samples || surface.synthetic_detail) return 1;
  return fine_vertex_units(finest_level);
}

std::int32_t fine_vertex_units(int finest_level) {
  // Tile coordinates: 256 * 2^finest_level posts * units < 2^26.
  const int shift = std::clamp(18 - finest_level - 1, 0, 10);
  return std::int32_t{1} << shift;
}

Result<QuadtreePlan> make_plan(const SurfaceInfo& surface, const PlanOptions& options) {
  QuadtreePlan plan;
  plan.surface = surface;
  const double width_m = surface.data_max_x_m - surface.data_min_x_m;
  const double height_m = surface.data_max_y_m - surface.data_min_y_m;
  if (!std::isfinite(width_m) || !std::isfinite(height_m) || width_m <= 0 || height_m <= 0)
    return Error{"the data has no area in the frame (" + metres(width_m) + " x " + metres(height_m) + ")"};
  // Posts on the source's samples keep its spacing exactly (aligned_frame.h); no rounding or fitting.
  plan.spacing_m = options.spacing_m              ? *options.spacing_m
                   : surface.sample_lattice_m > 0 ? surface.sample_lattice_m
                                                  : default_spacing_m(surface.native_spacing_m, width_m, height_m);
  if (!finite_positive(plan.spacing_m))
    return Error{"post spacing must be positive, got " + metres(plan.spacing_m)};
  plan.finest_error_m = options.max_error_m.value_or(plan.spacing_m * kDefaultErrorPerSpacing);
  if (!finite_positive(plan.finest_error_m))
    return Error{"--max-error must be positive, got " + metres(plan.finest_error_m)};

  plan.origin_x_m = surface.data_min_x_m;
  plan.origin_y_m = surface.data_min_y_m;
  plan.last_data_column = samples_spanned(width_m, plan.spacing_m);
  plan.last_data_row = samples_spanned(height_m, plan.spacing_m);
  if (plan.last_data_column < 1 || plan.last_data_row < 1)
    return Error{"the data (" + metres(width_m) + " x " + metres(height_m) +
                 ") is smaller than one post spacing of " + metres(plan.spacing_m)};
  const double samples = static_cast<double>(plan.last_data_column + 1) * static_cast<double>(plan.last_data_row + 1);
  if (samples > static_cast<double>(kMaxGridSamples))
    return Error{"absurd size: " + std::to_string(plan.last_data_column + 1) + " x " +
                 std::to_string(plan.last_data_row + 1) + " posts at " + metres(plan.spacing_m) +
                 " exceeds the limit of 2^36 samples"};

  plan.finest_level = levels_below_root(std::max(plan.last_data_column, plan.last_data_row));
  if (plan.finest_level > kMaxPlanLevel)
    return Error{"absurd size: " + std::to_string(plan.finest_level + 1) + " levels needed"};
  plan.grid_columns = round_up_to(plan.last_data_column, kTileIntervals) + 1;
  plan.grid_rows = round_up_to(plan.last_data_row, kTileIntervals) + 1;
  return plan;
}

Result<QuadtreePlan> plan_from_manifest(const formats::Manifest& m) {
  if (m.levels.empty()) return Error{"the manifest lists no levels"};
  if (m.posts_per_side != kPostsPerSide)
    return Error{"the manifest's tiles have " + std::to_string(m.posts_per_side) + " posts a side, not " +
                 std::to_string(kPostsPerSide)};
  SurfaceInfo surface;
  surface.frame = m.frame;
  surface.data_min_x_m = m.data_min_x_m;
  surface.data_min_y_m = m.data_min_y_m;
  surface.data_max_x_m = m.data_max_x_m;
  surface.data_max_y_m = m.data_max_y_m;
  surface.min_height_m = m.min_height_m;
  surface.max_height_m = m.max_height_m;
  surface.synthetic_detail = m.synthetic_detail;
  surface.sources = m.sources;
  const formats::LevelInfo& finest = m.levels.back();
  surface.native_spacing_m = finest.post_spacing_m;
  auto plan = make_plan(surface, {finest.post_spacing_m, finest.error_budget_m});
  if (!plan) return Error{"the manifest's geometry is inconsistent: " + plan.error()};
  if (plan->level_count() != static_cast<int>(m.levels.size()) || plan->origin_x_m != m.root_origin_x_m ||
      plan->origin_y_m != m.root_origin_y_m)
    return Error{"the manifest's levels or root origin do not match its data extent and spacing"};
  plan->vertex_units = m.vertex_units_per_post;
  if (m.format_version >= 2) {
    if (m.finest_tile_runs.empty()) return Error{"the manifest's finest_tile_runs list no tile"};
    auto coverage = TileCoverage::from_runs(plan->finest_level, plan->finest_tile_columns(), plan->finest_tile_rows(),
                                            m.finest_tile_runs);
    if (!coverage) return Error{"the manifest's " + coverage.error()};
    plan->coverage = std::make_shared<const TileCoverage>(std::move(coverage.value()));
  }
  return plan;
}

}  // namespace fvss::pipeline
