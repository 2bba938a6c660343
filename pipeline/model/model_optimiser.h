// SourceModel -> formats::Model, measured step by step (mesh_stats.h): meshes sharing a
// material within a node merged (fewer draw calls), vertices quantised and duplicates merged,
// degenerate and repeated triangles removed, then meshoptimizer's vertex-cache, overdraw and
// vertex-fetch orders, and finally the level-of-detail chain (lod_chain.h) with its measured
// errors and switch distances. Deterministic.
#pragma once

#include <string>
#include <vector>

#include "formats/model.h"
#include "formats/result.h"
#include "pipeline/model/lod_chain.h"
#include "pipeline/model/mesh_stats.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

struct OptimiseOptions {
  LodOptions lod;
  // Measure every step (OptimisedModel::steps; the overdraw analysis is most of the cost
  // outside the LOD chain). A database build, which prints no report, turns it off.
  bool measure_steps = true;
};

struct OptimisationStep {
  std::string name;
  MeshStats before;
  MeshStats after;
};

struct LodLevelReport {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  double error_m = 0;
  double switch_out_m = 0;
};

struct OptimisedModel {
  formats::Model model;
  std::vector<OptimisationStep> steps;
  std::vector<LodLevelReport> lods;
  std::size_t source_bytes = 0;  // the imported meshes as float vertices and 32-bit indices
  std::size_t file_bytes = 0;    // the encoded .fvm file
};

// Fails when the model has no triangles, or its structure breaks formats' rules (check_model).
Result<OptimisedModel> optimise_model(const SourceModel& source, const OptimiseOptions& options = {});

// The report as text, one line per step and per level, as `fvss-db model` prints it.
std::string format_report(const OptimisedModel& optimised);

}  // namespace fvss::pipeline
