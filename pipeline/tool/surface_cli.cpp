#include "pipeline/tool/surface_cli.h"

namespace fvss::pipeline::tool {

void add_surface_options(CLI::App& cmd, SurfaceCli& cli, bool inputs_required) {
  auto* in = cmd.add_option("inputs", cli.options.inputs, "Elevation files, directories or glob patterns");
  if (inputs_required) in->required();
  cmd.add_option("--bounds", cli.bounds, "Region W,S,E,N (degrees unless --bounds-crs)");
  cmd.add_option("--bounds-crs", cli.bounds_crs, "CRS of --bounds (EPSG:4326 by default; 'frame' for the frame)");
  cmd.add_option("--source-crs", cli.options.source_crs, "CRS of sources that declare none (e.g. EPSG:4326)");
  cmd.add_option("--frame", cli.options.frame,
                 "Database frame: LAT,LON (transverse Mercator there) or a projected CRS in metres");
  cmd.add_flag("--detail", cli.options.detail.enabled,
               "Add deterministic fractal detail where the source is coarser than --detail-spacing");
  cmd.add_option("--detail-spacing", cli.options.detail.spacing_m, "Finest detail cell in metres (default 30)");
  cmd.add_option("--seed", cli.options.detail.seed, "Seed of the fractal detail (default 1)");
  cmd.add_option("--roughness", cli.options.detail.roughness, "Detail amplitude per metre of local relief (default 0.2)")
      ->check(CLI::Range(0.0, 2.0));
}

Result<SurfaceOptions> surface_options(const SurfaceCli& cli) {
  SurfaceOptions o = cli.options;
  if (!cli.bounds.empty()) {
    auto b = parse_bounds(cli.bounds, cli.bounds_crs);
    if (!b) return b.take_error();
    o.bounds = *b;
  }
  return o;
}

}  // namespace fvss::pipeline::tool
