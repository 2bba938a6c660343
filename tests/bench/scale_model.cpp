// Scaling past this machine, by simulation (issue 15): a real build's per-tile costs
// (DB/build-log.json, "tile_costs") replayed through a model of the distributed build's
// scheduler on 16 to 4096 ranks for an input of --samples samples.
//
// The model, stated so its figures can be judged:
//  - The input is the logged one grown to --samples: the finest tiles are as many times more,
//    each costing what a logged finest tile costs (the logged ones cycled through, so their
//    spread is kept), and the quadtree gains the levels that takes.
//  - Today's design: a tile's cost depends on its depth below the root of the logged build. A
//    coarse tile streams every finest sample under it, so where the grown tree has tiles coarser
//    than the logged root, each costs the logged root's cost times 4 per extra level, and every
//    coarse tile reads 4 bytes per sample under it from the shared filesystem. Tiles have no
//    dependencies: the critical path is the one longest tile, the root.
//  - Coarse from children (a design not built: issue 14's next step): a coarse tile costs what
//    the logged level just above the finest costs per tile, reads only its four children, and
//    starts when they are done; the critical path is one tile per level.
//  - The scheduler as mpi_cluster.h builds it: rank 0 hands out one item per request, in the
//    build's order (coarse first today; finest first for the children design), to the first
//    free worker; each hand-out takes --latency-us of rank 0's time. A unit reads at its rank's
//    link (--link-gb-s), and the whole job cannot finish before the filesystem
//    (--bandwidth-gb-s) has delivered every unit's bytes: the wall time is the longer of the
//    scheduled one and that.
//  - The resampling before the tiles: the logged resampling CPU-seconds grown with the samples,
//    spread evenly, plus reading the sources (2 bytes a sample) and writing the cache (4).
// Prints one line per rank count and writes CSV for the plot (make bench-scale).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <queue>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

struct Logged {
  int finest_level = 0;
  double samples = 0;
  double resample_cpu_s = 0;
  std::map<int, std::vector<double>> cost_by_depth;  // depth above the finest level (0 = finest)
  double mean_tile_bytes = 0;
};

struct Options {
  std::string log;
  double samples = 1e11;
  int threads_per_rank = 1;
  double bandwidth_bytes_s = 10e9;
  double link_bytes_s = 2e9;  // one rank's own link to the filesystem
  double latency_s = 50e-6;
  std::string csv;
};

struct Unit {
  double cpu_s = 0;
  double read_bytes = 0;
  int depth = 0;
  std::int64_t parent = -1;  // children design: the unit that waits for this one
};

struct Prediction {
  double wall_s = 0, work_s = 0, critical_s = 0;
};

Logged read_log(const std::string& path) {
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in);
  Logged log;
  log.finest_level = j.at("finest_level").get<int>();
  log.samples = j.at("source_samples").get<double>();
  double threads = 0;  // the resampling's wall time kept every thread of every rank busy
  for (const auto& rank : j.at("per_rank")) threads += rank.at("threads").get<double>();
  log.resample_cpu_s = j.at("resample_seconds").get<double>() * threads;
  double bytes = 0, tiles = 0;
  for (const auto& t : j.at("tile_costs")) {
    if (t.at(5).get<int>()) continue;  // kept, not built: no cost logged
    log.cost_by_depth[log.finest_level - t.at(0).get<int>()].push_back(t.at(3).get<double>());
    bytes += t.at(4).get<double>(), tiles += 1;
  }
  log.mean_tile_bytes = tiles > 0 ? bytes / tiles : 0;
  return log;
}

