// The runtime terrain's costs: loading one finest-level tile (read + decode + OSG geometry, the
// worker's job; the ground field the worker also builds is reported apart), and level selection
// and the pager's update per frame.
//
// Tile loads run over every finest tile of three databases, page cache warm (the files were
// just written or read): a regular 257 x 257-post analytic grid (the heaviest tile a database
// can hold: 131k triangles), and when ../shared/data is present, fvss-db builds of the real St
// Helens DEM at 10 m posts (rugged) and of the ETOPO5 Shenyang crop with detail at 30 m (the
// demo region). Counters: p50_ms, p95_ms, max_ms over the tiles of one pass; the repetitions
// of `make bench` give their medians.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <osg/MatrixTransform>

#include "formats/height_query.h"
#include "runtime/paging/database_loader.h"
#include "runtime/paging/pager.h"
#include "runtime/paging/prediction.h"
#include "runtime/terrain/tile_geometry.h"
#include "tests/runtime/support/analytic_database.h"
#include "tests/runtime/support/paging_harness.h"

namespace {

namespace fs = std::filesystem;
using fvss::formats::TileKey;
using namespace fvss::paging;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// This thread's CPU time: the figure that holds when the shared machine is loaded.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1;
  return values[std::min(i, values.size() - 1)];
}

const fs::path kScratch = FVSS_BENCH_SCRATCH_DIR;

// Built once into the bench scratch directory; the manifest is written last, so its presence
// means a finished database.
fs::path analytic_257() {
  const fs::path dir = kScratch / "terrain_analytic_257";
  if (!fs::exists(dir / "manifest.json")) {
    fvss::test::AnalyticSpec spec;
    spec.levels = 3;
    spec.posts_per_side = 257;
    spec.root_size_m = 20480;
    spec.height_m = fvss::test::hills_m;
    fs::create_directories(dir);
    fvss::test::write_database(fvss::test::AnalyticDatabase(spec), dir);
  }
  return dir;
}

fs::path fvss_db_build(const std::string& name, const std::string& source, const std::string& options) {
  const fs::path dir = kScratch / name;
  const fs::path input = fs::path(FVSS_SHARED_DATA_DIR) / source;
  if (fs::exists(dir / "manifest.json") || !fs::exists(input)) return dir;
  const std::string command = std::string(FVSS_DB_EXE) + " build '" + input.string() + "' -o '" + dir.string() + "' " + options + " -q";
  if (std::system(command.c_str()) != 0) fs::remove_all(dir);
  return dir;
}

void tile_load(benchmark::State& state, const fs::path& dir) {
  auto database = open_paged_database(dir);
  if (!database) {
    state.SkipWithError(("no database (" + database.error() + ")").c_str());
    return;
  }
  const int finest = database->layout.finest_level();
  std::vector<TileKey> keys;
  for (const auto& column : fs::directory_iterator(dir / "tiles" / std::to_string(finest)))
    for (const auto& file : fs::directory_iterator(column.path()))
      keys.push_back(*fvss::formats::parse_tile_path("tiles/" + std::to_string(finest) + "/" +
                                                      column.path().filename().string() + "/" + file.path().filename().string()));
  std::sort(keys.begin(), keys.end());
  std::vector<double> load_ms, load_cpu_ms, decode_cpu_ms, build_cpu_ms, field_cpu_ms;
  double triangles = 0;
  for (auto _ : state) {
    for (auto* v : {&load_ms, &load_cpu_ms, &decode_cpu_ms, &build_cpu_ms, &field_cpu_ms}) v->clear();
    triangles = 0;
    for (const TileKey& key : keys) {
      const auto start = Clock::now();
      const double cpu0 = thread_cpu_ms();
      auto loaded = database->loader->load(key);
      if (!loaded) {
        state.SkipWithError(loaded.error().c_str());
        return;
      }
      const double cpu1 = thread_cpu_ms();
      auto node = fvss::terrain::build_tile_node(*loaded->tile);
      const double cpu2 = thread_cpu_ms();
      load_ms.push_back(ms_since(start));
      const fvss::formats::TileHeightField field(*loaded->tile);
      field_cpu_ms.push_back(thread_cpu_ms() - cpu2);
      decode_cpu_ms.push_back(cpu1 - cpu0);
      build_cpu_ms.push_back(cpu2 - cpu1);
      load_cpu_ms.push_back(cpu2 - cpu0);
      benchmark::DoNotOptimize(node.get());
      triangles += loaded->tile->mesh.surface_index_count / 3.0;
    }
  }
  state.counters["tiles"] = static_cast<double>(keys.size());
  state.counters["triangles_per_tile"] = triangles / static_cast<double>(keys.size());
  // Read + decode + geometry, wall clock (what a worker takes on this machine, now) and the
  // thread's CPU time (what it takes unshared).
  state.counters["p50_ms"] = percentile(load_ms, 0.50);
  state.counters["p95_ms"] = percentile(load_ms, 0.95);
  state.counters["p50_cpu_ms"] = percentile(load_cpu_ms, 0.50);
  state.counters["p95_cpu_ms"] = percentile(load_cpu_ms, 0.95);
  state.counters["decode_p95_cpu_ms"] = percentile(decode_cpu_ms, 0.95);
  state.counters["build_p95_cpu_ms"] = percentile(build_cpu_ms, 0.95);
  state.counters["ground_field_p95_cpu_ms"] = percentile(field_cpu_ms, 0.95);
}

