// fvss-db synth -o FILE --size N [--seed S] [--format GTiff|HFA|USGSDEM]: a fractal DEM of any
// size, for tests and scale benchmarks.
#include <cstdio>
#include <cmath>
#include <memory>

#include "pipeline/common/progress.h"
#include "pipeline/ingest/fractal_synth.h"
#include "pipeline/tool/commands.h"

namespace fvss::pipeline::tool {
namespace {

struct SynthCli {
  SynthOptions options;
  std::string centre;
  bool quiet = false;
};

int run_synth(SynthCli& cli) {
  if (!cli.centre.empty()) {
    char tail = 0;
    if (std::sscanf(cli.centre.c_str(), "%lf,%lf%c", &cli.options.centre_lat_deg, &cli.options.centre_lon_deg, &tail) != 2) {
      std::fprintf(stderr, "fvss-db: error: --centre '%s' must be LAT,LON\n", cli.centre.c_str());
      return 1;
    }
  }
  Progress progress("synthesising " + cli.options.output, "rows", cli.options.size, !cli.quiet);
  const Status st = write_synthetic_dem(cli.options, [&](double done) {
    progress.update(std::llround(done * cli.options.size));
  });
  if (!st) {
    std::fprintf(stderr, "fvss-db: error: %s\n", st.error().c_str());
    return 1;
  }
  progress.finish();
  std::printf("%s: %d x %d samples, %g m apart, fractal (seed %llu)\n", cli.options.output.c_str(), cli.options.size,
              cli.options.size, cli.options.spacing_m, static_cast<unsigned long long>(cli.options.seed));
  return 0;
}

}  // namespace

void add_synth_command(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<SynthCli>();
  CLI::App* cmd = app.add_subcommand("synth", "Write a synthetic fractal DEM (GeoTIFF, HFA or USGS DEM)");
  cmd->add_option("-o,--output", cli->options.output, "Output file (.tif, .img or .dem)")->required();
  cmd->add_option("--size", cli->options.size, "Samples per side (e.g. 8193)")->required();
  cmd->add_option("--seed", cli->options.seed, "Seed (default 1): the same seed gives the same file");
  cmd->add_option("--format", cli->options.format, "GTiff, HFA or USGSDEM (default: from the extension)");
  cmd->add_option("--spacing", cli->options.spacing_m, "Sample spacing in metres (default 30)");
  cmd->add_option("--centre", cli->centre, "LAT,LON of the centre (default 41.8,123.4: Shenyang)");
  cmd->add_flag("-q,--quiet", cli->quiet, "No progress on stderr");
  cmd->callback([cli, &exit_code] { exit_code = run_synth(*cli); });
}

}  // namespace fvss::pipeline::tool
