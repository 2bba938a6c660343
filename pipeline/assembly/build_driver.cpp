#include "pipeline/assembly/build_driver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/file_write.h"
#include "formats/manifest_io.h"
#include "formats/tile_check.h"
#include "formats/tile_codec.h"
#include "formats/tile_key.h"
#include "pipeline/assembly/build_log.h"
#include "pipeline/assembly/build_output.h"
#include "pipeline/assembly/build_update.h"
#include "pipeline/assembly/input_digests.h"
#include "pipeline/assembly/sample_cache.h"
#include "pipeline/assembly/tile_builder.h"
#include "pipeline/common/digest.h"
#include "pipeline/common/progress.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/features/feature_graph.h"
#include "pipeline/truth/source_cache.h"

namespace fvss::pipeline {
namespace fs = std::filesystem;
namespace {

struct TileOutcome {
  std::uint64_t triangles = 0;
  std::uint64_t bytes = 0;
  double measured_error_m = 0;
  bool kept = false;
  int rounds = 0;
  std::uint64_t samples_measured = 0;
  double cpu_seconds = 0;
  double source_error_m = 0, border_error_m = 0;
  std::uint64_t source_samples = 0, border_samples = 0;
  std::uint64_t feature_segments = 0;
};

struct Job {
  formats::TileKey key;
  const LevelParams* params = nullptr;
};

// Coarse tiles first: they take longest, and starting them early keeps every worker busy
// until the end. The order changes nothing in the output.
std::vector<Job> plan_jobs(const QuadtreePlan& plan, const std::vector<LevelParams>& levels) {
  std::vector<Job> jobs;
  for (int level = 0; level <= plan.finest_level; ++level)
    for (const auto& key : plan.tiles_of_level(level)) jobs.push_back({key, &levels[static_cast<std::size_t>(level)]});
  return jobs;
}

Status make_tile_directories(const fs::path& root, const std::vector<Job>& jobs) {
  std::error_code ec;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (k > 0 && jobs[k].key.level == jobs[k - 1].key.level && jobs[k].key.x == jobs[k - 1].key.x) continue;
    const fs::path dir = (root / formats::tile_path(jobs[k].key)).parent_path();
    fs::create_directories(dir, ec);
    if (ec) return Error{"cannot create " + dir.string() + ": " + ec.message()};
  }
  return Ok{};
}

// A finished tile of an interrupted build is kept when it decodes with valid checksums and is
// the tile this plan would make there (key, level geometry and budget).
std::optional<TileOutcome> existing_tile(const fs::path& file, const Job& job) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  auto bytes = formats::read_file(file, formats::kMaxDatabaseFileBytes);
  if (!bytes) return std::nullopt;
  auto tile = formats::decode_tile(*bytes);
  if (!tile || tile->key != job.key || tile->error_budget_m != static_cast<float>(job.params->budget_m) ||
      tile->measured_error_m > tile->error_budget_m)
    return std::nullopt;
  return TileOutcome{tile->mesh.surface_index_count / 3, bytes->size(), tile->measured_error_m, true};
}

// The features laid into the resampled grid, and their outlines on the lattice.
struct FeatureStage {
  std::optional<FeatureField> field;
  std::optional<FeaturedGrid> grid;
  std::optional<FeatureGraph> graph;
};

Result<TileOutcome> make_tile(const QuadtreePlan& plan, const SampleGrid& grid, const Job& job, const fs::path& file,
                              const TileVisuals& visuals, const truth::SourceCache* sources, const FeatureStage& features) {
  const bool visual = visuals.texturer || visuals.culturist;
  auto built = build_tile(plan, *job.params, grid, job.key, visual ? &visuals : nullptr, sources,
                          features.graph ? &*features.graph : nullptr, features.field ? &*features.field : nullptr);
  if (!built) return built.take_error();
  if (Status valid = formats::check_tile(built->tile); !valid)
    return Error{"internal: tile " + formats::tile_path(job.key) + " breaks the tile rules: " + valid.error()};
  const std::vector<std::uint8_t> bytes = formats::encode_tile(built->tile);
  if (Status w = formats::write_file_atomically(file, bytes); !w) return w.take_error();
  TileOutcome outcome{built->tile.mesh.surface_index_count / 3, bytes.size(), built->tile.measured_error_m, false,
                      built->verification_rounds, built->samples_measured};
  outcome.source_error_m = built->source_error_m;
  outcome.border_error_m = built->border_error_m;
  outcome.source_samples = built->source_samples;
  outcome.border_samples = built->border_samples;
  outcome.feature_segments = built->feature_segments;
  return outcome;
}

