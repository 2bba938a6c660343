// Test databases built from an analytic height function, obeying the formats/tile.h contract:
// regular-grid tiles at every level, measured errors computed against the function at every
// finest sample, skirts as deep as the coarsest level's error (so any level mix is closed),
// octahedral normals from the function's gradient. Built in memory; write() puts it on disk
// once the codec is available; AnalyticLoader serves it to a pager with injected failures.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "formats/manifest.h"
#include "formats/tile.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::test {

struct AnalyticSpec {
  double origin_x_m = 0, origin_y_m = 0;  // root square's south-west corner
  double root_size_m = 10240;
  int levels = 5;
  int posts_per_side = 17;
  std::function<double(double x_m, double y_m)> height_m;
  bool skirts = true;
};

// Rolling hills and ridges of some hundred metres: enough relief that coarse levels carry real
// error and a crack between levels would show.
double hills_m(double x_m, double y_m);

class AnalyticDatabase {
 public:
  explicit AnalyticDatabase(AnalyticSpec spec);

  const formats::Manifest& manifest() const { return manifest_; }
  const AnalyticSpec& spec() const { return spec_; }
  const formats::Tile& tile(const formats::TileKey& key) const { return tiles_.at(key); }
  const std::map<formats::TileKey, formats::Tile>& tiles() const { return tiles_; }
  double sample_spacing_m() const;
  double skirt_depth_m() const { return skirt_depth_m_; }

 private:
  AnalyticSpec spec_;
  double skirt_depth_m_ = 0;
  std::map<formats::TileKey, formats::Tile> tiles_;
  formats::Manifest manifest_;
};

// Writes the database as fvss-db would: tiles/L/X/Y.fvt through the codec, manifest.json last.
// Programmer errors (an unwritable scratch directory) abort the test that asked.
void write_database(const AnalyticDatabase& database, const std::filesystem::path& directory);

// About what the codec writes for the tile: the deterministic load model charges for it.
std::uint64_t approximate_file_bytes(const formats::Tile& tile);


// Serves an AnalyticDatabase's tiles; keys in `missing` fail as absent files, keys in `corrupt`
// as undecodable ones. Counts loads per key.
class AnalyticLoader final : public paging::TileLoader {
 public:
  explicit AnalyticLoader(const AnalyticDatabase& database) : database_(database) {}
  std::set<formats::TileKey> missing, corrupt;  // set before the pager starts

  Result<paging::LoadedTile> load(const formats::TileKey& key) override;
  int loads(const formats::TileKey& key) const;
  int total_loads() const { return total_; }

 private:
  const AnalyticDatabase& database_;
  mutable std::mutex mutex_;
  std::map<formats::TileKey, int> loads_;
  std::atomic<int> total_{0};
};

}  // namespace fvss::test
