// fvss-db probe FILE...: what GDAL sees in each source, before a build.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/ingest/raster_probe.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct ProbeOptions {
  std::vector<std::string> inputs;
  bool range = false;
};

void print_probe(const RasterProbe& p) {
  std::printf("%s\n  driver %s, %d x %d samples of %s, unit '%s'\n", p.path.c_str(), p.driver.c_str(),
              p.width_px, p.height_px, p.sample_type.c_str(), p.vertical_unit.c_str());
  if (p.has_geotransform)
    std::printf("  origin (%.9f, %.9f), post spacing (%.9f, %.9f)\n", p.geotransform[0],
                p.geotransform[3], p.geotransform[1], p.geotransform[5]);
  std::printf("  CRS %s\n", p.crs_wkt.empty() ? "none declared" : "declared");
  if (p.nodata) std::printf("  no-data %g\n", *p.nodata);
}

int run_probe(const ProbeOptions& options) {
  for (const std::string& input : options.inputs) {
    const auto probe = probe_raster(input);
    if (!probe) {
      std::fprintf(stderr, "fvss-db: error: %s\n", probe.error().c_str());
      return 1;
    }
    print_probe(*probe);
    if (!options.range) continue;
    const auto range = elevation_range(input);
    if (!range) {
      std::fprintf(stderr, "fvss-db: error: %s\n", range.error().c_str());
      return 1;
    }
    std::printf("  elevation %.3f .. %.3f over %lld valid samples\n", range->min, range->max,
                range->valid_samples);
  }
  return 0;
}

}  // namespace

void add_probe_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ProbeOptions>();
  CLI::App* cmd = app.add_subcommand("probe", "Show what GDAL reads in elevation files");
  cmd->add_option("inputs", options->inputs, "Elevation files (any raster format GDAL reads)")
      ->required();
  cmd->add_flag("--range", options->range, "Also scan every sample for the exact elevation range");
  cmd->callback([options, &exit_code] { exit_code = run_probe(*options); });
}

}  // namespace fvss::pipeline::tool
