#include "pipeline/check/db_check.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "formats/database.h"
#include "formats/tile_key.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/check/feature_audit.h"
#include "pipeline/check/surface_grid.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/features/feature_graph.h"
#include "pipeline/check/tile_audit.h"
#include "pipeline/common/progress.h"
#include "pipeline/common/worker_pool.h"

namespace fvss::pipeline {
namespace fs = std::filesystem;
namespace {

struct TileResult {
  bool loaded = false;
  std::uint64_t outline_segments = 0;
  TileAudit audit;
  std::uint64_t bytes = 0;
  double recorded_error_m = 0;
  std::vector<std::string> child_paths;
};

// A re-measured error may exceed the recorded one only by rounding: the recorded value is the
// build's double maximum rounded up to a float, but the sources may be resampled at
// coordinates computed another way (a window origin plus i spacings), which can move a float
// height by an ulp: 2 ulps of float32 at the largest height, plus 1 micrometre.
double remeasure_tolerance_m(const formats::Manifest& m) {
  return 1e-6 + std::ldexp(std::max(std::abs(m.min_height_m), std::abs(m.max_height_m)), -22);
}

// The tile as formats::Database reads it for every client (key and posts checked), then audited.
TileResult examine(const formats::Database& db, const formats::TileKey& key, const QuadtreePlan& plan,
                   const SampleGrid* sources, const FeatureGraph* outlines) {
  TileResult r;
  auto tile = db.read_tile(key, &r.bytes);
  if (!tile) {
    // The database names the file; the report already does.
    const std::string prefix = formats::tile_path(key) + ": ";
    const std::string& error = tile.error();
    r.audit.failures.push_back(error.starts_with(prefix) ? error.substr(prefix.size()) : error);
    return r;
  }
  r.loaded = true;
  r.recorded_error_m = tile->measured_error_m;
  r.child_paths = tile->child_paths;
  r.audit = audit_tile(*tile, plan, sources);
  if (outlines) {
    for (std::string& f : outline_failures(*tile, *outlines, plan)) r.audit.failures.push_back(std::move(f));
    if (const TileFeatures* in = outlines->tile(key.x, key.y); in && key.level == plan.finest_level)
      r.outline_segments = in->segments.size();
  }
  return r;
}

class Failures {
 public:
  Failures(CheckReport& report, std::size_t limit) : report_(report), limit_(limit) {}
  void add(const std::string& what) {
    ++report_.failure_count;
    if (report_.failures.size() < limit_) report_.failures.push_back(what);
  }

 private:
  CheckReport& report_;
  std::size_t limit_;
};

void check_references(const QuadtreePlan& plan, const formats::Manifest& m, const std::vector<formats::TileKey>& keys,
                      const std::vector<TileResult>& results, Failures& failures) {
  if (m.root_tile != formats::tile_path({0, 0, 0})) failures.add("manifest: root tile is " + m.root_tile);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!results[k].loaded) continue;
    std::vector<std::string> expected;
    for (const auto& child : plan.children_with_data(keys[k])) expected.push_back(formats::tile_path(child));
    if (results[k].child_paths != expected)
      failures.add(formats::tile_path(keys[k]) + ": child references differ from the tiles the plan has data for");
  }
}

void check_orphans(const fs::path& root, const std::set<std::string>& planned, Failures& failures) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root / "tiles", ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string rel = fs::relative(it->path(), root).generic_string();
    if (!planned.count(rel)) failures.add(rel + ": a file no tile references");
  }
}

void check_borders(const std::vector<formats::TileKey>& keys, const std::vector<TileResult>& results, Failures& failures,
                   CheckReport& report) {
  std::map<formats::TileKey, std::size_t> index;
  for (std::size_t k = 0; k < keys.size(); ++k) index[keys[k]] = k;
  auto compare = [&](std::size_t a, const formats::TileKey& other, bool east) {
    const auto it = index.find(other);
    if (it == index.end() || !results[a].loaded || !results[it->second].loaded) return;
    ++report.borders_compared;
    const TileAudit &x = results[a].audit, &y = results[it->second].audit;
    if ((east ? x.east : x.north) != (east ? y.west : y.south))
      failures.add(formats::tile_path(keys[a]) + " and " + formats::tile_path(other) + ": shared " +
                   (east ? "east-west" : "north-south") + " border vertices differ");
  };
  for (std::size_t k = 0; k < keys.size(); ++k) {
    compare(k, {keys[k].level, keys[k].x + 1, keys[k].y}, true);
    compare(k, {keys[k].level, keys[k].x, keys[k].y + 1}, false);
  }
}

void check_level_sums(const formats::Manifest& m, const std::vector<formats::TileKey>& keys,
                      const std::vector<TileResult>& results, Failures& failures) {
  std::vector<formats::LevelInfo> sums(m.levels.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    auto& s = sums[static_cast<std::size_t>(keys[k].level)];
    ++s.tile_count;
    s.triangle_count += results[k].audit.triangles;
    s.bytes += results[k].bytes;
    s.max_measured_error_m = std::max(s.max_measured_error_m, results[k].recorded_error_m);
  }
  if (m.tile_count != keys.size())
    failures.add("manifest: " + std::to_string(m.tile_count) + " tiles listed, the plan has " + std::to_string(keys.size()));
  for (std::size_t l = 0; l < sums.size(); ++l) {
    const auto &s = sums[l], &r = m.levels[l];
    if (s.tile_count != r.tile_count || s.triangle_count != r.triangle_count || s.bytes != r.bytes ||
        s.max_measured_error_m != r.max_measured_error_m)
      failures.add("manifest: level " + std::to_string(l) + " figures differ from its tiles'");
  }
}

}  // namespace

