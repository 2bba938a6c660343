// Paging over the shipped routes (data/routes) and the Shenyang demo database (`make
// demo-database`): each route with both pagers in deterministic mode at the config's budget
// (late tiles, late time, peak resident, evictions, latency, and how much faster than real time
// the headless run goes: the median of three runs); the smallest budget with the fewest late
// tiles (zero for the predictive pager) for each pager on the fast route; and the read + decode time of the
// finest level's tiles (thread CPU time and wall time, the median over five passes of each
// pass's p50/p95).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <vector>

#include "runtime/flight/app_config.h"
#include "runtime/measure/headless_run.h"
#include "runtime/paging/database_loader.h"

namespace {

namespace fs = std::filesystem;
using namespace fvss;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

measure::HeadlessResult fly(const measure::HeadlessRoute& route, paging::PagerPolicy policy,
                            std::optional<std::uint64_t> budget) {
  measure::HeadlessOptions o;
  o.deterministic = true;
  o.policy = policy;
  o.budget_bytes = budget;
  o.warn = [](const std::string& line) { std::fprintf(stderr, "paging_bench: %s\n", line.c_str()); };
  return measure::run_headless(route, o).value();
}

const char* name_of(paging::PagerPolicy p) { return p == paging::PagerPolicy::kReactive ? "reactive" : "predictive"; }

void routes_at_default_budget(const std::map<std::string, measure::HeadlessRoute>& routes) {
  std::printf("\n%-26s %-10s %6s %8s %9s %9s %9s %8s %8s %8s %10s\n", "route", "pager", "late", "late_s", "peak_MiB",
              "rss_MiB", "evictions", "lat_p50", "lat_p95", "lat_p99", "x_realtime");
  for (const auto& [file, route] : routes)
    for (auto policy : {paging::PagerPolicy::kPredictive, paging::PagerPolicy::kReactive}) {
      std::vector<double> speed;
      nlohmann::ordered_json s;
      for (int run = 0; run < 3; ++run) {
        const auto result = fly(route, policy, std::nullopt);
        s = measure::headless_summary(result);
        speed.push_back(s["machine"]["faster_than_real_time"].get<double>());
      }
      const auto& p = s["paging"];
      std::printf("%-26s %-10s %6ld %8.3f %9.1f %9.1f %9ld %8.2f %8.2f %8.2f %10.1f\n", file.c_str(), name_of(policy),
                  p["late_tiles"].get<long>(), p["late_time_total_s"].get<double>(),
                  p["peak_resident_bytes"].get<double>() / 1048576, s["machine"]["peak_rss_bytes"].get<double>() / 1048576,
                  p["evictions"].get<long>(), p["latency_ms"]["p50"].get<double>(), p["latency_ms"]["p95"].get<double>(),
                  p["latency_ms"]["p99"].get<double>(), median(speed));
      std::fflush(stdout);
    }
}

// Late tiles fall as the budget grows (more stays resident) down to what the pager's latency
// leaves (a reactive pager asks for a tile only once the view needs it, so it is late at any
// budget). Bisection over whole MiB for the smallest budget reaching that floor; the budget
// below it is flown to show the floor is not reached there.
void smallest_budget_at_floor(const measure::HeadlessRoute& route, const std::string& file) {
  for (auto policy : {paging::PagerPolicy::kPredictive, paging::PagerPolicy::kReactive}) {
    const auto late_at = [&](std::uint64_t mib) {
      return fly(route, policy, mib << 20).flight->pager().stats().late_episodes;
    };
    std::uint64_t lo = 1, hi = 1024;
    const std::uint64_t floor = late_at(hi);
    if (late_at(lo) == floor) hi = lo;
    while (hi - lo > 1) {
      const std::uint64_t mid = (lo + hi) / 2;
      (late_at(mid) == floor ? hi : lo) = mid;
    }
    std::printf("%s %s: %llu late tiles at 1024 MiB; the smallest budget with that few: %llu MiB (%llu late at %llu MiB)\n",
                file.c_str(), name_of(policy), static_cast<unsigned long long>(floor), static_cast<unsigned long long>(hi),
                static_cast<unsigned long long>(hi > 1 ? late_at(hi - 1) : floor), static_cast<unsigned long long>(hi - 1));
    std::fflush(stdout);
  }
}

void finest_tile_loads(const fs::path& database) {
  auto db = paging::open_paged_database(database).value();
  const int finest = db.layout.finest_level();
  std::vector<formats::TileKey> keys;
  for (const auto& entry : fs::directory_iterator(database / "tiles" / std::to_string(finest)))
    for (const auto& file : fs::directory_iterator(entry.path()))
      keys.push_back({finest, static_cast<std::uint32_t>(std::stoul(entry.path().filename().string())),
                      static_cast<std::uint32_t>(std::stoul(file.path().stem().string()))});
  std::sort(keys.begin(), keys.end());
  std::vector<double> cpu_p50, cpu_p95, wall_p50, wall_p95;
  for (int pass = 0; pass < 5; ++pass) {
    std::vector<double> cpu, wall;
    for (const formats::TileKey& key : keys) {
      const double c0 = thread_cpu_s();
      const auto w0 = std::chrono::steady_clock::now();
      const auto tile = db.loader->load(key);
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
      cpu.push_back((thread_cpu_s() - c0) * 1000);
      if (!tile) std::fprintf(stderr, "paging_bench: %s\n", tile.error().c_str());
    }
    cpu_p50.push_back(percentile(cpu, 0.5));
    cpu_p95.push_back(percentile(cpu, 0.95));
    wall_p50.push_back(percentile(wall, 0.5));
    wall_p95.push_back(percentile(wall, 0.95));
  }
  std::printf("\nfinest level %d, %zu tiles, read + decode (page cache warm), median of 5 passes:\n"
              "  thread CPU p50 %.2f ms, p95 %.2f ms; wall p50 %.2f ms, p95 %.2f ms\n",
              finest, keys.size(), median(cpu_p50), median(cpu_p95), median(wall_p50), median(wall_p95));
}

}  // namespace

