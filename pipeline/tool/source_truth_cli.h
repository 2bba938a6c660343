// What check and info say about a database against its sources' own samples
// (pipeline/truth): the per-level table, and the tiles that break their budget.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formats/database.h"
#include "formats/result.h"
#include "pipeline/features/feature_set.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/truth/source_error.h"

namespace fvss::pipeline::tool {

struct SourceTruthCli {
  std::vector<std::string> inputs;
  std::string source_crs;
  int threads = 0;
  bool progress = false;
  std::size_t max_listed = 20;
  const ElevationSurface* fill = nullptr;  // the sources as the build resampled them: voids' fill
  // The build's features: inside them and their bands the surface is theirs by design, and the
  // samples there are counted apart (pipeline/assembly/tile_truth.h).
  const FeatureSet* features = nullptr;
};

// The features a database was built with, from the file its manifest names (or `path`, in
// `crs` when given), which must hold the bytes the build read; none when it has none.
Result<std::optional<FeatureSet>> recorded_features(const formats::Database& db, const std::string& path = "",
                                                    const std::string& crs = "");

// Opens the sources in the database's frame and measures every tile against their samples.
Result<truth::TruthReport> measure_source_truth(const formats::Database& db, const SourceTruthCli& cli);

// The per-level table on stdout.
void print_source_truth(const truth::TruthReport& report);

// One line per listed tile over its budget (for stderr).
std::vector<std::string> source_truth_failures(const truth::TruthReport& report);

}  // namespace fvss::pipeline::tool
