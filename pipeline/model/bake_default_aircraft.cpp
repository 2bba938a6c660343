// Build-time helper: writes the default Kitty Hawk 500, optimised exactly as a database build
// would (pipeline/visual/tile_visuals.cpp), to the file named on the command line. fvss-db
// embeds the result (pipeline/model/embed_bytes.cmake), so a build writes these bytes instead
// of recomputing the aircraft's level-of-detail error bounds every time.
#include <cstdio>

#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_file.h"
#include "pipeline/model/model_optimiser.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.fvm\n", argv[0]);
    return 2;
  }
  fvss::pipeline::OptimiseOptions options;
  options.measure_steps = false;
  auto aircraft = fvss::pipeline::optimise_model(fvss::pipeline::make_kitty_hawk(), options);
  if (!aircraft) {
    std::fprintf(stderr, "bake_default_aircraft: error: %s\n", aircraft.error().c_str());
    return 1;
  }
  if (auto written = fvss::pipeline::write_model_file(argv[1], aircraft->model); !written) {
    std::fprintf(stderr, "bake_default_aircraft: error: %s\n", written.error().c_str());
    return 1;
  }
  return 0;
}
