#include "pipeline/tool/source_truth_cli.h"

#include <cstdio>

#include "formats/tile_key.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/ingest/feature_reader.h"
#include "pipeline/ingest/sha256.h"

namespace fvss::pipeline::tool {

Result<truth::TruthReport> measure_source_truth(const formats::Database& db, const SourceTruthCli& cli) {
  auto points = truth::SourcePoints::open({cli.inputs, cli.source_crs}, db.manifest().frame);
  if (!points) return points.take_error();
  truth::TruthOptions options{cli.threads, cli.progress, cli.max_listed, {}, {}};
  std::optional<FeatureField> reach;
  if (cli.features) {
    if (!db.manifest().features) return Error{"features were given, but the database was built without any"};
    reach = FeatureField::outlines(*cli.features, db.manifest().features->band_m);
    options.by_design = [&reach](double x, double y) { return reach->reaches({x, y}); };
  } else if (db.manifest().features) {
    return Error{"the database was built with the features of " + db.manifest().features->path +
                 ": the samples under them cannot be told apart without that file"};
  }
  if (cli.fill) {
    const ElevationSurface& surface = *cli.fill;
    const double spacing = db.manifest().levels.back().post_spacing_m;
    options.fill_at = [&surface, spacing](double x, double y) -> Result<double> {
      auto grid = surface.sample({x, y, spacing, 1, 1});
      if (!grid) return grid.take_error();
      return static_cast<double>(grid->heights_m.front());
    };
  }
  return truth::measure_against_sources(db, **points, options);
}

Result<std::optional<FeatureSet>> recorded_features(const formats::Database& db, const std::string& path,
                                                    const std::string& crs) {
  const auto& record = db.manifest().features;
  if (!record) return std::optional<FeatureSet>{};
  const std::string file = path.empty() ? record->path : path;
  auto digest = file_sha256(file);
  if (!digest) return Error{"the database's features: " + digest.error() + " (give --features FILE)"};
  if (*digest != record->sha256)
    return Error{file + " is not the feature file the database was built with (sha256 " + *digest + ", the manifest records " +
                 record->sha256 + ")"};
  const std::string given = crs.empty() ? record->crs : crs;
  auto set = read_features(file, given.empty() ? std::nullopt : std::optional(given), db.manifest().frame);
  if (!set) return set.take_error();
  return std::optional<FeatureSet>(std::move(*set));
}

void print_source_truth(const truth::TruthReport& report) {
  std::printf("error against the source samples (each at its own position in the frame):\n");
  std::printf("%5s %7s %11s %10s %10s %10s %10s %10s %12s\n", "level", "tiles", "samples", "budget_m", "max_m", "p99_m",
              "median_m", "recorded_m", "over_budget");
  for (const auto& l : report.levels)
    std::printf("%5d %7llu %11llu %10.4f %10.4f %10.4f %10.4f %10.4f %12llu\n", l.level,
                static_cast<unsigned long long>(l.tiles), static_cast<unsigned long long>(l.samples), l.budget_m,
                l.max_error_m, l.p99_error_m, l.median_error_m, l.max_recorded_m,
                static_cast<unsigned long long>(l.over_budget));
  std::printf("void pixels (filled, not samples): %llu\n", static_cast<unsigned long long>(report.void_pixels));
  for (const auto& l : report.levels)
    if (l.feature_samples > 0)
      std::printf("  level %d: %llu samples inside features and their bands (the features' surface by design, "
                  "checked against the featured posts)\n",
                  l.level, static_cast<unsigned long long>(l.feature_samples));
  for (const auto& l : report.levels)
    if (l.void_positions > 0)
      std::printf("  level %d: %llu void positions, the surface within %.4f m of the fill there\n", l.level,
                  static_cast<unsigned long long>(l.void_positions), l.max_fill_deviation_m);
}

std::vector<std::string> source_truth_failures(const truth::TruthReport& report) {
  std::vector<std::string> lines;
  for (const auto& miss : report.tiles_over) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s: %.3f m from the source sample at (%.2f, %.2f) m: sample %.3f m, surface %.3f m; budget %.4f m",
                  formats::tile_path(miss.key).c_str(), miss.error_m, miss.sample.x_m, miss.sample.y_m, miss.sample.z_m,
                  miss.surface_m, report.levels[static_cast<std::size_t>(miss.key.level)].budget_m);
    lines.push_back(line);
  }
  if (report.unplaced)
    lines.push_back(std::to_string(report.unplaced) + " source samples inside a tile's square lie on no triangle of it");
  return lines;
}

}  // namespace fvss::pipeline::tool
