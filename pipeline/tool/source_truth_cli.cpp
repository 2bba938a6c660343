#include "pipeline/tool/source_truth_cli.h"

#include <cstdio>

#include "formats/tile_key.h"

namespace fvss::pipeline::tool {

Result<truth::TruthReport> measure_source_truth(const formats::Database& db, const SourceTruthCli& cli) {
  auto points = truth::SourcePoints::open({cli.inputs, cli.source_crs}, db.manifest().frame);
  if (!points) return points.take_error();
  truth::TruthOptions options{cli.threads, cli.progress, cli.max_listed, {}};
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
