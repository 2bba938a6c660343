// fvss-db check DB [--source INPUT... [--against samples|posts|both]]: proves the database
// sound, or lists its first failures. With sources, every tile is measured against what the
// database promises (DESIGN.md, "Error"):
//  - samples (the default): the sources' own samples, each at its position transformed into
//    the frame, read from the files (pipeline/truth); a tile farther from one than its level's
//    budget fails the check. A database with synthetic detail departs from them by design: the
//    figures are shown, not held to the budget.
//  - posts: the error the build recorded, re-measured against the sources resampled afresh on
//    the database's finest posts (in the database's own frame and data extent, from the
//    manifest), so the re-measured posts are the ones the build meshed.
// A database built with --features: its outlines are checked as mesh edges, and its posts
// re-measured with the features laid in afresh, from the file the manifest names (or
// --features), whose bytes must be the ones the build read; the source samples inside the
// features and their bands are the features' by design, counted apart and held to nothing.
#include <cstdio>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "formats/database.h"
#include "pipeline/check/db_check.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/tool/commands.h"
#include "pipeline/tool/source_truth_cli.h"

namespace fvss::pipeline::tool {
namespace {

struct CheckCli {
  std::string database;
  SurfaceOptions sources;
  std::size_t max_failures = 20;
  int threads = 0;
  bool quiet = false;
  std::string features;      // default: the file the manifest names
  std::string features_crs;  // as given to build
  std::string against = "samples";
  bool posts() const { return against != "samples"; }
  bool samples() const { return against != "posts"; }
};

int fail(const std::string& message) {
  std::fprintf(stderr, "fvss-db: error: %s\n", message.c_str());
  return 1;
}

Result<std::unique_ptr<ElevationSurface>> open_sources(const CheckCli& cli) {
  auto db = formats::Database::open(cli.database);
  if (!db) return db.take_error();
  const formats::Manifest* m = &db->manifest();
  SurfaceOptions o = cli.sources;
  o.frame = m->frame.proj_definition;
  o.bounds = RegionBounds{m->data_min_x_m, m->data_min_y_m, m->data_max_x_m, m->data_max_y_m, "frame"};
  return open_surface(o);
}

// The source-sample measurement: its table on stdout, its failures on stderr; false when a
// tile breaks its budget (or the sources cannot be read).
bool check_against_samples(const CheckCli& cli, const FeatureSet* features, std::uint64_t* failures, bool* held) {
  auto db = formats::Database::open(cli.database);
  if (!db) return fail(db.error()), false;
  // The fill at the voids comes from the sources resampled as the build did (not the tiles).
  auto fill = open_sources(cli);
  if (!fill) return fail(fill.error()), false;
  auto report = measure_source_truth(*db, {cli.sources.inputs, cli.sources.source_crs, cli.threads, !cli.quiet,
                                           cli.max_failures, fill->get(), features});
  if (!report) return fail(report.error()), false;
  print_source_truth(*report);
  if (db->manifest().synthetic_detail) {
    std::printf("synthetic detail: the surface departs from the source samples by design; not held to the budgets\n");
    *held = false;
    return true;
  }
  *held = true;
  for (const auto& line : source_truth_failures(*report)) std::fprintf(stderr, "fvss-db: check: %s\n", line.c_str());
  *failures = report->tiles_over_count + (report->unplaced ? 1 : 0);
  return *failures == 0;
}

// The features the database was built with, read from their file (none when it has none).
Result<std::optional<FeatureSet>> read_recorded_features(const CheckCli& cli) {
  auto db = formats::Database::open(cli.database);
  if (!db) return std::optional<FeatureSet>{};  // check_database says why it is no database
  return recorded_features(*db, cli.features, cli.features_crs);
}

int run_check(const CheckCli& cli) {
  auto features = read_recorded_features(cli);
  if (!features) return fail(features.error());
  std::unique_ptr<ElevationSurface> surface;
  if (!cli.sources.inputs.empty() && cli.posts()) {
    auto opened = open_sources(cli);
    if (!opened) return fail(opened.error());
    surface = std::move(*opened);
  }
  CheckOptions options;
  options.sources = surface.get();
  options.features = *features ? &**features : nullptr;
  options.threads = cli.threads;
  options.max_failures = cli.max_failures;
  options.progress = !cli.quiet;
  auto report = check_database(cli.database, options);
  if (!report) return fail(report.error());
  if (!report->ok()) {
    for (const auto& f : report->failures) std::fprintf(stderr, "fvss-db: check: %s\n", f.c_str());
    return fail(cli.database + ": " + std::to_string(report->failure_count) + " failures (the first " +
                std::to_string(report->failures.size()) + " listed above)");
  }
  bool held_to_samples = false;
  if (!cli.sources.inputs.empty() && cli.samples()) {
    std::uint64_t over = 0;
    if (!check_against_samples(cli, *features ? &**features : nullptr, &over, &held_to_samples)) {
      if (over == 0) return 1;
      return fail(cli.database + ": " + std::to_string(over) +
                  " tiles break their error budget against the source samples (the first listed above)");
    }
  }
  std::printf("%s: sound: %llu tiles decode with valid checksums and references, %llu shared borders identical, "
              "skirts present",
              cli.database.c_str(), static_cast<unsigned long long>(report->tiles_checked),
              static_cast<unsigned long long>(report->borders_compared));
  if (surface)
    std::printf(", %llu tiles re-measured against the sources within their recorded error",
                static_cast<unsigned long long>(report->tiles_remeasured));
  if (held_to_samples) std::printf(", every tile within its budget of the source samples");
  if (*features)
    std::printf(", %llu feature outline segments exact edges of the finest meshes",
                static_cast<unsigned long long>(report->outline_segments_checked));
  std::printf("\n");
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<CheckCli>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a database: references, checksums, borders, skirts, error");
  cmd->add_option("database", cli->database, "Database directory")->required();
  cmd->add_option("--source", cli->sources.inputs, "The build's elevation inputs: re-measure every tile's error");
  cmd->add_option("--source-crs", cli->sources.source_crs, "CRS of sources that declare none (as given to build)");
  cmd->add_flag("--detail", cli->sources.detail.enabled, "The build added fractal detail (as given to build)");
  cmd->add_option("--detail-spacing", cli->sources.detail.spacing_m, "As given to build");
  cmd->add_option("--seed", cli->sources.detail.seed, "As given to build");
  cmd->add_option("--roughness", cli->sources.detail.roughness, "As given to build");
  cmd->add_option("--against", cli->against,
                  "With --source: measure against the source samples (default), the resampled posts, or both")
      ->check(CLI::IsMember({"samples", "posts", "both"}));
  cmd->add_option("--features", cli->features, "The build's --features file, when it is no longer where the manifest says");
  cmd->add_option("--features-crs", cli->features_crs, "CRS of --features when the file declares none (default: the build's)");
  cmd->add_option("--max-failures", cli->max_failures, "Failures listed at most (default 20)");
  cmd->add_option("--threads", cli->threads, "Worker threads (default: one per core)");
  cmd->add_flag("-q,--quiet", cli->quiet, "No progress on stderr");
  cmd->callback([cli, &exit_code] { exit_code = run_check(*cli); });
}

}  // namespace fvss::pipeline::tool