int main() {
  const fs::path source = FVSS_SOURCE_DIR;
  const fs::path database = source / "out/db/shenyang";
  if (!fs::exists(database / "manifest.json")) {
    std::printf("paging_bench: no Shenyang demo database at %s (`make demo-database` builds it): nothing measured\n",
                database.string().c_str());
    return 0;
  }
  flight::AppConfig config = flight::load_app_config(source / "data/configs/shenyang.json").value();
  config.database = database;
  std::map<std::string, measure::HeadlessRoute> routes;
  for (const auto& entry : fs::directory_iterator(source / "data/routes"))
    if (entry.path().extension() == ".json") {
      auto route = measure::load_route(config, entry.path());
      if (!route) {
        std::printf("paging_bench: %s not flown: %s\n", entry.path().filename().c_str(), route.error().c_str());
        continue;
      }
      routes.emplace(entry.path().filename().string(), std::move(*route));
    }
  std::printf("paging_bench: %zu routes over %s, deterministic (2 ms a tile + 100 MB/s), default budget %llu MiB\n",
              routes.size(), database.string().c_str(), static_cast<unsigned long long>(config.paging.budget_bytes >> 20));
  finest_tile_loads(database);
  routes_at_default_budget(routes);
  std::printf("\n");
  smallest_budget_at_floor(routes.at("fast_500kmh.json"), "fast_500kmh.json");
  // The same waypoints flown by the F-16's flight model (its DAVE-ML models are in ../shared).
  if (routes.count("fast_500kmh_f16.json"))
    smallest_budget_at_floor(routes.at("fast_500kmh_f16.json"), "fast_500kmh_f16.json");
  return 0;
}