formats::Manifest make_manifest(const QuadtreePlan& plan, const std::vector<LevelParams>& levels,
                                const std::vector<Job>& jobs, const std::vector<TileOutcome>& outcomes,
                                const HeightRange& heights, const BuildOptions& options) {
  formats::Manifest m;
  m.name = options.name.empty() ? fs::path(options.output_dir).lexically_normal().filename().string() : options.name;
  if (m.name.empty()) m.name = fs::path(options.output_dir).lexically_normal().parent_path().filename().string();
  m.frame = plan.surface.frame;
  m.root_origin_x_m = plan.origin_x_m;
  m.root_origin_y_m = plan.origin_y_m;
  m.root_size_m = plan.tile_size_m(0);
  m.posts_per_side = kPostsPerSide;
  m.vertex_units_per_post = static_cast<std::uint32_t>(plan.vertex_units);
  m.data_min_x_m = plan.surface.data_min_x_m;
  m.data_min_y_m = plan.surface.data_min_y_m;
  m.data_max_x_m = plan.surface.data_max_x_m;
  m.data_max_y_m = plan.surface.data_max_y_m;
  m.min_height_m = heights.min_m;
  m.max_height_m = heights.max_m;
  for (const LevelParams& p : levels)
    m.levels.push_back({p.level, p.budget_m, plan.tile_size_m(p.level), plan.spacing_m * static_cast<double>(plan.post_step(p.level)),
                        0, 0, 0, 0});
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    formats::LevelInfo& l = m.levels[static_cast<std::size_t>(jobs[k].key.level)];
    ++l.tile_count;
    l.triangle_count += outcomes[k].triangles;
    l.bytes += outcomes[k].bytes;
    l.max_measured_error_m = std::max(l.max_measured_error_m, outcomes[k].measured_error_m);
  }
  for (const Job& job : jobs) {  // the finest level's keys come row by row, west to east
    if (job.key.level != plan.finest_level) continue;
    auto& runs = m.finest_tile_runs;
    if (!runs.empty() && runs.back().y == job.key.y && runs.back().x1 == job.key.x) ++runs.back().x1;
    else runs.push_back({job.key.y, job.key.x, job.key.x + 1});
  }
  m.tile_count = jobs.size();
  m.root_tile = formats::tile_path({0, 0, 0});
  m.sources = plan.surface.sources;
  m.synthetic_detail = plan.surface.synthetic_detail;
  m.build_options = options.command_line;
  m.created_by = options.created_by;
  return m;
}