void BM_TileLoad_Analytic257(benchmark::State& state) { tile_load(state, analytic_257()); }
void BM_TileLoad_StHelens10m(benchmark::State& state) {
  tile_load(state, fvss_db_build("terrain_st_helens_10m", "dem/usgsdem/SainteHelens.dem", "--spacing 10"));
}
void BM_TileLoad_ShenyangDetail30m(benchmark::State& state) {
  tile_load(state, fvss_db_build("terrain_shenyang_30m", "dem/shenyang/etopo5_shenyang_40-44N_120-126E.tif",
                                 "--bounds 123.2,41.6,123.6,42.0 --frame 41.8,123.4 --detail --spacing 30"));
}

// The analytic database of the paging tests.
const fvss::test::AnalyticDatabase& paging_db() { return fvss::test::hills_database(); }

// Everything resident: selection's cost for a pilot's view 300 m above the hills.
void BM_SelectionPerFrame(benchmark::State& state) {
  const fvss::test::AllResident all(paging_db());
  const auto layout = QuadtreeLayout::from_manifest(paging_db().manifest()).value();
  const ViewCamera camera = fvss::test::pilot_view(paging_db(), 4000, 3000, 300, 0.8);
  std::size_t drawn = 0;
  for (auto _ : state) {
    const Selection selection = select_tiles(layout, all, camera, view_frustum(camera), {});
    drawn = selection.drawn.size();
    benchmark::DoNotOptimize(drawn);
  }
  state.counters["drawn"] = static_cast<double>(drawn);
}

// A settled predictive pager: one update with the view, five predicted cameras and the box
// around (selection x 7, eviction ranking, queue rewrite, statistics).
void BM_PagerUpdatePerFrame(benchmark::State& state) {
  PagerOptions options;
  options.deterministic = LoadModel{};
  fvss::test::PagerRig rig = fvss::test::make_rig(paging_db(), options);
  const ViewCamera camera = fvss::test::pilot_view(paging_db(), 4000, 3000, 300, 0.8);
  const auto ahead = predict_cameras(camera, {50, 50, 0}, 0.0, 10.0, 5);
  for (int i = 0; i < 3000; ++i) rig.step(camera, 1.0 / 60, ahead);
  for (auto _ : state) rig.step(camera, 1.0 / 60, ahead);
  state.counters["resident"] = static_cast<double>(rig.pager->stats().tiles_resident);
  state.counters["drawn"] = static_cast<double>(rig.pager->stats().tiles_drawn);
}

}  // namespace

BENCHMARK(BM_TileLoad_Analytic257)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TileLoad_StHelens10m)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TileLoad_ShenyangDetail30m)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SelectionPerFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PagerUpdatePerFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
