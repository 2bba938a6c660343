// fvss-db build, as a library call: surface -> plan -> sample cache -> every tile on a worker
// pool -> manifest.json, written last (temp file + rename). A directory without a manifest is
// an unfinished build: nothing treats it as a database, and `resume` finishes it, keeping the
// tiles that are already whole and valid for the same plan (the build state in
// DB/.fvss-build/state.json says which plan that was).
//
// Deterministic: a tile depends only on the plan and the samples, the manifest only on the
// tiles, in plan order; no clock, thread id, rank or path of the scratch files reaches any
// output.
//
// Distributed (pipeline/common/cluster.h): every rank runs this same call. The resampling
// strips, the source samples' rows and the tiles are handed out over all ranks' workers; rank 0
// alone prepares and locks the directory, prints progress and writes the manifest, after every
// rank's outcomes are united; DB/build-log.json beside it has each rank's figures (the run's
// log, not part of the database: it differs from run to run).
//
// How far that scales, and why (issue 15). Every tile is an independent work item: no tile
// waits for another, so the critical path is the single longest tile, and today that is the
// root, because a coarse tile streams (and verifies against) every finest sample under it: with
// S samples and L levels the total work is O(S L) and the critical path O(S), not logarithmic in
// the number of tiles. On the 8193^2 synthetic the root is the longest item (0.21 s of 38
// CPU-seconds); grown to 10^11 samples it would be about 1,400 s alone, which caps 256 ranks
// at 23 % efficiency (make bench-scale models it). The design that removes the cap, coarse
// tiles meshed and proven against their four children's surfaces (error <= distance to the
// children + the children's recorded error), makes each tile O(its own triangles), the total
// work O(S) and the critical path one tile per level, O(L) = O(log4 S): the same model gives
// 99 % at 256 ranks. It is not built yet; the scheduler (items in any order, results united on
// rank 0) would then hand a coarse tile out once its children are done.
// The scratch is on the output's filesystem, not on a rank's local disk, but it is still
// proportional to the input: the resampled samples (4 bytes each) and, with samples between
// the posts, the placed source samples and their block summaries (held by every rank).
// Memory: each worker holds one tile's working set (tile_inputs.h, error_measure.h), not a
// window of the input, so peak memory does not grow with the input's size.
#pragma once

#include <cstdint>
#include <string>

#include "formats/manifest.h"
#include "formats/result.h"
#include "pipeline/common/cluster.h"
#include "pipeline/features/feature_set.h"
#include "pipeline/plan/quadtree_plan.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/truth/source_points.h"
#include "pipeline/visual/tile_visuals.h"

namespace fvss::pipeline {

struct BuildOptions {
  std::string output_dir;
  PlanOptions plan;
  int threads = 0;     // <= 0: one per core
  bool resume = false;
  // output_dir is a complete database to bring up to date with these inputs: only the tiles
  // whose inputs changed (input_digests.h) and their ancestors are rebuilt.
  bool update = false;
  bool progress = true;
  std::string name;           // of the database; default: the output directory's name
  std::string command_line;   // recorded in the manifest's build_options
  std::string created_by;     // "fvss-db 0.1.0"
  Cluster* cluster = nullptr;  // the ranks building together; null: this process alone
  // Textures and culture (issue 7): with either, the shared models are written to DB/models/
  // before the tiles.
  TileVisuals visuals;
  // The source files as given (empty for a surface that is not read from files): when their
  // samples lie between the posts, they become vertices and are met at their own positions
  // (tile_truth.h).
  truth::SourcePointsOptions sources;
  // Vector features the terrain is conformed to (pipeline/features/feature_field.h,
  // feature_graph.h), null for none; `features_record` names their file (path, sha256).
  const FeatureSet* features = nullptr;
  formats::FeatureRecord features_record;
  double feature_band_m = 60;  // the transition band around each feature
  bool feature_heights_fit = false;  // move given heights to the terrain's level (feature_field.h)
};

struct BuildReport {
  formats::Manifest manifest;
  std::int64_t tiles_built = 0;
  std::int64_t tiles_kept = 0;     // finished tiles a resumed build found valid
  std::int64_t source_samples = 0;  // finest samples of the data extent
  // Per level, over the tiles built: verification rounds (>= tiles: the last one of each tile
  // found nothing over budget) and the samples they read and measured beyond the candidates;
  // what the coarse levels' meshing costs.
  std::vector<std::int64_t> verification_rounds;
  std::vector<std::uint64_t> samples_measured;
  std::vector<double> level_cpu_seconds;  // per level, CPU seconds of the threads building its tiles
  double resample_seconds = 0;        // wall time of the sample cache pass
  // Source samples between the posts (none when the posts are the samples): per level over the
  // tiles built, the worst error at their own positions, and the same for those within a
  // lattice unit of a tile border (met by the border polylines only: tile_truth.h).
  std::uint64_t finest_source_samples = 0;  // measured by the finest tiles (inside and at borders)
  std::vector<double> source_error_m, border_error_m;
  std::vector<std::uint64_t> border_samples;
  // An update: the finest tiles whose inputs changed, and why every tile was rebuilt instead
  // (empty when only those and their ancestors were).
  std::uint64_t update_changed_finest = 0;
  std::string update_rebuilt_all_because;
};

Result<BuildReport> build_database(const ElevationSurface& surface, const BuildOptions& options);

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kBuildLogFile = "build-log.json";
inline constexpr const char* kBuildStateDir = ".fvss-build";

}  // namespace fvss::pipeline
