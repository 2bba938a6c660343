// Sampling throughput of the elevation surface (posts per second), the way the build asks for
// it: row strips of the whole width, 64 rows at a time, at the source's own spacing, in the
// automatic frame (so every post is reprojected), on one and on two threads. Inputs: the St
// Helens USGS DEM (shared data; 2.7% voids, so the void fill runs) and a synthetic 8193 x 8193
// GeoTIFF made once with the synth code into the bench scratch directory. Peak memory is what
// /usr/bin/time -v reports for a run; the benchmark itself prints rates only.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>

#include "pipeline/ingest/fractal_synth.h"
#include "pipeline/ingest/open_surface.h"

namespace {

namespace fs = std::filesystem;
using fvss::pipeline::ElevationSurface;

constexpr int kStripRows = 64;

std::string synthetic_8193() {
  const fs::path dir(FVSS_BENCH_SCRATCH_DIR);
  fs::create_directories(dir);
  const fs::path path = dir / "synth_8193_seed1.tif";
  if (!fs::exists(path)) {
    fvss::pipeline::SynthOptions o;
    o.output = path.string();
    o.size = 8193;
    if (auto st = fvss::pipeline::write_synthetic_dem(o, nullptr); !st) std::fprintf(stderr, "%s\n", st.error().c_str());
  }
  return path.string();
}

const ElevationSurface* surface_for(const std::string& path, bool detail) {
  static std::mutex mutex;
  static std::vector<std::pair<std::string, std::unique_ptr<ElevationSurface>>> opened;
  std::lock_guard lock(mutex);
  const std::string key = path + (detail ? "+detail" : "");
  for (auto& [k, s] : opened)
    if (k == key) return s.get();
  fvss::pipeline::SurfaceOptions o;
  o.inputs = {path};
  o.detail.enabled = detail;
  if (detail) {  // ETOPO5 over the Shenyang demo region, detail down to 30 m
    o.source_crs = "EPSG:4326";
    o.bounds = fvss::pipeline::parse_bounds("122.4,41.3,124.4,42.3", "").value();
  }
  auto s = open_surface(o);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return nullptr;
  }
  opened.emplace_back(key, std::move(s.value()));
  return opened.back().second.get();
}

// Strips are shared out to the benchmark's threads in turn, as the build's workers take them.
void sample_strips(benchmark::State& state, const ElevationSurface* surface, double spacing_m) {
  if (!surface) {
    state.SkipWithError("input missing");
    return;
  }
  const auto& i = surface->info();
  const int columns = static_cast<int>((i.data_max_x_m - i.data_min_x_m) / spacing_m) + 1;
  const int rows = static_cast<int>((i.data_max_y_m - i.data_min_y_m) / spacing_m) + 1;
  const int strips = (rows + kStripRows - 1) / kStripRows;
  long long posts = 0;
  int strip = state.thread_index();
  for (auto _ : state) {
    const int row0 = (strip % strips) * kStripRows;
    const fvss::pipeline::GridWindow w{i.data_min_x_m, i.data_min_y_m + row0 * spacing_m, spacing_m, columns,
                                       std::min(kStripRows, rows - row0)};
    auto g = surface->sample(w);
    if (!g) {
      state.SkipWithError(g.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(g->heights_m.data());
    posts += static_cast<long long>(w.columns) * w.rows;
    strip += state.threads();
  }
  state.SetItemsProcessed(posts);
  state.counters["posts/s"] = benchmark::Counter(static_cast<double>(posts), benchmark::Counter::kIsRate);
}

void BM_SaintHelens(benchmark::State& state) {
  const fs::path path = fs::path(FVSS_SHARED_DATA_DIR) / "dem/usgsdem/SainteHelens.dem";
  if (!fs::exists(path)) {
    state.SkipWithError("../shared/data/dem/usgsdem/SainteHelens.dem is absent");
    return;
  }
  const ElevationSurface* s = surface_for(path.string(), false);
  sample_strips(state, s, s ? s->info().native_spacing_m : 30.0);
}

void BM_Synthetic8193(benchmark::State& state) {
  const ElevationSurface* s = surface_for(synthetic_8193(), false);
  sample_strips(state, s, s ? s->info().native_spacing_m : 30.0);
}

void BM_Etopo5ShenyangDetail30m(benchmark::State& state) {
  const ElevationSurface* s = surface_for("/usr/share/ferret-vis/data/etopo5.cdf", true);
  sample_strips(state, s, 30.0);
}

}  // namespace

BENCHMARK(BM_SaintHelens)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Synthetic8193)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Etopo5ShenyangDetail30m)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
