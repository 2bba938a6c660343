#include "pipeline/assembly/tile_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>

#include "formats/tile_key.h"
#include "pipeline/assembly/tile_assembly.h"
#include "pipeline/assembly/tile_inputs.h"
#include "pipeline/assembly/tile_truth.h"
#include "pipeline/mesh/border_polyline.h"
#include "pipeline/mesh/conform_tin.h"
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

// Douglas-Peucker between locked points: each stretch from one locked point to the next is
// simplified alone, so every locked point stays (both tiles along an edge lock the same ones).
mesh::PolylineResult simplify_locked(const std::vector<mesh::BorderPoint>& points, const std::vector<int>& locked,
                                     double budget, double step) {
  mesh::PolylineResult out;
  out.kept.push_back(0);
  for (std::size_t k = 1; k < locked.size(); ++k) {
    const std::vector<mesh::BorderPoint> stretch(points.begin() + locked[k - 1], points.begin() + locked[k] + 1);
    const mesh::PolylineResult part = mesh::simplify_border(stretch, budget, step);
    for (std::size_t i = 1; i < part.kept.size(); ++i) out.kept.push_back(locked[k - 1] + part.kept[i]);
    out.max_error_m = std::max(out.max_error_m, part.max_error_m);
  }
  return out;
}

// An edge's border vertices on the vertex lattice: its posts (`unit` lattice units apart)
// merged with the source samples along it (none where the posts are the samples) and the
// feature outlines' points on it (`locked`: kept whatever the budget), by position; one point a
// lattice point (the first). With neither the polyline is the posts' alone, bit for bit
// (simplify_border's positions only scale by the power of two `unit`).
std::vector<mesh::Sample> merged_edge_vertices(const std::vector<float>& line, std::vector<mesh::BorderPoint> extra,
                                               std::vector<mesh::BorderPoint> locked, double budget, double step,
                                               bool along_u, std::int32_t fixed, std::int32_t unit) {
  std::vector<mesh::BorderPoint> points;
  for (std::size_t k = 0; k < line.size(); ++k)
    points.push_back({static_cast<double>(k) * unit, line[k], static_cast<std::int32_t>(k) * unit});
  auto by_t = [](const auto& a, const auto& b) { return a.t < b.t; };
  std::stable_sort(extra.begin(), extra.end(), by_t);
  std::stable_sort(locked.begin(), locked.end(), by_t);
  std::vector<mesh::BorderPoint> with_extra, merged;
  std::merge(points.begin(), points.end(), extra.begin(), extra.end(), std::back_inserter(with_extra), by_t);
  // A locked point comes first at its position, so it is the one kept there.
  std::merge(locked.begin(), locked.end(), with_extra.begin(), with_extra.end(), std::back_inserter(merged), by_t);
  std::set<std::int32_t> seen;
  std::erase_if(merged, [&](const mesh::BorderPoint& p) { return !seen.insert(p.at).second; });
  std::set<std::int32_t> locked_at;
  for (const auto& p : locked) locked_at.insert(p.at);
  std::vector<int> locks{0};
  for (std::size_t k = 1; k + 1 < merged.size(); ++k)
    if (locked_at.count(merged[k].at)) locks.push_back(static_cast<int>(k));
  locks.push_back(static_cast<int>(merged.size()) - 1);
  const mesh::PolylineResult kept = simplify_locked(merged, locks, budget - kBorderMargin_m, step);
  std::vector<mesh::Sample> out;
  for (std::size_t k = 1; k + 1 < kept.kept.size(); ++k) {
    const mesh::BorderPoint& p = merged[static_cast<std::size_t>(kept.kept[k])];
    out.push_back(along_u ? mesh::Sample{p.at, fixed * unit, p.z} : mesh::Sample{fixed * unit, p.at, p.z});
  }
  return out;
}

// The feature outlines of a finest tile in its own lattice units: its segments, and the points
// on each edge (south, east, north, west) as locked border points.
struct TileOutlines {
  std::vector<mesh::LatticeSegment> segments;
  std::array<std::vector<mesh::BorderPoint>, 4> locked;
};

TileOutlines tile_outlines(const FeatureGraph& graph, const TileFeatures& in, const QuadtreePlan& plan,
                           const formats::TileKey& key, double height_step_m) {
  const std::int64_t T = plan.tile_units(key.level);
  const std::int64_t u0 = key.x * T, v0 = key.y * T;
  auto local = [&](int k) {
    const GraphPoint& p = graph.points()[static_cast<std::size_t>(k)];
    return mesh::TinPoint{static_cast<std::int32_t>(p.u - u0), static_cast<std::int32_t>(p.v - v0),
                          mesh::quantise_height(p.z_m, height_step_m)};
  };
  TileOutlines out;
  for (const auto& [a, b] : in.segments) out.segments.push_back({local(a), local(b)});
  const auto size = static_cast<std::int32_t>(T);
  for (int k : in.border_points) {
    const mesh::TinPoint p = local(k);
    const auto z = static_cast<float>(graph.points()[static_cast<std::size_t>(k)].z_m);
    if (p.v == 0) out.locked[0].push_back({static_cast<double>(p.u), z, p.u});
    else if (p.u == size) out.locked[1].push_back({static_cast<double>(p.v), z, p.v});
    else if (p.v == size) out.locked[2].push_back({static_cast<double>(p.u), z, p.u});
    else if (p.u == 0) out.locked[3].push_back({static_cast<double>(p.v), z, p.v});
  }
  return out;
}

