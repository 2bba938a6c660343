// fvss-db convert IN OUT [--bounds W,S,E,N] [--source-crs CRS] [--dted-level N]: the paper's
// chain .img -> .dem -> DTED (.ded), one step at a time; every output is a valid build input.
#include <cstdio>
#include <memory>

#include "pipeline/ingest/dem_convert.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct ConvertCli {
  ConvertOptions options;
  std::string bounds, bounds_crs = "EPSG:4326";
};

int run_convert(const ConvertCli& cli) {
  ConvertOptions o = cli.options;
  if (!cli.bounds.empty()) {
    auto b = parse_bounds(cli.bounds, cli.bounds_crs);
    if (!b) {
      std::fprintf(stderr, "fvss-db: error: %s\n", b.error().c_str());
      return 1;
    }
    o.bounds = *b;
  }
  auto written = convert_dem(o);
  if (!written) {
    std::fprintf(stderr, "fvss-db: error: %s\n", written.error().c_str());
    return 1;
  }
  for (const std::string& f : *written) std::printf("wrote %s\n", f.c_str());
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<ConvertCli>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert an elevation file: .img -> .dem -> DTED (.dt0/.dt1/.dt2/.ded), .tif, .nc");
  cmd->add_option("input", cli->options.input, "Elevation file (any raster GDAL reads)")->required();
  cmd->add_option("output", cli->options.output, "Output file; its extension chooses the format")->required();
  cmd->add_option("--bounds", cli->bounds, "Crop to W,S,E,N (degrees unless --bounds-crs)");
  cmd->add_option("--bounds-crs", cli->bounds_crs, "CRS of --bounds (default EPSG:4326)");
  cmd->add_option("--source-crs", cli->options.source_crs, "CRS of a source that declares none (e.g. EPSG:4326)");
  cmd->add_option("--dted-level", cli->options.dted_level, "DTED level 0, 1 or 2 (default: from the extension or source)")
      ->check(CLI::Range(0, 2));
  cmd->callback([cli, &exit_code] { exit_code = run_convert(*cli); });
}

}  // namespace fvss::pipeline::tool
