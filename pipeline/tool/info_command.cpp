// fvss-db info DB: what a database holds, per level, from its manifest.
#include <cstdio>
#include <memory>
#include <string>

#include "formats/database.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

int run_info(const std::string& dir) {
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
  auto plan = plan_from_manifest(*m);
  if (plan && plan->coverage)
    std::printf("coverage: %llu of the data box's %u x %u finest tiles (none where no source reaches)\n",
                static_cast<unsigned long long>(plan->coverage->finest_count()), plan->finest_tile_columns(),
                plan->finest_tile_rows());
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Show a database's levels: tiles, triangles, bytes and error");
  cmd->add_option("database", *dir, "Database directory")->required();
  cmd->callback([dir, &exit_code] { exit_code = run_info(*dir); });
}

}  // namespace fvss::pipeline::tool