// The grown input's tiles, coarse first (today's hand-out order), with their costs.
std::vector<Unit> grow(const Logged& log, double samples, bool children_design, int& levels) {
  const auto& finest = log.cost_by_depth.at(0);
  const double finest_tiles = static_cast<double>(finest.size()) * samples / log.samples;
  // The quadtree over that many finest tiles: a square of side 2^depth finest tiles.
  const int depth = std::max(0, static_cast<int>(std::ceil(0.5 * std::log2(std::max(finest_tiles, 1.0)))));
  levels = depth + 1;
  const double side_tiles = std::sqrt(finest_tiles);
  const double samples_per_finest = samples / finest_tiles;
  std::vector<Unit> units;
  const auto logged_cost = [&](int d, std::size_t i) {
    if (children_design) {
      const auto& near = log.cost_by_depth.count(1) ? log.cost_by_depth.at(1) : finest;
      return d == 0 ? finest[i % finest.size()] : near[i % near.size()];
    }
    const int top = log.cost_by_depth.rbegin()->first;  // the logged root's depth
    if (d <= top) {
      const auto& at = log.cost_by_depth.at(d);
      return at[i % at.size()];
    }
    return log.cost_by_depth.at(top)[0] * std::pow(4.0, d - top);
  };
  // Level by level from the root; a level of depth d has ceil(side / 2^d)^2 tiles.
  std::vector<std::int64_t> first_of_depth(static_cast<std::size_t>(depth) + 2, 0);
  for (int d = depth; d >= 0; --d) {
    const auto per_side = static_cast<std::int64_t>(std::ceil(side_tiles / std::pow(2.0, d)));
    first_of_depth[static_cast<std::size_t>(d)] = static_cast<std::int64_t>(units.size());
    for (std::int64_t k = 0; k < per_side * per_side; ++k) {
      Unit u;
      u.depth = d;
      u.cpu_s = logged_cost(d, static_cast<std::size_t>(k));
      const double under = samples_per_finest * std::pow(4.0, d);
      u.read_bytes = children_design && d > 0 ? 4 * log.mean_tile_bytes : 4.0 * under;  // four children's tiles, or the samples
      if (children_design && d < depth) {
        const std::int64_t x = k % per_side, y = k / per_side;
        const auto parent_side = static_cast<std::int64_t>(std::ceil(side_tiles / std::pow(2.0, d + 1)));
        u.parent = first_of_depth[static_cast<std::size_t>(d) + 1] + (y / 2) * parent_side + x / 2;
      }
      units.push_back(u);
    }
  }
  if (children_design) {  // finest first: reverse the order, parents' indices with it
    const auto n = static_cast<std::int64_t>(units.size());
    std::reverse(units.begin(), units.end());
    for (Unit& u : units)
      if (u.parent >= 0) u.parent = n - 1 - u.parent;
  }
  return units;
}

