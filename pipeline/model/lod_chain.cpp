#include "pipeline/model/lod_chain.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pipeline/model/mesh_cleanup.h"
#include "pipeline/model/mesh_distance.h"

namespace fvss::pipeline {

double reference_pixels_per_radian(const LodOptions& options) {
  return options.reference_height_px / (2 * std::tan(options.reference_fov_deg * std::numbers::pi / 360));
}

namespace {

// The recorded bound exceeds the largest deviation found by at most a tenth of the target.
constexpr double kTolerancePerTarget = 0.1;

// meshopt_simplify to the target (the error bound is measured afterwards), then the cleanup
// and GPU orders of level 0. A part simplified away entirely would leave a hole in the model:
// it is kept as it was.
formats::ModelMesh simplify(const formats::ModelMesh& source, double target_m) {
  if (source.indices.empty()) return source;
  const auto positions = dequantised_positions(source);
  const float scale = meshopt_simplifyScale(positions.data(), source.vertices.size(), 12);
  std::vector<std::uint32_t> indices(source.indices.size());
  float achieved = 0;
  const std::size_t count = meshopt_simplify(indices.data(), source.indices.data(), source.indices.size(),
                                             positions.data(), source.vertices.size(), 12, 0,
                                             static_cast<float>(target_m / std::max(scale, 1e-6f)), 0, &achieved);
  if (count == 0) return source;
  formats::ModelMesh out = source;
  indices.resize(count);
  out.indices = std::move(indices);
  remove_degenerate_and_redundant_triangles(out);
  if (out.indices.empty()) return source;
  optimise_vertex_cache(out);
  optimise_overdraw(out);
  optimise_vertex_fetch(out);
  return out;
}

// The largest vertex-to-surface distance both ways: a lower bound of the error, cheap, which
// lets the full bound of every mesh skip refining below it.
double vertex_distance(const formats::ModelMesh& a, const formats::ModelMesh& b) {
  const auto pa = dequantised_positions(a), pb = dequantised_positions(b);
  const SurfaceDistance to_a(pa, a.indices), to_b(pb, b.indices);
  double worst = 0;
  std::uint32_t near = 0;  // vertices in fetch order: neighbours are near each other
  for (std::size_t i = 0; i < pa.size(); i += 3) worst = std::max(worst, to_b.distance({pa[i], pa[i + 1], pa[i + 2]}, near));
  near = 0;
  for (std::size_t i = 0; i < pb.size(); i += 3) worst = std::max(worst, to_a.distance({pb[i], pb[i + 1], pb[i + 2]}, near));
  return worst;
}

std::size_t triangles_of(const std::vector<LodMesh>& level) {
  std::size_t total = 0;
  for (const LodMesh& m : level) total += m.mesh.indices.size() / 3;
  return total;
}

}  // namespace

LodChain build_lod_chain(const std::vector<formats::ModelMesh>& level0, double radius_m, const LodOptions& options) {
  LodChain chain;
  std::vector<LodMesh> base;
  for (const auto& mesh : level0) base.push_back({mesh, 0});
  chain.levels.push_back(std::move(base));
  chain.level_errors_m.push_back(0);
  for (int level = 1; level < options.max_levels && level <= static_cast<int>(options.relative_errors.size()); ++level) {
    const double target = options.relative_errors[level - 1] * radius_m;
    std::vector<LodMesh> meshes;
    double floor = 0;
    for (const auto& mesh : level0) {
      meshes.push_back({simplify(mesh, target), 0});
      if (meshes.back().mesh.indices != mesh.indices) floor = std::max(floor, vertex_distance(mesh, meshes.back().mesh));
    }
    // The floor stays the vertex bound (not the running maximum, which would creep up by the
    // tolerance with every mesh): each mesh's bound is within the tolerance of max(floor, its
    // own largest deviation).
    double error = floor;
    for (std::size_t i = 0; i < level0.size(); ++i) {
      LodMesh& simplified = meshes[i];
      if (simplified.mesh.indices == level0[i].indices) continue;  // unchanged: no error
      simplified.error_m = hausdorff_bound(dequantised_positions(level0[i]), level0[i].indices,
                                           dequantised_positions(simplified.mesh), simplified.mesh.indices,
                                           kTolerancePerTarget * target, floor);
      error = std::max(error, simplified.error_m);
    }
    const std::size_t previous = triangles_of(chain.levels.back());
    if (static_cast<double>(triangles_of(meshes)) > (1 - options.min_reduction) * static_cast<double>(previous)) break;
    // Errors must grow with the level for the switch distances to increase.
    error = std::max(error, chain.level_errors_m.back() * 1.01 + 1e-6);
    chain.levels.push_back(std::move(meshes));
    chain.level_errors_m.push_back(error);
  }
  return chain;
}

std::vector<formats::ModelLod> lod_switch_distances(const std::vector<double>& level_errors_m, double radius_m,
                                                    const LodOptions& options) {
  const double pixels_per_radian = reference_pixels_per_radian(options);
  std::vector<formats::ModelLod> lods;
  for (std::size_t l = 0; l < level_errors_m.size(); ++l) {
    double out = l + 1 < level_errors_m.size() ? level_errors_m[l + 1] * pixels_per_radian / options.pixel_error
                                               : 2 * radius_m * pixels_per_radian / options.pixel_error;
    if (!lods.empty()) out = std::max(out, static_cast<double>(lods.back().switch_out_m) * 1.25);
    lods.push_back({static_cast<float>(out), static_cast<float>(level_errors_m[l])});
  }
  return lods;
}

}  // namespace fvss::pipeline
