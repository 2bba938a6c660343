#include "pipeline/assembly/tile_builder.h"

#include <cmath>
#include <limits>
#include <string>

#include "formats/tile_key.h"
#include "pipeline/assembly/tile_assembly.h"
#include "pipeline/assembly/tile_inputs.h"
#include "pipeline/mesh/border_polyline.h"
#include "pipeline/mesh/greedy_mesher.h"
#include "pipeline/mesh/tile_verifier.h"

namespace fvss::pipeline {
namespace {

// The border polylines are simplified to slightly less than the budget so that the plane
// arithmetic of the 2-D measurement (a different rounding of the same line) cannot see a
// border sample over budget: 1 nm, far below any height step.
constexpr double kBorderMargin_m = 1e-9;

// A coarse cell whose samples all lie this close to the bilinear patch of its posts adds no
// extra candidate (tile_inputs.h). A quarter of the budget: measured on St Helens 4096, it
// drops most candidates of smooth cells while the measurement passes barely grow.
constexpr double kCandidateThresholdPerBudget = 0.25;

// Heights span at most this many steps, leaving room for rounding at both ends.
constexpr double kUsableSteps = 65000;

float float_at_most(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

float float_at_least(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

std::vector<mesh::Sample> edge_vertices(const std::vector<float>& line, double budget, double step,
                                        bool along_u, std::int32_t fixed) {
  const mesh::PolylineResult kept = mesh::simplify_border(line, budget - kBorderMargin_m, step);
  std::vector<mesh::Sample> out;
  for (std::size_t k = 1; k + 1 < kept.kept.size(); ++k) {
    const std::int32_t t = kept.kept[k];
    out.push_back(along_u ? mesh::Sample{t, fixed, line[t]} : mesh::Sample{fixed, t, line[t]});
  }
  return out;
}

mesh::BorderVertices border_vertices(const TileInputs& in, double budget, double step) {
  return {edge_vertices(in.south_m, budget, step, true, 0), edge_vertices(in.east_m, budget, step, false, in.size),
          edge_vertices(in.north_m, budget, step, true, in.size), edge_vertices(in.west_m, budget, step, false, 0)};
}

// Greedy insertion, then verification until no sample is over budget. Each round inserts at
// least one violator (a violator is never a vertex: vertices are off by quantisation only).
Result<double> mesh_within_budget(mesh::GreedyMesher& mesher, mesh::TileVerifier& verifier, double budget,
                                  int& rounds) {
  mesher.refine(budget);
  for (;;) {
    ++rounds;
    auto violators = verifier.violators(budget);
    if (!violators) return violators.take_error();
    if (violators->empty()) return verifier.max_error(budget);
    std::vector<mesh::Sample> samples;
    std::vector<int> containing;
    for (const mesh::Violation& v : *violators) {
      samples.push_back(v.sample);
      containing.push_back(v.triangle);
    }
    mesher.add_extras(samples, containing);
    if (mesher.refine(budget) == 0)
      return Error{"internal: tile meshing made no progress at budget " + std::to_string(budget) + " m"};
  }
}

}  // namespace

double skirt_depth_needed_m(const QuadtreePlan& plan, int level) {
  return plan.error_budget_m(level) + plan.error_budget_m(0);
}

Result<LevelParams> level_params(const QuadtreePlan& plan, int level, double min_height_m, double max_height_m) {
  LevelParams p;
  p.level = level;
  p.budget_m = float_at_most(plan.error_budget_m(level));
  const double skirt_guess = skirt_depth_needed_m(plan, level);
  const double span = (max_height_m - min_height_m) + skirt_guess;
  if (!std::isfinite(span)) return Error{"the elevation range is not finite"};
  p.height_step_m = std::exp2(std::ceil(std::log2(std::max(span, 1e-3) / kUsableSteps)));
  // Quantisation may use at most a quarter of the budget (its error is half a step).
  if (p.height_step_m > p.budget_m / 2)
    return Error{"--max-error " + std::to_string(plan.finest_error_m) + " m is too small for heights spanning " +
                 std::to_string(max_height_m - min_height_m) + " m in 16 bits (needs at least " +
                 std::to_string(p.height_step_m * 2 / std::exp2(plan.finest_level - level)) + " m)"};
  p.skirt_depth_m = std::ceil(skirt_guess / p.height_step_m) * p.height_step_m;
  return p;
}

Result<BuiltTile> build_tile(const QuadtreePlan& plan, const LevelParams& params, const SampleGrid& grid,
                             const formats::TileKey& key, const TileVisuals* visuals) {
  const std::int32_t stride = static_cast<std::int32_t>(plan.post_step(key.level));
  const std::int32_t size = static_cast<std::int32_t>(plan.tile_samples(key.level));
  const mesh::TileSamples samples{plan.first_column(key), plan.first_row(key), size};
  auto inputs = read_tile_inputs(grid, samples.first_column, samples.first_row, size, stride,
                                 kCandidateThresholdPerBudget * params.budget_m);
  if (!inputs) return inputs.take_error();

  mesh::GreedyMesher mesher(inputs->candidates(), border_vertices(*inputs, params.budget_m, params.height_step_m),
                            params.height_step_m);
  mesher.add_extras(inputs->cell_extremes);
  mesh::TileVerifier verifier(grid, samples, inputs->cells,
                              {inputs->south_m, inputs->east_m, inputs->north_m, inputs->west_m}, mesher);
  BuiltTile built;
  auto error = mesh_within_budget(mesher, verifier, params.budget_m, built.verification_rounds);
  if (!error) return error.take_error();
  built.samples_measured = verifier.samples_measured();

  formats::Tile& tile = built.tile;
  tile.key = key;
  tile.origin_x_m = plan.tile_origin_x_m(key);
  tile.origin_y_m = plan.tile_origin_y_m(key);
  tile.sample_spacing_m = plan.spacing_m;
  tile.post_step = static_cast<std::uint32_t>(stride);
  tile.posts_per_side = kPostsPerSide;
  tile.error_budget_m = static_cast<float>(params.budget_m);
  tile.measured_error_m = float_at_least(*error);
  const AssemblyParams assembly{params.height_step_m, params.skirt_depth_m, plan.spacing_m * stride};
  auto mesh = assemble_mesh(mesher.tin(), *inputs, assembly);
  if (!mesh) return mesh.take_error();
  tile.mesh = std::move(*mesh);
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const auto& p : mesher.tin().points()) {
    z_min = std::min(z_min, p.z);
    z_max = std::max(z_max, p.z);
  }
  tile.min_height_m = float_at_most(z_min);
  tile.max_height_m = float_at_least(z_max);
  for (const formats::TileKey& child : plan.children_with_data(key)) tile.child_paths.push_back(formats::tile_path(child));
  if (visuals) {
    const double post_spacing = plan.spacing_m * stride;
    HeightGrid posts{{tile.origin_x_m - post_spacing, tile.origin_y_m - post_spacing, post_spacing, inputs->posts + 2,
                      inputs->posts + 2},
                     std::move(inputs->posts_with_margin_m)};
    if (Status added = add_tile_visuals(tile, posts, plan.finest_level, *visuals); !added) return added.take_error();
  }
  return built;
}

}  // namespace fvss::pipeline
