// The PNG figures of a headless report, drawn by gnuplot from the report's CSV files (each
// script is kept next to its PNG, headless_report.h lists them).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

#include "formats/manifest.h"
#include "formats/result.h"

namespace fvss::measure {

struct PlotInputs {
  std::filesystem::path directory;  // holds frames.csv, latency.csv, tiles.csv
  const nlohmann::ordered_json& summary;
  const formats::Manifest& manifest;
  int finest_level = 0;
  bool any_tile_drawn = true;  // tiles.csv has rows
};

Status write_paging_plots(const PlotInputs& inputs);

}  // namespace fvss::measure