// The tile's posts as the mesher's candidates, on the vertex lattice.
mesh::Candidates lattice_candidates(const TileInputs& in, std::int32_t unit) {
  mesh::Candidates c = in.candidates();
  c.size *= unit;
  c.stride *= unit;
  return c;
}

std::vector<mesh::Sample> on_lattice(std::vector<mesh::Sample> samples, std::int32_t unit) {
  for (mesh::Sample& s : samples) {
    s.u *= unit;
    s.v *= unit;
  }
  return samples;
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

// A sample over budget at its own position though its lattice point is a vertex: its position
// lies across an edge from that vertex, in a thin triangle whose plane is steep across it. This
// happens where a row of samples meets nothing beyond it (a data edge in a turned frame, 12 m
// off within 2 cm on a noisy 4-file UTM mosaic): the triangle between consecutive samples of the
// row is a sliver. The other corners of the sample's own lattice cell, at its height, put its
// position among vertices of its height. Corners on a post's point are left to the post, those
// within a unit of the border to the edge polylines. Returns how many it inserted.
int surround(mesh::GreedyMesher& mesher, const mesh::Sample& s, std::int32_t size, std::int32_t unit) {
  const double u = s.u + static_cast<double>(s.du), v = s.v + static_cast<double>(s.dv);
  const auto u0 = static_cast<std::int32_t>(std::floor(u)), v0 = static_cast<std::int32_t>(std::floor(v));
  int inserted = 0;
  for (std::int32_t cv = v0; cv <= v0 + 1; ++cv)
    for (std::int32_t cu = u0; cu <= u0 + 1; ++cu) {
      if (cu < 1 || cv < 1 || cu > size - 1 || cv > size - 1) continue;
      if (cu % unit == 0 && cv % unit == 0) continue;
      const mesh::Sample corner{cu, cv, s.z, static_cast<float>(u - cu), static_cast<float>(v - cv)};
      inserted += mesher.insert_now(corner) ? 1 : 0;
    }
  return inserted;
}

std::uint64_t lattice_key(const mesh::Sample& s) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.u)) << 32 | static_cast<std::uint32_t>(s.v);
}

