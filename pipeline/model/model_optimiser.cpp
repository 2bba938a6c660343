#include "pipeline/model/model_optimiser.h"

#include <cmath>
#include <cstdio>

#include "formats/model_codec.h"
#include "pipeline/model/mesh_cleanup.h"
#include "pipeline/model/node_transforms.h"

namespace fvss::pipeline {

namespace {

// Meshes of one node (each node draws its own list; a mesh several nodes share is copied).
struct NodeMeshes {
  std::vector<formats::ModelMesh> meshes;
};

MeshStats stats_of(const std::vector<NodeMeshes>& nodes) {
  std::vector<const formats::ModelMesh*> all;
  for (const auto& node : nodes)
    for (const auto& mesh : node.meshes) all.push_back(&mesh);
  return measure_meshes(all);
}

// Concatenates the node's meshes that share a material (one draw call per material).
std::vector<SourceMesh> merged_by_material(const SourceModel& model, const SourceNode& node) {
  std::vector<SourceMesh> merged;
  for (std::uint32_t m : node.meshes) {
    const SourceMesh& mesh = model.meshes[m];
    SourceMesh* target = nullptr;
    for (SourceMesh& candidate : merged)
      if (candidate.material == mesh.material) target = &candidate;
    if (!target) {
      merged.push_back({mesh.material, {}, {}});
      target = &merged.back();
    }
    const auto base = static_cast<std::uint32_t>(target->vertices.size());
    target->vertices.insert(target->vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (std::uint32_t i : mesh.indices) target->indices.push_back(base + i);
  }
  return merged;
}

template <class Step>
void run_step(std::vector<OptimisationStep>* steps, std::vector<NodeMeshes>& nodes, const char* name, Step step) {
  const MeshStats before = steps ? stats_of(nodes) : MeshStats{};
  for (auto& node : nodes)
    for (auto& mesh : node.meshes) step(mesh);
  if (steps) steps->push_back({name, before, stats_of(nodes)});
}

float round_up(double value) {
  const float f = static_cast<float>(value);
  return static_cast<double>(f) < value ? std::nextafter(f, 1e30f) : f;
}

}  // namespace

Result<OptimisedModel> optimise_model(const SourceModel& source, const OptimiseOptions& options) {
  if (source.triangle_count() == 0) return Error{"model '" + source.name + "' has no triangles"};
  OptimisedModel out;
  for (const SourceMesh& mesh : source.meshes)
    out.source_bytes += mesh.vertices.size() * kDrawnVertexBytes + mesh.indices.size() * 4;

  std::vector<NodeMeshes> imported, nodes;
  for (const SourceNode& node : source.nodes) {
    NodeMeshes as_imported, merged;
    for (std::uint32_t m : node.meshes) as_imported.meshes.push_back(quantise_mesh(source.meshes[m]));
    for (const SourceMesh& mesh : merged_by_material(source, node)) merged.meshes.push_back(quantise_mesh(mesh));
    imported.push_back(std::move(as_imported));
    nodes.push_back(std::move(merged));
  }
  std::vector<OptimisationStep>* steps = options.measure_steps ? &out.steps : nullptr;
  if (steps) steps->push_back({"merge meshes sharing a material", stats_of(imported), stats_of(nodes)});
  run_step(steps, nodes, "merge duplicate vertices", merge_duplicate_vertices);
  run_step(steps, nodes, "remove degenerate/redundant tris", remove_degenerate_and_redundant_triangles);
  run_step(steps, nodes, "vertex cache order", optimise_vertex_cache);
  run_step(steps, nodes, "overdraw order", optimise_overdraw);
  run_step(steps, nodes, "vertex fetch order", optimise_vertex_fetch);

  // Level-of-detail chain over all meshes at once (one error per level for the whole model),
  // errors measured in each mesh's node frame and scaled to the model frame.
  std::vector<formats::ModelMesh> level0;
  std::vector<std::size_t> owner;
  const auto world = world_matrices(source);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    for (const auto& mesh : nodes[n].meshes) {
      level0.push_back(mesh);
      owner.push_back(n);
    }
  const Bounds bounds = model_bounds(source);
  double largest_scale = 1;
  for (const auto& m : world) largest_scale = std::max(largest_scale, max_scale(m));
  const LodChain chain = build_lod_chain(level0, bounds.radius_m / largest_scale, options.lod);
  std::vector<double> errors;
  for (double e : chain.level_errors_m) errors.push_back(e * largest_scale);

  formats::Model& model = out.model;
  model.name = source.name;
  model.kind = source.kind;
  model.materials = source.materials;
  model.textures = source.textures;
  model.lods = lod_switch_distances(errors, bounds.radius_m, options.lod);
  for (auto& lod : model.lods) lod.error_m = round_up(lod.error_m);
  for (std::size_t l = 0; l < chain.levels.size(); ++l) model.lods[l].error_m = round_up(errors[l]);
  for (const SourceNode& node : source.nodes) {
    formats::ModelNode target;
    target.name = node.name;
    target.parent = node.parent;
    target.translation_m = node.translation_m;
    target.rotation = node.rotation;
    target.scale = node.scale;
    target.motion = node.motion;
    target.lod_meshes.resize(chain.levels.size());
    model.nodes.push_back(std::move(target));
  }
  // A mesh a level leaves as it was is stored once and referenced by both levels.
  std::vector<std::uint32_t> previous(level0.size());
  for (std::size_t l = 0; l < chain.levels.size(); ++l) {
    LodLevelReport report;
    for (std::size_t i = 0; i < chain.levels[l].size(); ++i) {
      const formats::ModelMesh& mesh = chain.levels[l][i].mesh;
      report.triangles += mesh.indices.size() / 3;
      report.vertices += mesh.vertices.size();
      if (l == 0 || !(model.meshes[previous[i]] == mesh)) {
        previous[i] = static_cast<std::uint32_t>(model.meshes.size());
        model.meshes.push_back(mesh);
      }
      model.nodes[owner[i]].lod_meshes[l].push_back(previous[i]);
    }
    report.error_m = model.lods[l].error_m;
    report.switch_out_m = model.lods[l].switch_out_m;
    out.lods.push_back(report);
  }
  if (Status status = formats::check_model(model); !status)
    return Error{"model '" + source.name + "' cannot be stored: " + status.error()};
  out.file_bytes = formats::encode_model(model).size();
  return out;
}

std::string format_report(const OptimisedModel& optimised) {
  std::string text;
  for (const auto& step : optimised.steps) text += describe_change(step.name, step.before, step.after) + "\n";
  char line[200];
  for (std::size_t l = 0; l < optimised.lods.size(); ++l) {
    const auto& lod = optimised.lods[l];
    std::snprintf(line, sizeof line, "LOD %zu: %7zu triangles %7zu vertices  error <= %.4f m  drawn to %.0f m\n", l,
                  lod.triangles, lod.vertices, lod.error_m, lod.switch_out_m);
    text += line;
  }
  std::snprintf(line, sizeof line, "bytes: %zu as imported (float vertices, 32-bit indices) -> %zu in the .fvm file\n",
                optimised.source_bytes, optimised.file_bytes);
  text += line;
  return text;
}

std::size_t SourceModel::triangle_count() const {
  std::size_t total = 0;
  for (const auto& mesh : meshes) total += mesh.indices.size() / 3;
  return total;
}

std::size_t SourceModel::vertex_count() const {
  std::size_t total = 0;
  for (const auto& mesh : meshes) total += mesh.vertices.size();
  return total;
}

}  // namespace fvss::pipeline
