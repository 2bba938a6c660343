// fvss-db info DB [--source DEM...]: what a database holds, per level, from its manifest; what
// its recorded errors are measured against; with the sources, the error against their samples
// per level (the measurement of check, pipeline/truth).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "formats/database.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/tool/commands.h"
#include "pipeline/tool/source_truth_cli.h"

namespace fvss::pipeline::tool {
namespace {

struct InfoCli {
  std::string database;
  std::vector<std::string> sources;
  std::string source_crs;
};

// What a level's error_m is the maximum over, as the build recorded it (tile_builder.h).
const char* recorded_against(const formats::Manifest& m) {
  if (m.synthetic_detail) return "the posts (synthetic detail departs from the source samples by design)";
  if (m.vertex_units_per_post > 1)
    return "the posts and every source sample at its own position (the finest level's exact; coarser levels' an upper "
           "bound proven per block of 8 x 8 posts: check --source measures them exactly)";
  if (m.frame.grid_rotation_deg != 0 || m.frame.grid_scale != 1) return "the posts, which are the source's samples";
  return "the posts (check --source measures the source samples)";
}

int run_info(const InfoCli& cli) {
  const std::string& dir = cli.database;
  auto db = formats::Database::open(dir);
  if (!db) {
    std::fprintf(stderr, "fvss-db: error: %s\n", db.error().c_str());
    return 1;
  }
  const formats::Manifest* m = &db->manifest();
  std::printf("%s: database '%s', format %d, by %s\n", dir.c_str(), m->name.c_str(), m->format_version, m->created_by.c_str());
  std::printf("frame: %s\n", m->frame.proj_definition.c_str());
  std::printf("data: %.1f x %.1f m, heights %.2f .. %.2f m; root tile %.1f m, %d x %d posts%s\n",
              m->data_max_x_m - m->data_min_x_m, m->data_max_y_m - m->data_min_y_m, m->min_height_m, m->max_height_m,
              m->root_size_m, m->posts_per_side, m->posts_per_side, m->synthetic_detail ? ", synthetic detail" : "");
  for (const auto& s : m->sources) std::printf("source: %s (%s, sha256 %s)\n", s.path.c_str(), s.driver.c_str(), s.sha256.c_str());
  if (const auto& f = m->features)
    std::printf("features: %llu from %s (sha256 %s), heights %s; %.0f m^2, band %.0f m; %llu posts changed, largest cut "
                "%.2f m, fill %.2f m (the surface there is the features', not the sources'); %llu outline segments are mesh "
                "edges of the finest tiles\n",
                static_cast<unsigned long long>(f->count), f->path.c_str(), f->sha256.c_str(),
                f->fit_to_terrain ? "fitted to the terrain" : "as surveyed", f->area_m2, f->band_m,
                static_cast<unsigned long long>(f->posts), f->max_cut_m, f->max_fill_m, static_cast<unsigned long long>(f->segments));
  std::printf("%5s %7s %11s %12s %10s %11s %10s %10s\n", "level", "tiles", "triangles", "bytes", "spacing_m", "tile_m",
              "budget_m", "error_m");
  std::uint64_t tiles = 0, triangles = 0, bytes = 0;
  for (const auto& l : m->levels) {
    std::printf("%5d %7llu %11llu %12llu %10.3f %11.1f %10.4f %10.4f\n", l.level,
                static_cast<unsigned long long>(l.tile_count), static_cast<unsigned long long>(l.triangle_count),
                static_cast<unsigned long long>(l.bytes), l.post_spacing_m, l.tile_size_m, l.error_budget_m,
                l.max_measured_error_m);
    tiles += l.tile_count;
    triangles += l.triangle_count;
    bytes += l.bytes;
  }
  std::printf("%5s %7llu %11llu %12llu\n", "all", static_cast<unsigned long long>(tiles),
              static_cast<unsigned long long>(triangles), static_cast<unsigned long long>(bytes));
  std::printf("error_m: the largest vertical distance of a level's tiles from %s\n", recorded_against(*m));
  auto plan = plan_from_manifest(*m);
  if (plan && plan->coverage)
    std::printf("coverage: %llu of the data box's %u x %u finest tiles (none where no source reaches)\n",
                static_cast<unsigned long long>(plan->coverage->finest_count()), plan->finest_tile_columns(),
                plan->finest_tile_rows());
  if (!cli.sources.empty()) {
    auto features = recorded_features(*db);
    if (!features) {
      std::fprintf(stderr, "fvss-db: error: %s\n", features.error().c_str());
      return 1;
    }
    auto truth = measure_source_truth(*db, {cli.sources, cli.source_crs, 0, false, 0, nullptr, *features ? &**features : nullptr});
    if (!truth) {
      std::fprintf(stderr, "fvss-db: error: %s\n", truth.error().c_str());
      return 1;
    }
    print_source_truth(*truth);
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<InfoCli>();
  CLI::App* cmd = app.add_subcommand("info", "Show a database's levels: tiles, triangles, bytes and error");
  cmd->add_option("database", cli->database, "Database directory")->required();
  cmd->add_option("--source", cli->sources, "Also measure every level against these sources' own samples");
  cmd->add_option("--source-crs", cli->source_crs, "CRS of sources that declare none (as given to build)");
  cmd->callback([cli, &exit_code] { exit_code = run_info(*cli); });
}

}  // namespace fvss::pipeline::tool
