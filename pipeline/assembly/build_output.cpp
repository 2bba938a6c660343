#include "pipeline/assembly/build_output.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/file_write.h"
#include "formats/manifest.h"
#include "formats/tile.h"
#include "pipeline/assembly/build_driver.h"

namespace fvss::pipeline {
namespace fs = std::filesystem;

std::string build_fingerprint(const QuadtreePlan& plan) {
  nlohmann::json sources = nlohmann::json::array();
  for (const auto& s : plan.surface.sources) sources.push_back({s.path, s.sha256, s.driver});
  char numbers[512];
  std::snprintf(numbers, sizeof numbers, "%.17g %.17g %.17g %d %.17g %lld %lld", plan.origin_x_m, plan.origin_y_m,
                plan.spacing_m, plan.finest_level, plan.finest_error_m, static_cast<long long>(plan.last_data_column),
                static_cast<long long>(plan.last_data_row));
  const nlohmann::json j = {{"tile_format", formats::kTileFormatVersion},
                            {"manifest_format", formats::kManifestFormatVersion},
                            {"frame", plan.surface.frame.proj_definition},
                            {"plan", numbers},
                            {"synthetic_detail", plan.surface.synthetic_detail},
                            {"sources", sources}};
  return j.dump(2) + "\n";
}

Status prepare_output(const std::string& dir, const std::string& fingerprint, bool resume) {
  std::error_code ec;
  const fs::path root(dir);
  const fs::path state = root / kBuildStateDir / "state.json";
  if (resume) {
    if (fs::exists(root / kManifestFile, ec))
      return Error{dir + " is already a complete database (manifest.json exists): nothing to resume"};
    auto previous = formats::read_text_file(state, formats::kMaxManifestBytes);
    if (!previous) return Error{dir + " holds no unfinished build to resume (no " + state.string() + ")"};
    if (*previous != fingerprint)
      return Error{dir + " was started with other inputs or options: cannot resume it with these"};
    return Ok{};
  }
  if (fs::exists(root, ec) && !fs::is_empty(root, ec))
    return Error{dir + " exists and is not empty (use --resume to finish an interrupted build there)"};
  fs::create_directories(root / kBuildStateDir, ec);
  if (ec) return Error{"cannot create " + dir + ": " + ec.message()};
  fs::create_directories(root / "tiles", ec);
  if (ec) return Error{"cannot create " + (root / "tiles").string() + ": " + ec.message()};
  return formats::write_file_atomically(state, fingerprint);
}

}  // namespace fvss::pipeline
