// A build run as its own process, so a test can kill it mid-build (SIGKILL: no cleanup runs)
// and then resume what it left. Usage: terrain_build_child OUTPUT_DIR SIZE_POSTS THREADS [--resume]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pipeline/assembly/build_driver.h"
#include "tests/pipeline/analytic_surface.h"

int main(int argc, char** argv) {
  if (argc < 4) return 2;
  const int posts = std::atoi(argv[2]);
  const fvss::test::AnalyticSurface surface((posts - 1) * 10.0, (posts - 1) * 10.0, 10.0,
                                            fvss::test::rugged_terrain(800, 12, 7));
  fvss::pipeline::BuildOptions options;
  options.output_dir = argv[1];
  options.plan.max_error_m = 0.5;
  options.threads = std::atoi(argv[3]);
  options.resume = argc > 4 && std::string(argv[4]) == "--resume";
  options.progress = false;
  options.created_by = "terrain_build_child";
  options.name = "child";
  const auto report = fvss::pipeline::build_database(surface, options);
  if (!report) {
    std::fprintf(stderr, "terrain_build_child: error: %s\n", report.error().c_str());
    return 1;
  }
  std::printf("built %lld kept %lld\n", static_cast<long long>(report->tiles_built), static_cast<long long>(report->tiles_kept));
  std::printf("resample %.2f s\n", report->resample_seconds);
  for (std::size_t l = 0; l < report->verification_rounds.size(); ++l)
    std::printf("level %zu: %.2f CPU-s, %llu tiles, %lld verification rounds, %llu triangles\n", l, report->level_cpu_seconds[l],
                static_cast<unsigned long long>(report->manifest.levels[l].tile_count),
                static_cast<long long>(report->verification_rounds[l]),
                static_cast<unsigned long long>(report->manifest.levels[l].triangle_count));
  return 0;
}