// After the posts are met: the source samples at their own positions, until a pass finds none
// over budget. A violator is first given to the simplifier as a candidate (at the finest level
// all are, up front); one that stays over (its lattice point across an edge from its own
// position) is inserted outright, the worst of each triangle per round. Each round meets the
// posts again (`post_error_m`), so both hold at the end.
Result<SourceSamplePass> meet_source_samples(TileTruth& truth, mesh::GreedyMesher& mesher,
                                             mesh::TileVerifier& verifier, double budget, bool all_given,
                                             double& post_error_m, BuiltTile& built, std::int32_t size,
                                             std::int32_t unit) {
  std::unordered_set<std::uint64_t> given;
  for (;;) {
    ++built.source_rounds;
    auto pass = truth.measure(mesher.tin(), budget);
    if (!pass) return pass.take_error();
    if (pass->over.empty() && pass->border_over.empty()) return pass;
    std::vector<mesh::Sample> fresh;
    std::set<int> holding;  // the triangles holding the fresh ones' own positions, to rescan
    std::map<int, std::size_t> worst_given;  // triangle -> index into over; ordered: deterministic
    for (std::size_t k = 0; k < pass->over.size(); ++k) {
      const mesh::Sample& s = pass->over[k];
      if (!all_given && given.insert(lattice_key(s)).second) {
        fresh.push_back(s);
        holding.insert(pass->over_triangle[k]);
        continue;
      }
      auto [at, added] = worst_given.try_emplace(pass->over_triangle[k], k);
      if (!added && pass->over_error_m[k] > pass->over_error_m[at->second]) at->second = k;
    }
    // The candidates first (their lattice point may lie in a neighbour of the triangle rescanned:
    // then it stays over and is inserted outright next round), then the outright insertions.
    if (!fresh.empty()) mesher.add_extras(fresh, std::vector<int>(holding.begin(), holding.end()));
    int inserted = 0;
    for (const auto& [triangle, k] : worst_given) {
      const mesh::Sample& s = pass->over[k];
      inserted += mesher.insert_now(s) ? 1 : surround(mesher, s, size, unit);
    }
    // Along the edges the sample is the polyline's vertex; only the inside corners of its cell
    // can still be added (the caller reports one that stays over).
    for (const mesh::Sample& s : pass->border_over) inserted += surround(mesher, s, size, unit);
    if (fresh.empty() && inserted == 0) {
      if (pass->over.empty()) return pass;  // only edge samples stay over: the caller names the worst
      return Error{"a source sample stays " + std::to_string(pass->max_error_m) + " m from the surface, over the budget " +
                   std::to_string(budget) + " m, though its lattice point and its cell's are vertices"};
    }
    auto posts = mesh_within_budget(mesher, verifier, budget, built.verification_rounds);
    if (!posts) return posts.take_error();
    post_error_m = *posts;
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
                             const formats::TileKey& key, const TileVisuals* visuals, const truth::SourceCache* sources,
                             const FeatureGraph* features, const FeatureField* field) {
  const std::int32_t stride = static_cast<std::int32_t>(plan.post_step(key.level));
  const std::int32_t size = static_cast<std::int32_t>(plan.tile_samples(key.level));
  const std::int32_t unit = plan.vertex_units;
  const mesh::TileSamples samples{plan.first_column(key), plan.first_row(key), size, unit};
  auto inputs = read_tile_inputs(grid, samples.first_column, samples.first_row, size, stride,
                                 kCandidateThresholdPerBudget * params.budget_m);
  if (!inputs) return inputs.take_error();

  std::optional<TileTruth> truth;
  if (sources && unit > 1) truth.emplace(*sources, plan, key, field);
  std::array<std::vector<mesh::BorderPoint>, 4> edges;  // south, east, north, west (tile_truth.h)
  if (truth) {
    auto found = truth->edge_samples();
    if (!found) return found.take_error();
    edges = std::move(*found);
  }
  const double b = params.budget_m, q = params.height_step_m;
  const TileFeatures* outlined = features && key.level == plan.finest_level ? features->tile(key.x, key.y) : nullptr;
  TileOutlines outlines;
  if (outlined) outlines = tile_outlines(*features, *outlined, plan, key, q);
  const auto& locked = outlines.locked;
  const mesh::BorderVertices border{merged_edge_vertices(inputs->south_m, edges[0], locked[0], b, q, true, 0, unit),
                                    merged_edge_vertices(inputs->east_m, edges[1], locked[1], b, q, false, size, unit),
                                    merged_edge_vertices(inputs->north_m, edges[2], locked[2], b, q, true, size, unit),
                                    merged_edge_vertices(inputs->west_m, edges[3], locked[3], b, q, false, 0, unit)};
  mesh::GreedyMesher mesher(lattice_candidates(*inputs, unit), border, params.height_step_m);
  mesher.add_extras(on_lattice(inputs->cell_extremes, unit));
  mesh::TileVerifier verifier(grid, samples, inputs->cells,
                              {inputs->south_m, inputs->east_m, inputs->north_m, inputs->west_m}, mesher);
  BuiltTile built;
  if (truth && key.level == plan.finest_level) {  // about as many samples as posts: all candidates
    auto inside = truth->inside();
    if (!inside) return inside.take_error();
    mesher.add_extras(*inside);
  }
  auto error = mesh_within_budget(mesher, verifier, params.budget_m, built.verification_rounds);
  if (!error) return error.take_error();
  if (!outlines.segments.empty()) {  // the outlines become edges, then the budget is met again
    auto conformed = mesh::conform_tin(mesher.tin(), outlines.segments);
    if (!conformed) return conformed.take_error();
    mesher.replace_tin(std::move(*conformed));
    error = mesh_within_budget(mesher, verifier, params.budget_m, built.verification_rounds);
    if (!error) return error.take_error();
    built.feature_segments = outlines.segments.size();
  }
  double recorded_m = *error;
  if (truth) {
    double post_error = *error;
    auto pass = meet_source_samples(*truth, mesher, verifier, params.budget_m, key.level == plan.finest_level,
                                    post_error, built, static_cast<std::int32_t>(plan.tile_units(key.level)), unit);
    if (!pass) return pass.take_error();
    // Samples along the edges are met by the shared polylines, at their lattice points: their
    // error at their own positions counts too, and cannot be mended inside this tile.
    recorded_m = std::max({post_error, pass->max_error_m, pass->border_max_error_m});
    if (pass->border_max_error_m > params.budget_m)
      return Error{"the source sample at (" + std::to_string(pass->border_worst.x_m) + ", " +
                   std::to_string(pass->border_worst.y_m) + ") m on the tile's edge is " +
                   std::to_string(pass->border_max_error_m) + " m from the surface, beyond the budget " +
                   std::to_string(params.budget_m) + " m"};
    built.source_samples = pass->samples;
    built.source_error_m = pass->max_error_m;
    built.border_samples = pass->border_samples;
    built.border_error_m = pass->border_max_error_m;
  }
  built.samples_measured = verifier.samples_measured();

  formats::Tile& tile = built.tile;
  tile.key = key;
  tile.origin_x_m = plan.tile_origin_x_m(key);
  tile.origin_y_m = plan.tile_origin_y_m(key);
  tile.sample_spacing_m = plan.vertex_unit_m();
  tile.post_step = static_cast<std::uint32_t>(stride * unit);
  tile.posts_per_side = kPostsPerSide;
  tile.error_budget_m = static_cast<float>(params.budget_m);
  tile.measured_error_m = float_at_least(recorded_m);
  const AssemblyParams assembly{params.height_step_m, params.skirt_depth_m, plan.spacing_m * stride, unit};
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