// Each job's outcome comes from the rank that ran it. The others hold -0.0 in its place, which
// adds nothing (x + -0.0 is x exactly), so the sum over the ranks is every outcome, bit for bit.
void unite_outcomes(Cluster& cluster, std::vector<TileOutcome>& outcomes, const std::vector<std::uint8_t>& ran_here) {
  if (cluster.ranks() == 1) return;
  constexpr std::size_t kFields = 12;
  std::vector<double> packed(outcomes.size() * kFields, -0.0);
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    if (!ran_here[k]) continue;
    const TileOutcome& o = outcomes[k];
    const double fields[kFields] = {static_cast<double>(o.triangles), static_cast<double>(o.bytes), o.measured_error_m,
                                    o.kept ? 1.0 : 0.0, static_cast<double>(o.rounds),
                                    static_cast<double>(o.samples_measured), o.cpu_seconds, o.source_error_m,
                                    o.border_error_m, static_cast<double>(o.source_samples),
                                    static_cast<double>(o.border_samples), static_cast<double>(o.feature_segments)};
    std::copy(fields, fields + kFields, packed.begin() + static_cast<std::ptrdiff_t>(k * kFields));
  }
  cluster.sum(packed);
  const auto count = [](double v) { return static_cast<std::uint64_t>(v); };  // integers below 2^53: exact
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const double* f = packed.data() + k * kFields;
    TileOutcome& o = outcomes[k];
    o.triangles = count(f[0]), o.bytes = count(f[1]), o.measured_error_m = f[2], o.kept = f[3] > 0;
    o.rounds = static_cast<int>(f[4]), o.samples_measured = count(f[5]), o.cpu_seconds = f[6];
    o.source_error_m = f[7], o.border_error_m = f[8], o.source_samples = count(f[9]), o.border_samples = count(f[10]);
    o.feature_segments = count(f[11]);
  }
}

// A step only rank 0 takes (the output directory): its result, told to every rank.
Status root_step(Cluster& cluster, Status on_root) {
  const std::string told = cluster.broadcast(on_root ? std::string("ok") : "error: " + on_root.error());
  if (told == "ok") return Ok{};
  return Error{told.substr(7)};
}

// The part number the source samples' digests are mixed in with (the posts' strips are 0, 1, ...).
constexpr std::uint64_t kSourcePointsPart = std::uint64_t{1} << 62;

// The scratch copies of the inputs (the resampled samples, the placed source samples): rank 0
// removes them however the build ends, so a failed update does not leave gigabytes inside a
// complete database. A --resume makes them again.
struct ScratchRemover {
  fs::path state;
  bool root = false;
  ~ScratchRemover() {
    if (!root) return;
    std::error_code ec;
    fs::remove(state / "samples.f32", ec);
    fs::remove_all(state / "points", ec);
  }
};

Status prepare_features(const FeatureSet& set, const BuildOptions& options, const QuadtreePlan& plan,
                        const SampleGrid& terrain, FeatureStage& stage) {
  const GridPlacement placement{plan.origin_x_m, plan.origin_y_m, plan.spacing_m, plan.grid_columns, plan.grid_rows};
  auto field = FeatureField::make(set, terrain, placement, options.feature_band_m,
                                  options.feature_heights_fit ? FeatureHeights::kFitToTerrain : FeatureHeights::kSurveyed);
  if (!field) return field.take_error();
  stage.field = std::move(*field);
  stage.grid.emplace(terrain, *stage.field);
  const FeatureLattice lattice{plan.origin_x_m, plan.origin_y_m, plan.vertex_unit_m(), plan.tile_units(plan.finest_level),
                               plan.finest_tile_columns(), plan.finest_tile_rows()};
  auto graph = FeatureGraph::make(*stage.field, &terrain, placement, lattice);
  if (!graph) return Error{set.source + ": " + graph.error()};
  stage.graph = std::move(*graph);
  return Ok{};
}

}  // namespace

