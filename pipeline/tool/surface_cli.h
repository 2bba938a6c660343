// The command-line options that choose an elevation surface, shared by every subcommand that
// reads sources (build, check, ...): the inputs and how to place them.
//   INPUT...                 files, directories or glob patterns
//   --bounds W,S,E,N         the region (degrees, or --bounds-crs units)
//   --bounds-crs CRS         CRS of --bounds (default EPSG:4326; "frame" = the frame's metres)
//   --source-crs CRS         CRS for sources that declare none (ETOPO5: EPSG:4326)
//   --frame LAT,LON|CRS      the database frame (default: transverse Mercator centred on the region)
//   --detail                 fractal detail where the source is coarser than --detail-spacing
//   --detail-spacing M, --seed S, --roughness R
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "formats/result.h"
#include "pipeline/ingest/open_surface.h"

namespace fvss::pipeline::tool {

struct SurfaceCli {
  SurfaceOptions options;
  std::string bounds;
  std::string bounds_crs = "EPSG:4326";
};

// Adds the options to `cmd`; `inputs_required` adds INPUT... as required positionals.
void add_surface_options(CLI::App& cmd, SurfaceCli& cli, bool inputs_required = true);

// The options as the surface needs them (parses --bounds).
Result<SurfaceOptions> surface_options(const SurfaceCli& cli);

}  // namespace fvss::pipeline::tool
