#include "pipeline/assembly/build_output.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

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
  if (plan.vertex_units != 1)  // so the fingerprints of builds on the posts keep their bytes
    std::snprintf(numbers + std::strlen(numbers), sizeof numbers - std::strlen(numbers), " units %d", plan.vertex_units);
  const nlohmann::json j = {{"tile_format", formats::kTileFormatVersion},
                            {"manifest_format", formats::kManifestFormatVersion},
                            {"frame", plan.surface.frame.proj_definition},
                            {"plan", numbers},
                            {"synthetic_detail", plan.surface.synthetic_detail},
                            {"sources", sources}};
  return j.dump(2) + "\n";
}

namespace {

// What the interrupted build was writing when it was killed: half-written temporaries that
// nothing reads, removed so the finished database holds only its own files.
Status remove_partial_files(const fs::path& root) {
  std::error_code ec;
  std::vector<fs::path> partial;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() && formats::is_partial_path(it->path())) partial.push_back(it->path());
  if (ec) return Error{"cannot list " + root.string() + ": " + ec.message()};
  for (const fs::path& file : partial)
    if (!fs::remove(file, ec) && ec) return Error{"cannot remove " + file.string() + ": " + ec.message()};
  return Ok{};
}

}  // namespace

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
    return remove_partial_files(root);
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
