// The report of a headless run (--report DIR):
//   frames.csv     one row per frame of the route (FrameRecord, units in the column names)
//   latency.csv    one row per tile made ready: its load latency (request to ready)
//   tiles.csv      every tile drawn during the route: its square (km, database frame) and level
//   memory.png     resident bytes (CPU, GPU estimated, total) and RSS over time against the budget
//   latency.png    the latency histogram with p50/p95/p99
//   late.png       late tiles along the route (distance flown), with the altitude
//   map.png        the route over the database, tiles coloured by the level they were shown at
//   summary.json   headless_summary(), written last: its presence means a complete report
// Plots need gnuplot (gnuplot-nox); without it the error names what is missing and no summary is
// written.
#pragma once

#include <filesystem>

#include "formats/result.h"
#include "runtime/measure/headless_run.h"

namespace fvss::measure {

Status write_headless_report(const HeadlessResult& result, const std::filesystem::path& directory);

}  // namespace fvss::measure
