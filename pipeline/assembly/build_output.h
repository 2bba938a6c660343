// The output directory of a build: refusing to overwrite anything that is not ours, and the
// state that lets `--resume` tell whether a half-built directory was made by the same plan.
#pragma once

#include <string>

#include "formats/result.h"
#include "pipeline/plan/quadtree_plan.h"

namespace fvss::pipeline {

// What identifies a build: plan geometry, budgets, sources and their checksums, versions.
std::string build_fingerprint(const QuadtreePlan& plan);

// Fresh build: the directory is created (or must be empty); its state is written.
// Resume: the directory must hold an unfinished build of the same fingerprint.
Status prepare_output(const std::string& dir, const std::string& fingerprint, bool resume);

}  // namespace fvss::pipeline
