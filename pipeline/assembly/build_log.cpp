#include "pipeline/assembly/build_log.h"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fvss::pipeline {

ProcessIo process_io() {
  ProcessIo io;
  std::ifstream in("/proc/self/io");
  std::string key;
  std::uint64_t value = 0;
  while (in >> key >> value) {
    if (key == "rchar:") io.read_bytes = value;
    if (key == "wchar:") io.written_bytes = value;
  }
  return io;
}

std::uint64_t peak_rss_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports kibibytes
}

ProcessIo operator-(const ProcessIo& end, const ProcessIo& start) {
  return {end.read_bytes - start.read_bytes, end.written_bytes - start.written_bytes};
}

std::string RankLog::json() const {
  char host[256] = "";
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const nlohmann::json j = {{"rank", rank},
                            {"host", host},
                            {"threads", threads},
                            {"work_items", figures.items},
                            {"tiles_built", tiles_built},
                            {"tiles_kept", tiles_kept},
                            {"cpu_seconds", figures.item_cpu_seconds},
                            {"wait_seconds", figures.wait_seconds},
                            {"bytes_read", io.read_bytes},
                            {"bytes_written", io.written_bytes},
                            {"wall_seconds", wall_seconds},
                            {"peak_rss_bytes", peak_rss_bytes}};
  return j.dump();
}

std::string build_log_json(const std::vector<std::string>& rank_logs, const BuildReport& report, int finest_level,
                           const std::vector<UnitCost>& units) {
  nlohmann::json ranks = nlohmann::json::array();
  for (const std::string& r : rank_logs) ranks.push_back(nlohmann::json::parse(r));
  nlohmann::json tiles = nlohmann::json::array();  // [level, x, y, cpu_seconds, bytes, kept]
  for (const UnitCost& u : units)
    tiles.push_back({u.key.level, u.key.x, u.key.y, u.cpu_seconds, u.bytes, u.kept ? 1 : 0});
  const nlohmann::json j = {{"format", "fvss-build-log-1"},
                            {"ranks", rank_logs.size()},
                            {"tiles", report.manifest.tile_count},
                            {"finest_level", finest_level},
                            {"source_samples", report.source_samples},
                            {"tiles_built", report.tiles_built},
                            {"tiles_kept", report.tiles_kept},
                            {"resample_seconds", report.resample_seconds},
                            {"level_cpu_seconds", report.level_cpu_seconds},
                            {"per_rank", ranks},
                            {"tile_costs", tiles}};
  return j.dump(2) + "\n";
}

}  // namespace fvss::pipeline
