// The formats figures: read + decode of a finest-level tile (257 x 257 posts simplified to
// 16k triangles; target well under 5 ms at p95), encode, bytes per triangle, height-field
// build and height queries per second. `make bench` runs it with repetitions; medians are the
// figures to report.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include <time.h>

#include "formats/database.h"
#include "formats/height_query.h"
#include "formats/manifest_io.h"
#include "formats/tile_codec.h"
#include "tests/formats/manifest_fixtures.h"
#include "tests/formats/tile_fixtures.h"

using namespace fvss::formats;
namespace fs = std::filesystem;

namespace {

constexpr int kPosts = 257;
constexpr std::size_t kTriangles = 16000;

const Tile& finest_tile() {
  static const Tile tile = [] {
    Tile t = fvss::test::terrain_tile(kPosts, kTriangles, 42);
    canonicalise_triangle_rotation(t.mesh);  // as the pipeline writes them
    return t;
  }();
  return tile;
}

// A one-tile database in the bench scratch directory, written once.
const fs::path& database_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(FVSS_BENCH_SCRATCH_DIR) / "formats_bench_db";
    fs::create_directories(d / "tiles/8/77");
    Manifest manifest = fvss::test::sample_manifest();
    manifest.posts_per_side = kPosts;
    std::ofstream(d / "manifest.json") << write_manifest_json(manifest);
    const auto bytes = encode_tile(finest_tile());
    std::ofstream(d / tile_path(finest_tile().key), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return d;
  }();
  return dir;
}

double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec * 1e3 + now.tv_nsec * 1e-6;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}

void BM_ReadAndDecodeTile(benchmark::State& state) {
  const auto db = Database::open(database_dir());
  if (!db) {
    state.SkipWithError(db.error().c_str());
    return;
  }
  // Wall time per call, and the thread's CPU time per call: on a loaded machine the wall p95
  // measures preemption, the CPU p95 the work itself.
  std::vector<double> wall_ms, cpu_ms;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_ms();
    auto tile = db->read_tile(finest_tile().key);
    benchmark::DoNotOptimize(tile);
    cpu_ms.push_back(thread_cpu_ms() - cpu_start);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!tile) state.SkipWithError(tile.error().c_str());
  }
  state.counters["p50_ms"] = percentile(wall_ms, 0.50);
  state.counters["p95_ms"] = percentile(wall_ms, 0.95);
  state.counters["p95_cpu_ms"] = percentile(cpu_ms, 0.95);
  state.counters["triangles"] = finest_tile().mesh.surface_index_count / 3.0;
}
BENCHMARK(BM_ReadAndDecodeTile)->Unit(benchmark::kMicrosecond);

void BM_DecodeTile(benchmark::State& state) {
  const auto bytes = encode_tile(finest_tile());
  for (auto _ : state) benchmark::DoNotOptimize(decode_tile(bytes));
  state.counters["file_bytes"] = static_cast<double>(bytes.size());
  state.counters["bytes_per_triangle"] = static_cast<double>(bytes.size()) / (finest_tile().mesh.surface_index_count / 3.0);
  state.counters["bytes_per_vertex"] = static_cast<double>(bytes.size()) / finest_tile().mesh.vertices.size();
}
BENCHMARK(BM_DecodeTile)->Unit(benchmark::kMicrosecond);

void BM_EncodeTile(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(encode_tile(finest_tile()));
}
BENCHMARK(BM_EncodeTile)->Unit(benchmark::kMicrosecond);

void BM_EncodeTileNotCanonical(benchmark::State& state) {
  const Tile tile = fvss::test::terrain_tile(kPosts, kTriangles, 42);
  std::size_t size = 0;
  for (auto _ : state) size = encode_tile(tile).size();
  state.counters["bytes_per_triangle"] = static_cast<double>(size) / (tile.mesh.surface_index_count / 3.0);
}
BENCHMARK(BM_EncodeTileNotCanonical)->Unit(benchmark::kMicrosecond);

void BM_BuildHeightField(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(TileHeightField(finest_tile()));
}
BENCHMARK(BM_BuildHeightField)->Unit(benchmark::kMicrosecond);

void BM_HeightQuery(benchmark::State& state) {
  const Tile& tile = finest_tile();
  const TileHeightField field(tile);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> along(0, tile.size_m());
  std::vector<std::pair<double, double>> points(4096);
  for (auto& p : points) p = {tile.origin_x_m + along(rng), tile.origin_y_m + along(rng)};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, y] = points[i++ & 4095];
    benchmark::DoNotOptimize(field.height_at(x, y));
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HeightQuery);

void BM_GroundSample(benchmark::State& state) {
  const Tile& tile = finest_tile();
  const TileHeightField field(tile);
  double e = 0;
  for (auto _ : state) {
    e = e > tile.size_m() - 1 ? 0 : e + 0.7;  // a gear rolling east along a row
    benchmark::DoNotOptimize(field.sample_local(e, tile.size_m() / 3));
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GroundSample);

}  // namespace

BENCHMARK_MAIN();