Result<CheckReport> check_database(const std::string& dir, const CheckOptions& options) {
  const fs::path root(dir);
  auto db = formats::Database::open(root);
  if (!db) {
    std::error_code ec;
    if (fs::exists(root / kBuildStateDir, ec) && !fs::exists(root / kManifestFile, ec))
      return Error{dir + " is an unfinished build (no manifest.json): finish it with fvss-db build --resume"};
    return db.take_error();
  }
  const formats::Manifest* manifest = &db->manifest();
  auto plan = plan_from_manifest(*manifest);
  if (!plan) return Error{dir + "/manifest.json: " + plan.error()};

  std::vector<formats::TileKey> keys;
  for (int level = 0; level <= plan->finest_level; ++level)
    for (const auto& key : plan->tiles_of_level(level)) keys.push_back(key);
  std::optional<SurfaceSampleGrid> sources;
  if (options.sources) sources.emplace(*options.sources, *plan);
  // Features: laid afresh over the re-sampled sources, their outlines placed on the lattice.
  CheckReport report;
  Failures failures(report, options.max_failures);
  std::optional<FeatureField> field;
  std::optional<FeaturedGrid> featured;
  std::optional<FeatureGraph> outlines;
  if (manifest->features && !options.features)
    failures.add("manifest: built with the features of " + manifest->features->path +
                 ", which were not given: their outlines and surfaces go unchecked");
  if (options.features && !manifest->features) failures.add("features were given, but the database was built without any");
  if (options.features && manifest->features) {
    const GridPlacement placement{plan->origin_x_m, plan->origin_y_m, plan->spacing_m, plan->grid_columns, plan->grid_rows};
    if (sources) {
      auto made = FeatureField::make(*options.features, *sources, placement, manifest->features->band_m,
                                     manifest->features->fit_to_terrain ? FeatureHeights::kFitToTerrain
                                                                        : FeatureHeights::kSurveyed);
      if (!made) return made.take_error();
      field = std::move(*made);
      featured.emplace(*sources, *field);
      const FeatureChange& c = field->change();
      const formats::FeatureRecord& r = *manifest->features;
      if (c.posts != r.posts || std::abs(c.max_cut_m - r.max_cut_m) > 1e-3 || std::abs(c.max_fill_m - r.max_fill_m) > 1e-3)
        failures.add("manifest: the features change " + std::to_string(c.posts) + " posts (cut " + std::to_string(c.max_cut_m) +
                     " m, fill " + std::to_string(c.max_fill_m) + " m), the manifest records " + std::to_string(r.posts) +
                     " (cut " + std::to_string(r.max_cut_m) + " m, fill " + std::to_string(r.max_fill_m) + " m)");
    } else {
      field = FeatureField::outlines(*options.features);
    }
    const FeatureLattice lattice{plan->origin_x_m, plan->origin_y_m, plan->vertex_unit_m(), plan->tile_units(plan->finest_level),
                                 plan->finest_tile_columns(), plan->finest_tile_rows()};
    auto graph = FeatureGraph::make(*field, sources ? &*sources : nullptr, placement, lattice);
    if (!graph) return graph.take_error();
    outlines = std::move(*graph);
  }
  const SampleGrid* measured = featured ? static_cast<const SampleGrid*>(&*featured) : sources ? &*sources : nullptr;

  std::vector<TileResult> results(keys.size());
  Progress progress("checking", "tiles", static_cast<std::int64_t>(keys.size()), options.progress);
  std::atomic<std::int64_t> done{0};
  WorkerPool pool(options.threads);
  Status ran = pool.run(static_cast<std::int64_t>(keys.size()), [&](std::int64_t k) -> Status {
    results[static_cast<std::size_t>(k)] =
        examine(*db, keys[static_cast<std::size_t>(k)], *plan, measured, outlines ? &*outlines : nullptr);
    progress.update(++done);
    return Ok{};
  });
  if (!ran) return ran.take_error();
  progress.finish();

  const double tolerance = remeasure_tolerance_m(*manifest);
  report.worst_remeasured_over_recorded_m = -std::numeric_limits<double>::infinity();
  std::set<std::string> planned;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string path = formats::tile_path(keys[k]);
    planned.insert(path);
    for (const auto& f : results[k].audit.failures) failures.add(path + ": " + f);
    if (results[k].loaded) ++report.tiles_checked;
    report.outline_segments_checked += results[k].outline_segments;
    const double remeasured = results[k].audit.remeasured_error_m;
    if (remeasured < 0) continue;
    ++report.tiles_remeasured;
    const double over = remeasured - results[k].recorded_error_m;
    report.worst_remeasured_over_recorded_m = std::max(report.worst_remeasured_over_recorded_m, over);
    if (over > tolerance)
      failures.add(path + ": re-measured error " + std::to_string(remeasured) + " m exceeds the recorded " +
                   std::to_string(results[k].recorded_error_m) + " m");
  }
  check_references(*plan, *manifest, keys, results, failures);
  check_orphans(root, planned, failures);
  check_borders(keys, results, failures, report);
  check_level_sums(*manifest, keys, results, failures);
  return report;
}

}  // namespace fvss::pipeline
