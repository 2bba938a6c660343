// DB/build-log.json: how a build ran, rank by rank (work items, tiles, CPU and waiting time,
// bytes read and written), written by rank 0 beside the manifest. It is the run's log, not part
// of the database: it changes from run to run, no reader of a database opens it, and the
// database's bytes are the same without it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/tile_key.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/common/cluster.h"

namespace fvss::pipeline {

// Bytes this process has passed through read() and write() calls (Linux /proc/self/io rchar and
// wchar: what it asked of the filesystem, page cache or not; 0 where the kernel does not say).
struct ProcessIo {
  std::uint64_t read_bytes = 0;
  std::uint64_t written_bytes = 0;
};
ProcessIo process_io();
ProcessIo operator-(const ProcessIo& end, const ProcessIo& start);
std::uint64_t peak_rss_bytes();  // this process's high-water resident set so far

struct RankLog {
  int rank = 0;
  int threads = 0;
  RankFigures figures;  // over every distributed step: strips, source rows, tiles
  std::int64_t tiles_built = 0, tiles_kept = 0;
  ProcessIo io;
  double wall_seconds = 0;
  std::uint64_t peak_rss_bytes = 0;  // this process's high-water resident set (getrusage)
  std::string json() const;  // one rank's object, host name included
};

// One tile's cost, for replaying a build through a model of the scheduler on more ranks
// (tests/bench/scale_model.cpp).
struct UnitCost {
  formats::TileKey key;
  double cpu_seconds = 0;
  std::uint64_t bytes = 0;  // of the tile file written
  bool kept = false;        // found finished by a resume or update: not built by this run
};

// The whole log: the job's totals, the ranks' objects (`rank_logs`, in rank order) and every
// tile's cost, in the order the tiles were handed out.
std::string build_log_json(const std::vector<std::string>& rank_logs, const BuildReport& report, int finest_level,
                           const std::vector<UnitCost>& units);

}  // namespace fvss::pipeline
