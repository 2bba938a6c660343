// fvss-db build --update DB: what an update starts from and what it must rebuild. The tiles
// whose inputs changed are found by their input digests (input_digests.h); when the plan, a
// level's height step, the options or the features changed, no tile can be kept, and the
// update says why.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/assembly/input_digests.h"
#include "pipeline/plan/quadtree_plan.h"

namespace fvss::pipeline {

// The database as it was.
struct OldDatabase {
  formats::Manifest manifest;
  std::optional<InputDigests> digests;  // none: built before updates were tracked
};
Result<OldDatabase> read_old_database(const std::filesystem::path& root);

struct UpdateChoice {
  std::vector<std::string> stale;   // tile paths to remove: those to rebuild, and those no longer planned
  std::uint64_t changed_finest = 0;  // finest tiles whose inputs changed
  std::string rebuilt_all_because;   // empty when only the changed tiles' reach is rebuilt
};

// `now` is the new build's manifest without its outcomes, `after` its digests, `keys` every
// tile it plans; `root` the database, listed for tiles the new plan no longer has.
UpdateChoice choose_rebuilds(const OldDatabase& old, const formats::Manifest& now, const QuadtreePlan& plan,
                             const InputDigests& after, const std::vector<formats::TileKey>& keys,
                             const std::filesystem::path& root);

}  // namespace fvss::pipeline
