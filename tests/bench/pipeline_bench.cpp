// The database build end to end, as a user runs it: each iteration is one `fvss-db build`
// child process (both cores, progress off) from the input file to the finished database.
// Counters per run (`make bench` reports medians of 5):
//   samples_per_s   source samples (the input raster's width x height) / wall time of the child
//   peak_rss_MiB    the child's peak resident set (wait4's ru_maxrss)
//   cpu_s           the child's user + system CPU seconds: on a machine shared with other
//                   work, samples / (cpu_s / 2) is what both cores would give uncontended
//   finest_tris     triangles of the finest level (deterministic)
// Inputs (made once in bench-scratch, see bench_inputs.h): St Helens 4096 x 4096 (at
// --max-error 0.5, 1, 2 and 5 m), a synthetic 8193 x 8193 DEM from `fvss-db synth` (1 m) and
// St Helens itself (327 x 468, default budget).
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/manifest_io.h"
#include "tests/bench/bench_inputs.h"

namespace {

namespace fs = std::filesystem;

struct ChildRun {
  int exit_code = -1;
  double seconds = 0;
  double peak_rss_mib = 0;
  double cpu_seconds = 0;
};

ChildRun run_child(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  ChildRun run;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return run;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  run.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  run.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  return run;
}

std::uint64_t finest_triangles(const fs::path& db) {
  auto text = fvss::formats::read_file(db / "manifest.json", fvss::formats::kMaxManifestBytes);
  if (!text) return 0;
  auto m = fvss::formats::parse_manifest_json(std::string(text->begin(), text->end()));
  return m ? m->levels.back().triangle_count : 0;
}

fvss::Result<std::string> synthetic_8193() {
  const std::string out = fvss::bench::scratch_dir() + "/synth_8193.tif";
  if (fs::exists(out)) return out;
  const ChildRun r = run_child({FVSS_DB_EXE, "synth", "-o", out, "--size", "8193", "--seed", "7"});
  if (r.exit_code != 0) return fvss::Error{"fvss-db synth failed"};
  return out;
}

void build_bench(benchmark::State& state, fvss::Result<std::string> input, double samples, std::vector<std::string> options) {
  if (!input) {
    state.SkipWithError(input.error().c_str());
    return;
  }
  const fs::path db = fs::path(fvss::bench::scratch_dir()) / "pipeline_bench_db";
  ChildRun run;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(db);
    state.ResumeTiming();
    std::vector<std::string> args{FVSS_DB_EXE, "build", *input, "-o", db.string(), "-q"};
    args.insert(args.end(), options.begin(), options.end());
    run = run_child(args);
    if (run.exit_code != 0) {
      state.SkipWithError("fvss-db build failed");
      return;
    }
    state.SetIterationTime(run.seconds);
  }
  state.counters["samples_per_s"] = samples / run.seconds;
  state.counters["peak_rss_MiB"] = run.peak_rss_mib;
  state.counters["cpu_s"] = run.cpu_seconds;
  state.counters["finest_tris"] = static_cast<double>(finest_triangles(db));
}

void saint_helens_4096(benchmark::State& state) {
  build_bench(state, fvss::bench::saint_helens_4096(), 4096.0 * 4096.0,
              {"--max-error", std::to_string(state.range(0) / 10.0)});
}

void synthetic_8193_at_1m(benchmark::State& state) {
  build_bench(state, synthetic_8193(), 8193.0 * 8193.0, {"--max-error", "1"});
}

void saint_helens_native(benchmark::State& state) {
  build_bench(state, fvss::bench::saint_helens_source(), 327.0 * 468.0, {});
}

}  // namespace

// Max error in decimetres: 0.5, 1, 2, 5 m.
BENCHMARK(saint_helens_4096)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(synthetic_8193_at_1m)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(saint_helens_native)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
