#include "pipeline/assembly/build_update.h"

#include <algorithm>
#include <set>
#include <system_error>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/manifest_io.h"
#include "pipeline/assembly/build_driver.h"

namespace fvss::pipeline {
namespace fs = std::filesystem;
namespace {

// The options as recorded, without the list of inputs (which an update may change).
std::string options_but_inputs(const std::string& recorded) {
  const std::size_t cut = recorded.find(" max_error=");
  return cut == std::string::npos ? recorded : recorded.substr(cut);
}

// Why an update cannot keep any tile (the plan, a level's height step, the options or the
// features changed), or empty when it can keep those whose inputs are unchanged.
std::string plan_change(const OldDatabase& old, const formats::Manifest& now, const InputDigests& after) {
  const formats::Manifest& was = old.manifest;
  if (!old.digests) return "the database has no input digests (built before updates were tracked)";
  if (was.frame.proj_definition != now.frame.proj_definition) return "the frame changed";
  if (was.root_origin_x_m != now.root_origin_x_m || was.root_origin_y_m != now.root_origin_y_m ||
      was.root_size_m != now.root_size_m || was.posts_per_side != now.posts_per_side ||
      was.vertex_units_per_post != now.vertex_units_per_post || was.levels.size() != now.levels.size())
    return "the quadtree changed (the data's extent or spacing)";
  if (was.data_min_x_m != now.data_min_x_m || was.data_min_y_m != now.data_min_y_m ||
      was.data_max_x_m != now.data_max_x_m || was.data_max_y_m != now.data_max_y_m)
    return "the data's extent changed";
  for (std::size_t l = 0; l < now.levels.size(); ++l)
    if (was.levels[l].error_budget_m != now.levels[l].error_budget_m ||
        was.levels[l].post_spacing_m != now.levels[l].post_spacing_m)
      return "the error budgets changed";
  if (old.digests->levels != after.levels) return "the heights' range changed a level's height step or skirt";
  if (old.digests->columns != after.columns || old.digests->rows != after.rows) return "the finest tile grid changed";
  if (was.synthetic_detail != now.synthetic_detail) return "synthetic detail was turned on or off";
  if (options_but_inputs(was.build_options) != options_but_inputs(now.build_options)) return "the build options changed";
  if (now.features)  // a lake's level follows its whole shore, a fitted runway the terrain under it
    return "features are laid over the whole terrain, so any change may move them";
  const bool had = was.features.has_value(), has = now.features.has_value();
  if (had != has || (had && (was.features->sha256 != now.features->sha256 || was.features->band_m != now.features->band_m ||
                             was.features->fit_to_terrain != now.features->fit_to_terrain)))
    return "the features changed";
  return "";
}

// The tile files under DB/tiles that are not among `keys` (the new plan has no such tile).
std::vector<std::string> orphan_tiles(const fs::path& root, const std::vector<formats::TileKey>& keys) {
  std::set<std::string> wanted;
  for (const formats::TileKey& key : keys) wanted.insert(formats::tile_path(key));
  std::vector<std::string> orphans;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root / "tiles", ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string path = fs::relative(it->path(), root).generic_string();
    if (!wanted.count(path)) orphans.push_back(path);
  }
  std::sort(orphans.begin(), orphans.end());
  return orphans;
}

}  // namespace

Result<OldDatabase> read_old_database(const fs::path& root) {
  auto text = formats::read_text_file(root / kManifestFile, formats::kMaxManifestBytes);
  if (!text) return text.take_error();
  auto manifest = formats::parse_manifest_json(*text);
  if (!manifest) return Error{(root / kManifestFile).string() + ": " + manifest.error()};
  OldDatabase old{std::move(*manifest), std::nullopt};
  auto bytes = formats::read_file(root / kInputDigestsFile, formats::kMaxDatabaseFileBytes);
  if (bytes) {
    auto digests = decode_input_digests(*bytes);
    if (!digests) return Error{(root / kInputDigestsFile).string() + ": " + digests.error()};
    old.digests = std::move(*digests);
  }
  return old;
}

UpdateChoice choose_rebuilds(const OldDatabase& old, const formats::Manifest& now, const QuadtreePlan& plan,
                             const InputDigests& after, const std::vector<formats::TileKey>& keys, const fs::path& root) {
  UpdateChoice choice;
  choice.rebuilt_all_because = plan_change(old, now, after);
  std::vector<std::uint8_t> rebuild(keys.size(), 1);
  if (choice.rebuilt_all_because.empty()) rebuild = tiles_to_rebuild(plan, *old.digests, after, keys, choice.changed_finest);
  choice.stale = orphan_tiles(root, keys);
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (rebuild[k]) choice.stale.push_back(formats::tile_path(keys[k]));
  return choice;
}

}  // namespace fvss::pipeline
