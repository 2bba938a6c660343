// fvss-db check: proves what a database promises, from its files alone or with its sources.
//  - the manifest parses and its geometry is a valid plan; every tile the plan has data for
//    is reached from the root through child references, and each reference resolves to a
//    file that decodes with valid checksums and holds the key its path names;
//  - every tile's geometry is its level's (origin, spacing, post step, budget), its recorded
//    error is within budget, and the manifest's per-level figures are the tiles' sums;
//  - same-level neighbours have identical border vertices (position and decoded height, bit
//    for bit) and every border edge has its skirt, at least the required depth deep;
//  - given the sources, every tile's error is re-measured against every finest sample it
//    covers (sampled afresh from the sources, not from the build's cache) and is within what
//    the tile records;
//  - built with features: every finest tile's feature outlines are exact edges of its mesh, and
//    (with the sources) the errors are re-measured against the sources with the features laid
//    in afresh from the vector file, whose change must be the one the manifest records
//    (feature_audit.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/features/feature_set.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

struct CheckOptions {
  const ElevationSurface* sources = nullptr;  // re-measure errors when given
  // The vector features the database records (manifest "features"), read from their file.
  const FeatureSet* features = nullptr;
  int threads = 0;
  std::size_t max_failures = 20;
  bool progress = false;
};

struct CheckReport {
  std::vector<std::string> failures;  // the first max_failures, in plan order
  std::uint64_t failure_count = 0;
  std::uint64_t tiles_checked = 0;
  std::uint64_t borders_compared = 0;
  std::uint64_t tiles_remeasured = 0;
  std::uint64_t outline_segments_checked = 0;  // feature outline segments found as mesh edges
  double worst_remeasured_over_recorded_m = 0;  // max of (re-measured - recorded), <= 0 when sound
  bool ok() const { return failure_count == 0; }
};

// Fails (Error) only when the database cannot be examined at all (no readable manifest).
Result<CheckReport> check_database(const std::string& dir, const CheckOptions& options);

}  // namespace fvss::pipeline
