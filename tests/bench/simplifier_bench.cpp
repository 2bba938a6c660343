// The simplifier comparison behind pipeline/mesh/greedy_mesher.h: on the finest level of the
// St Helens 4096 x 4096 resample (the build's own tiles, 257 x 257 posts), the triangles each
// simplifier needs so that every tile's exactly measured maximum vertical error is within
// 0.5, 1, 2 and 5 m, and the thread-seconds it takes. RTIN and meshoptimizer do not bound
// that error themselves: each tile searches (bisection, 10 steps) for the largest threshold
// whose measured error is within budget. meshoptimizer's collapses work in 3-D and fold the
// mesh over in plan view (clockwise triangles: not a height field, its vertical error is not
// even defined); its figures are counted with folded triangles turned back, and the folded
// tiles reported. It is slow (a 131k-triangle collapse per bisection step), so the table is
// computed on every 8th tile, the same tiles for all three, and then greedy insertion and
// RTIN on all tiles. Prints a table; run by `make bench`.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <vector>

#include <meshoptimizer.h>

#include "pipeline/assembly/sample_cache.h"
#include "pipeline/assembly/tile_builder.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/mesh/error_measure.h"
#include "tests/bench/alternative_simplifiers.h"
#include "tests/bench/bench_inputs.h"

namespace fvss::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

struct Totals {
  std::atomic<std::uint64_t> triangles{0};
  std::atomic<std::uint64_t> failed_tiles{0};
  std::atomic<std::uint64_t> folded_tiles{0};
  double thread_seconds = 0;
  std::mutex mutex;
};

// Turns clockwise triangles counter-clockwise (so the measurement sees their samples) and says
// whether there were any: a height-field triangulation has none.
bool unfold(mesh::SimpleMesh& m) {
  bool folded = false;
  for (std::size_t k = 0; k < m.triangles.size(); k += 3) {
    if (mesh::orient(m.points[m.triangles[k]], m.points[m.triangles[k + 1]], m.points[m.triangles[k + 2]]) >= 0) continue;
    std::swap(m.triangles[k + 1], m.triangles[k + 2]);
    folded = true;
  }
  return folded;
}

struct Found {
  std::uint64_t triangles = 0;  // 0: no threshold tried held the budget
  bool folded = false;
};

template <class MakeMesh>
Found search_threshold(const SampleGrid& grid, const mesh::TileSamples& samples, double budget, double hi, int steps,
                       MakeMesh&& make) {
  double lo = 0;
  Found best;
  for (int step = 0; step < steps; ++step) {
    const double t = step == 0 ? hi : 0.5 * (lo + hi);
    mesh::SimpleMesh m = make(t);
    const bool folded = unfold(m);
    auto e = mesh::measure_mesh_error(grid, samples, m.points, m.triangles);
    if (e.ok() && e->max_error_m <= budget) {
      best = {m.triangles.size() / 3, folded};
      if (step == 0) break;
      lo = t;
    } else {
      hi = t;
    }
  }
  return best;
}

int run() {
  auto input = bench::saint_helens_4096();
  if (!input) return std::fprintf(stderr, "simplifier_bench: %s\n", input.error().c_str()), 1;
  SurfaceOptions so;
  so.inputs = {*input};
  auto surface = open_surface(so);
  if (!surface) return std::fprintf(stderr, "simplifier_bench: %s\n", surface.error().c_str()), 1;
  WorkerPool pool(2);
  std::printf("simplifier comparison: finest level of %s, 257 x 257-post tiles, exact max vertical error\n", input->c_str());
  std::printf("%-22s %8s %6s %12s %10s %7s %7s\n", "simplifier", "budget_m", "tiles", "triangles", "thread_s",
              "failed", "folded");
  for (double budget : {0.5, 1.0, 2.0, 5.0}) {
    auto plan = make_plan((*surface)->info(), {std::nullopt, budget});
    if (!plan) return std::fprintf(stderr, "simplifier_bench: %s\n", plan.error().c_str()), 1;
    auto cache = SampleCache::create(**surface, *plan, bench::scratch_dir() + "/simplifier_samples.f32", *single_process_cluster(), pool, nullptr);
    if (!cache) return std::fprintf(stderr, "simplifier_bench: %s\n", cache.error().c_str()), 1;
    auto params = level_params(*plan, plan->finest_level, cache->height_range().min_m, cache->height_range().max_m);
    const auto all = plan->tiles_of_level(plan->finest_level);
    std::vector<formats::TileKey> subset;
    for (std::size_t k = 0; k < all.size(); k += 8) subset.push_back(all[k]);
    const std::pair<const char*, const std::vector<formats::TileKey>*> runs[] = {
        {"greedy insertion", &subset}, {"RTIN", &subset}, {"meshopt edge collapse", &subset},
        {"greedy insertion", &all}, {"RTIN", &all}};
    for (const auto& [name, tiles] : runs) {
      const auto& keys = *tiles;
      Totals totals;
      const std::string which = name;
      Status s = pool.run(static_cast<std::int64_t>(keys.size()), [&](std::int64_t k) -> Status {
        const auto& key = keys[static_cast<std::size_t>(k)];
        const auto start = Clock::now();
        Found found;
        const mesh::TileSamples samples{plan->first_column(key), plan->first_row(key), kTileIntervals};
        if (which == "greedy insertion") {
          auto built = build_tile(*plan, *params, *cache, key);
          if (!built) return built.take_error();
          found.triangles = built->tile.mesh.surface_index_count / 3;
        } else {
          auto block = read_block(*cache, samples.first_column, samples.first_row, kTileIntervals + 1, kTileIntervals + 1);
          if (!block) return block.take_error();
          const mesh::GridTile grid{kTileIntervals, block->heights_m};
          if (which == "RTIN") {
            const mesh::Rtin rtin(grid);
            found = search_threshold(*cache, samples, params->budget_m, params->budget_m, 10,
                                     [&](double t) { return rtin.mesh(t, params->height_step_m); });
          } else {
            std::vector<float> pos;
            for (std::int32_t v = 0; v <= kTileIntervals; ++v)
              for (std::int32_t u = 0; u <= kTileIntervals; ++u)
                pos.insert(pos.end(), {float(u * plan->spacing_m), float(v * plan->spacing_m), grid.at(u, v)});
            const float scale = meshopt_simplifyScale(pos.data(), pos.size() / 3, 12);
            found = search_threshold(*cache, samples, params->budget_m, 2 * params->budget_m / scale, 8, [&](double t) {
              return mesh::meshopt_edge_collapse(grid, plan->spacing_m, static_cast<float>(t), params->height_step_m);
            });
          }
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        if (found.triangles == 0) ++totals.failed_tiles;
        if (found.folded) ++totals.folded_tiles;
        totals.triangles += found.triangles;
        std::lock_guard lock(totals.mutex);
        totals.thread_seconds += seconds;
        return Ok{};
      });
      if (!s) return std::fprintf(stderr, "simplifier_bench: %s\n", s.error().c_str()), 1;
      std::printf("%-22s %8.1f %6zu %12llu %10.2f %7llu %7llu\n", name, budget, keys.size(),
                  static_cast<unsigned long long>(totals.triangles.load()), totals.thread_seconds,
                  static_cast<unsigned long long>(totals.failed_tiles.load()),
                  static_cast<unsigned long long>(totals.folded_tiles.load()));
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace
}  // namespace fvss::pipeline

int main() { return fvss::pipeline::run(); }