Prediction simulate(const Logged& log, const Options& o, int ranks, bool children_design, int& levels) {
  const std::vector<Unit> units = grow(log, o.samples, children_design, levels);
  const int workers = ranks * o.threads_per_rank;
  const double share = o.link_bytes_s;
  double all_bytes = 0;
  Prediction p;
  // Resampling: even split, compute plus source reads and cache writes.
  const double resample = log.resample_cpu_s * o.samples / log.samples / workers + 6.0 * o.samples / o.bandwidth_bytes_s;
  std::vector<int> waiting(units.size(), 0);
  for (const Unit& u : units)
    if (u.parent >= 0) ++waiting[static_cast<std::size_t>(u.parent)];
  std::vector<double> ready_at(units.size(), 0);
  // Workers free at, earliest first; items handed out in order once ready (a dependent item
  // waits for its children, the ones after it may pass it).
  std::priority_queue<double, std::vector<double>, std::greater<double>> free_at;
  for (int w = 0; w < workers; ++w) free_at.push(resample);
  double dispatcher = resample, end = resample;
  std::vector<double> done(units.size(), 0);
  std::vector<std::size_t> order(units.size());
  for (std::size_t i = 0; i < units.size(); ++i) order[i] = i;
  // Children design: items become ready bottom-up; handing out in order (finest first) is then
  // the topological order, so each item's children are handed out before it.
  for (std::size_t i : order) {
    const Unit& u = units[i];
    const double worker = free_at.top();
    free_at.pop();
    dispatcher = std::max(dispatcher, worker) + o.latency_s;
    const double start = std::max(dispatcher, ready_at[i]);
    const double duration = u.cpu_s + u.read_bytes / share;
    done[i] = start + duration;
    p.work_s += duration;
    all_bytes += u.read_bytes;
    end = std::max(end, done[i]);
    free_at.push(done[i]);
    if (u.parent >= 0) ready_at[static_cast<std::size_t>(u.parent)] = std::max(ready_at[static_cast<std::size_t>(u.parent)], done[i]);
  }
  p.wall_s = std::max(end, resample + all_bytes / o.bandwidth_bytes_s);
  p.work_s += resample * workers;
  // Critical path: the longest chain of dependent units (one unit today).
  std::vector<double> chain(units.size(), 0);
  for (std::size_t i = 0; i < units.size(); ++i) {
    chain[i] += units[i].cpu_s + units[i].read_bytes / share;
    if (units[i].parent >= 0) {
      auto& up = chain[static_cast<std::size_t>(units[i].parent)];
      up = std::max(up, chain[i]);
    }
    p.critical_s = std::max(p.critical_s, chain[i]);
  }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--samples") o.samples = std::atof(next().c_str());
    else if (a == "--threads-per-rank") o.threads_per_rank = std::atoi(next().c_str());
    else if (a == "--bandwidth-gb-s") o.bandwidth_bytes_s = 1e9 * std::atof(next().c_str());
    else if (a == "--link-gb-s") o.link_bytes_s = 1e9 * std::atof(next().c_str());
    else if (a == "--latency-us") o.latency_s = 1e-6 * std::atof(next().c_str());
    else if (a == "--csv") o.csv = next();
    else o.log = a;
  }
  if (o.log.empty() || o.threads_per_rank < 1 || o.samples <= 0 || o.bandwidth_bytes_s <= 0) {
    std::fprintf(stderr, "usage: scale_model BUILD-LOG.json [--samples 1e11] [--threads-per-rank 1] "
                         "[--bandwidth-gb-s 10] [--link-gb-s 2] [--latency-us 50] [--csv OUT]\n");
    return 2;
  }
  const Logged log = read_log(o.log);
  std::FILE* csv = o.csv.empty() ? nullptr : std::fopen(o.csv.c_str(), "w");
  if (csv) std::fprintf(csv, "ranks,design,wall_s,efficiency,critical_s\n");
  std::printf("scale_model: %s (%.3g samples, %zu finest tiles logged) grown to %.3g samples; %d thread(s) per rank, "
              "filesystem %.3g GB/s, %.3g GB/s a rank, %.0f us a hand-out\n",
              o.log.c_str(), log.samples, log.cost_by_depth.at(0).size(), o.samples, o.threads_per_rank,
              o.bandwidth_bytes_s / 1e9, o.link_bytes_s / 1e9, o.latency_s * 1e6);
  std::printf("%6s  %-22s %12s %11s %14s\n", "ranks", "design", "wall_s", "efficiency", "critical_s");
  for (int ranks = 16; ranks <= 4096; ranks *= 2)
    for (bool children : {false, true}) {
      int levels = 0;
      const Prediction p = simulate(log, o, ranks, children, levels);
      const double efficiency = p.work_s / (p.wall_s * ranks * o.threads_per_rank);
      const char* design = children ? "coarse-from-children*" : "today";
      std::printf("%6d  %-22s %12.0f %10.1f%% %14.1f   (%d levels)\n", ranks, design, p.wall_s, 100 * efficiency,
                  p.critical_s, levels);
      if (csv) std::fprintf(csv, "%d,%s,%.3f,%.4f,%.3f\n", ranks, children ? "children" : "today", p.wall_s, efficiency, p.critical_s);
    }
  std::printf("* a model of a design not built yet (issue 14's coarse tiles proven through their children)\n");
  if (csv) std::fclose(csv);
  return 0;
}