Result<BuildReport> build_database(const ElevationSurface& surface, const BuildOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::unique_ptr<Cluster> own_cluster;
  Cluster& cluster = options.cluster ? *options.cluster : *(own_cluster = single_process_cluster());
  const bool root_rank = cluster.is_root();
  const bool progress = options.progress && root_rank;
  const ProcessIo io_start = process_io();
  auto plan = make_plan(surface.info(), options.plan);
  if (!plan) return plan.take_error();
  // Source samples between the posts are met where they are (tile_truth.h) on a fine lattice;
  // feature outlines need the fine lattice too, to lie where the map puts them.
  const bool source_truth = !options.sources.inputs.empty() &&
                            vertex_units_for(surface.info(), plan->spacing_m, plan->finest_level) > 1;
  if (source_truth || options.features) plan->vertex_units = fine_vertex_units(plan->finest_level);
  const fs::path root(options.output_dir);
  // A budget too small for the surface's declared height range is refused before anything is
  // written; the steps used are then those of the declared range joined with the samples'
  // (a resampling kernel may overshoot the sources' range).
  for (int level = 0; level <= plan->finest_level; ++level)
    if (auto p = level_params(*plan, level, surface.info().min_height_m, surface.info().max_height_m); !p)
      return p.take_error();
  // The options too (visual ones, the imagery's and culture file's digests): a resume must not
  // keep tiles made with other textures or culture.
  const std::string fingerprint =
      build_fingerprint(*plan) + "options " + options.command_line + (options.features ? " features " + options.features_record.sha256 + " band " +
                                                         std::to_string(options.feature_band_m) +
                                                         (options.feature_heights_fit ? " fit" : " surveyed")
                                                   : "");
  std::optional<OutputLock> lock;  // rank 0's, until the manifest is written
  Status prepared = Ok{};
  if (root_rank) {
    const OutputMode mode = options.update ? OutputMode::kUpdate : options.resume ? OutputMode::kResume : OutputMode::kFresh;
    auto taken = prepare_output(options.output_dir, fingerprint, mode);
    if (taken) lock.emplace(std::move(*taken));
    else prepared = taken.take_error();
  }
  std::optional<OldDatabase> old;  // an update's starting point, on rank 0
  if (root_rank && prepared && options.update) {
    auto read = read_old_database(root);
    if (read) old = std::move(*read);
    else prepared = read.take_error();
  }
  if (Status s = root_step(cluster, std::move(prepared)); !s) return s.take_error();

  const ScratchRemover scratch{root / kBuildStateDir, root_rank};
  WorkerPool pool(options.threads);
  const auto resample_start = std::chrono::steady_clock::now();
  Progress resampling("resampling sources:", "strips", SampleCache::strip_count(*plan), progress);
  auto cache = SampleCache::create(surface, *plan, (root / kBuildStateDir / "samples.f32").string(), cluster, pool,
                                   [&](std::int64_t strips) { resampling.update(strips); });
  if (!cache) return cache.take_error();
  resampling.finish();
  if (cache->coverage()->finest_count() == 0)
    return Error{"no source covers the inside of any tile: the data is only a line of posts along tile edges"};
  plan->coverage = cache->coverage();
  FeatureStage features;
  HeightRange heights = cache->height_range();
  if (options.features) {  // on every rank: the same inputs give the same outlines
    if (Status s = cluster.agree(prepare_features(*options.features, options, *plan, *cache, features)); !s)
      return s.take_error();
    const FeatureChange& change = features.field->change();
    if (change.posts > 0) heights = {std::min(heights.min_m, change.min_height_m), std::max(heights.max_m, change.max_height_m)};
    for (const GraphPoint& p : features.graph->points()) heights = {std::min(heights.min_m, p.z_m), std::max(heights.max_m, p.z_m)};
  }
  const SampleGrid& grid = features.grid ? static_cast<const SampleGrid&>(*features.grid) : *cache;
  TileVisuals visuals = options.visuals;  // painted with the features; culture keeps off them
  std::vector<RunwayDecal> decals;
  if (features.field) {
    visuals.features = &*features.field;
    if (visuals.texturer || visuals.culturist) {  // a database with visual content: marked runways
      decals = runway_decals(*features.field);
      visuals.runway_decals = &decals;
    }
  }
  std::vector<LevelParams> levels;
  for (int level = 0; level <= plan->finest_level; ++level) {
    auto p = level_params(*plan, level, std::min(surface.info().min_height_m, heights.min_m),
                          std::max(surface.info().max_height_m, heights.max_m));
    if (!p) return p.take_error();
    levels.push_back(*p);
  }
  std::unique_ptr<truth::SourceCache> sources;
  if (source_truth) {
    auto points = truth::SourcePoints::open(options.sources, plan->surface.frame);
    if (Status s = cluster.agree_on(points); !s) return s.take_error();
    Progress placing("placing source samples in the frame:", "tile rows", plan->finest_tile_rows(), progress);
    auto made = truth::SourceCache::create(**points, *plan, (root / kBuildStateDir / "points").string(), cluster, pool,
                                           [&](std::int64_t rows) { placing.update(rows); });
    if (!made) return made.take_error();
    placing.finish();
    sources = std::move(*made);
  }
  const double resample_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - resample_start).count();

  const std::vector<Job> jobs = plan_jobs(*plan, levels);
  InputDigests digests{plan->finest_tile_columns(), plan->finest_tile_rows(), {}, cache->tile_digests()};
  for (const LevelParams& p : levels) digests.levels.push_back({p.height_step_m, p.skirt_depth_m});
  if (sources)  // the source samples a tile meets count too: a change no post sees still rebuilds it
    for (std::size_t i = 0; i < digests.digests.size(); ++i)
      digests.digests[i] += mix_digest(sources->tile_digests()[i], kSourcePointsPart);
  if (Status s = root_step(cluster, root_rank ? make_tile_directories(root, jobs) : Status(Ok{})); !s)
    return s.take_error();
  std::uint64_t changed_finest = 0;
  std::string rebuilt_all_because;
  if (options.update) {  // rank 0 marks what is stale, then the tiles run as a resume
    Status marked = Ok{};
    if (root_rank) {
      std::vector<TileOutcome> none(jobs.size());
      std::vector<formats::TileKey> keys;
      for (const Job& job : jobs) keys.push_back(job.key);
      const UpdateChoice choice =
          choose_rebuilds(*old, make_manifest(*plan, levels, jobs, none, heights, options), *plan, digests, keys, root);
      changed_finest = choice.changed_finest;
      rebuilt_all_because = choice.rebuilt_all_because;
      marked = write_stale_list(options.output_dir, choice.stale);
    }
    if (Status s = root_step(cluster, std::move(marked)); !s) return s.take_error();
  }
  const bool keep_finished = options.resume || options.update;
  // The shared models (the aircraft's level-of-detail chain is a second of work) are one more
  // item of the tile pool, the first handed out, so they overlap the tiles.
  // The runway decals (a model each) follow, one item each: a hundred runways' textures are
  // seconds of compression, spread over the workers.
  const bool shared_models = visuals.texturer || visuals.culturist;
  const std::int64_t first_decal = shared_models ? 1 : 0;
  const std::int64_t first_tile = first_decal + static_cast<std::int64_t>(decals.size());

  std::vector<TileOutcome> outcomes(jobs.size());
  std::vector<std::uint8_t> ran_here(jobs.size(), 0);
  Progress tiles("tiles", "tiles", static_cast<std::int64_t>(jobs.size()), progress);
  const std::int64_t items = first_tile + static_cast<std::int64_t>(jobs.size());
  Status status = cluster.run(pool, items, [&](std::int64_t item) -> Status {
    if (item < first_decal) return write_shared_models(options.output_dir, visuals);
    if (item < first_tile) return write_runway_decal(options.output_dir, decals[static_cast<std::size_t>(item - first_decal)]);
    const std::int64_t k = item - first_tile;
    const Job& job = jobs[static_cast<std::size_t>(k)];
    const fs::path file = root / formats::tile_path(job.key);
    std::optional<TileOutcome> kept = keep_finished ? existing_tile(file, job) : std::nullopt;
    if (kept) {
      outcomes[static_cast<std::size_t>(k)] = *kept;
    } else {
      const double start = thread_cpu_seconds();
      auto made = make_tile(*plan, grid, job, file, visuals, sources.get(), features);
      if (!made) return Error{formats::tile_path(job.key) + ": " + made.error()};
      outcomes[static_cast<std::size_t>(k)] = *made;
      outcomes[static_cast<std::size_t>(k)].cpu_seconds = thread_cpu_seconds() - start;
    }
    ran_here[static_cast<std::size_t>(k)] = 1;
    return Ok{};
  }, [&](std::int64_t done) { tiles.update(std::max<std::int64_t>(done - first_tile, 0)); });
  if (!status) return status.take_error();
  tiles.finish();
  RankLog rank_log;
  rank_log.rank = cluster.rank();
  rank_log.threads = pool.thread_count();
  rank_log.figures = cluster.figures();
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (ran_here[k]) (outcomes[k].kept ? rank_log.tiles_kept : rank_log.tiles_built) += 1;
  unite_outcomes(cluster, outcomes, ran_here);

  BuildReport report;
  report.manifest = make_manifest(*plan, levels, jobs, outcomes, heights, options);
  if (features.field) {
    formats::FeatureRecord record = options.features_record;
    const FeatureChange& change = features.field->change();
    record.count = change.features;
    record.band_m = options.feature_band_m;
    record.area_m2 = change.area_m2;
    record.posts = change.posts;
    record.max_cut_m = change.max_cut_m;
    record.max_fill_m = change.max_fill_m;
    record.segments = features.graph->segment_count();
    record.fit_to_terrain = options.feature_heights_fit;
    record.max_shift_m = change.max_shift_m;
    report.manifest.features = record;
  }
  for (const TileOutcome& o : outcomes) (o.kept ? report.tiles_kept : report.tiles_built) += 1;
  report.verification_rounds.assign(levels.size(), 0);
  report.samples_measured.assign(levels.size(), 0);
  report.level_cpu_seconds.assign(levels.size(), 0);
  report.resample_seconds = resample_seconds;
  report.source_error_m.assign(levels.size(), 0);
  report.border_error_m.assign(levels.size(), 0);
  report.border_samples.assign(levels.size(), 0);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const auto level = static_cast<std::size_t>(jobs[k].key.level);
    report.source_error_m[level] = std::max(report.source_error_m[level], outcomes[k].source_error_m);
    report.border_error_m[level] = std::max(report.border_error_m[level], outcomes[k].border_error_m);
    report.border_samples[level] += outcomes[k].border_samples;
    if (jobs[k].key.level == plan->finest_level)
      report.finest_source_samples += outcomes[k].source_samples + outcomes[k].border_samples;
    report.verification_rounds[level] += outcomes[k].rounds;
    report.samples_measured[level] += outcomes[k].samples_measured;
    report.level_cpu_seconds[level] += outcomes[k].cpu_seconds;
  }
  report.source_samples = (plan->last_data_column + 1) * (plan->last_data_row + 1);
  report.update_changed_finest = std::stoull(cluster.broadcast(std::to_string(changed_finest)));  // rank 0's
  report.update_rebuilt_all_because = cluster.broadcast(rebuilt_all_because);
  rank_log.io = process_io() - io_start;
  rank_log.peak_rss_bytes = peak_rss_bytes();
  rank_log.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const std::vector<std::string> rank_logs = cluster.gather(rank_log.json());
  Status finished = Ok{};
  if (root_rank) {  // the log first, the manifest last: a database is whole once it has one
    finished = formats::write_file_atomically(root / kInputDigestsFile, encode_input_digests(digests));
    std::vector<UnitCost> units;
    for (std::size_t k = 0; k < jobs.size(); ++k)
      units.push_back({jobs[k].key, outcomes[k].cpu_seconds, outcomes[k].bytes, outcomes[k].kept});
    if (finished)
      finished = formats::write_file_atomically(root / kBuildLogFile,
                                                build_log_json(rank_logs, report, plan->finest_level, units));
    if (finished)
      finished = formats::write_file_atomically(root / kManifestFile, formats::write_manifest_json(report.manifest));
    std::error_code ec;
    if (finished) fs::remove_all(root / kBuildStateDir, ec);
  }
  if (Status s = root_step(cluster, std::move(finished)); !s) return s.take_error();
  return report;
}

}  // namespace fvss::pipeline
