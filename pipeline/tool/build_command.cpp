// fvss-db build INPUT... -o DB [--max-error M] [--spacing M] [surface options]: the database.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>

#include "pipeline/assembly/build_driver.h"
#include "pipeline/culture/tile_culturist.h"
#include "pipeline/distributed/mpi_cluster.h"
#include "pipeline/ingest/feature_reader.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/sha256.h"
#include "pipeline/texture/tile_texturer.h"
#include "pipeline/tool/commands.h"
#include "pipeline/tool/default_aircraft_bytes.h"
#include "pipeline/tool/surface_cli.h"

namespace fvss::pipeline::tool {
namespace {

struct BuildCli {
  SurfaceCli surface;
  std::string output;
  std::string name;
  double max_error_m = 0;
  double spacing_m = 0;
  int threads = 0;
  bool resume = false;
  std::string update;  // a complete database to bring up to date
  bool quiet = false;
  // Visual content: textures and culture.
  bool no_texture = false;
  std::uint32_t texture_size = 256;
  std::string imagery;
  bool no_culture = false;
  CultureOptions culture;
  // Airfields and water conformed into the terrain.
  std::string features;
  std::string features_crs;
  double feature_band_m = 60;
  std::string feature_heights = "surveyed";
};

// The options as the manifest records them: canonical (fixed order, every value), so the
// manifest does not depend on how the command line was spelled.
std::string describe(const BuildCli& c) {
  std::ostringstream s;
  s << "inputs=";
  for (std::size_t i = 0; i < c.surface.options.inputs.size(); ++i) s << (i ? "," : "") << c.surface.options.inputs[i];
  s << " max_error=" << (c.max_error_m > 0 ? std::to_string(c.max_error_m) : "default")
    << " spacing=" << (c.spacing_m > 0 ? std::to_string(c.spacing_m) : "native") << " bounds=" << c.surface.bounds
    << " bounds_crs=" << c.surface.bounds_crs << " source_crs=" << c.surface.options.source_crs
    << " frame=" << c.surface.options.frame << " detail=" << (c.surface.options.detail.enabled ? "on" : "off");
  if (c.surface.options.detail.enabled)
    s << " detail_spacing=" << c.surface.options.detail.spacing_m << " seed=" << c.surface.options.detail.seed
      << " roughness=" << c.surface.options.detail.roughness;
  return s.str();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "fvss-db: error: %s\n", message.c_str());
  return 1;
}

// Every rank reaches the same errors (they agree on them): rank 0 says it, once.
int fail_on(const Cluster& cluster, const std::string& message) {
  if (cluster.is_root()) fail(message);
  return 1;
}


// The texture and culture steps for this surface, as the options ask.
struct Visuals {
  std::unique_ptr<TileTexturer> texturer;
  std::unique_ptr<TileCulturist> culturist;
};

Result<Visuals> make_visuals(const BuildCli& cli, const SurfaceInfo& info) {
  Visuals visuals;
  const FrameExtent extent{info.data_min_x_m, info.data_min_y_m, info.data_max_x_m, info.data_max_y_m};
  if (!cli.no_culture) {
    auto culturist = TileCulturist::create(cli.culture, info.frame, extent);
    if (!culturist) return culturist.take_error();
    visuals.culturist = std::move(*culturist);
  } else if (!cli.culture.vector_path.empty() || !cli.culture.city.empty()) {
    return Error{"--culture and --city need culture: drop --no-culture"};
  }
  if (!cli.no_texture) {
    TextureOptions texture;
    texture.texels_per_side = cli.texture_size;
    // The ground under procedural buildings is baked as town and villages; a vector file's
    // buildings have no density to follow.
    if (visuals.culturist && cli.culture.vector_path.empty())
      texture.built_up_per_km2 = [rules = visuals.culturist->rules()](double x_m, double y_m) {
        return building_density_per_km2(rules, x_m, y_m);
      };
    auto texturer = TileTexturer::create(texture, cli.imagery, info.frame, extent);
    if (!texturer) return texturer.take_error();
    visuals.texturer = std::move(*texturer);
  } else if (!cli.imagery.empty()) {
    return Error{"--imagery needs textures: drop --no-texture"};
  }
  return visuals;
}

// Whether the bound the tiles record is a bound on the user's samples (aligned_frame.h,
// tile_truth.h), in one line.
void print_sample_bound(const SurfaceInfo& info, const BuildReport& report) {
  const double spacing = report.manifest.levels.back().post_spacing_m;
  if (info.sample_lattice_m > 0 && spacing == info.sample_lattice_m) {
    std::printf("posts on the source's samples: the recorded errors are against them\n");
    return;
  }
  if (info.synthetic_detail) {
    std::printf("synthetic detail: the surface departs from the source samples by design\n");
    return;
  }
  double worst = 0, border_worst = 0;
  std::uint64_t border = 0;
  for (std::size_t l = 0; l < report.source_error_m.size(); ++l) {
    worst = std::max(worst, report.source_error_m[l] / report.manifest.levels[l].error_budget_m);
    border_worst = std::max(border_worst, report.border_error_m[l] / report.manifest.levels[l].error_budget_m);
    border += report.border_samples[l];
  }
  std::printf("source samples between the posts (%s): %llu samples are vertex candidates, met at their own positions "
              "(worst %.3f of its level's budget); %llu measurements within a lattice unit of a tile edge join the edge's "
              "polyline (worst %.3f of the budget)\n",
              info.sample_lattice_m > 0 ? "--spacing differs from the source's" : info.posts_between_samples.c_str(),
              static_cast<unsigned long long>(report.finest_source_samples), worst,
              static_cast<unsigned long long>(border), border_worst);
}

int run_build(const BuildCli& cli) {
  const auto start = std::chrono::steady_clock::now();
  auto joined = join_build_cluster();  // the MPI job, when mpirun or srun started this process
  if (!joined) return fail(joined.error());
  Cluster& cluster = **joined;
  auto surface_opts = surface_options(cli.surface);
  if (!surface_opts) return fail_on(cluster, surface_opts.error());
  auto surface = open_surface(*surface_opts);
  if (Status s = cluster.agree_on(surface); !s) return fail_on(cluster, s.error());
  auto visuals = make_visuals(cli, (*surface)->info());
  if (Status s = cluster.agree_on(visuals); !s) return fail_on(cluster, s.error());
  BuildOptions options;
  options.visuals = {visuals->texturer.get(), visuals->culturist.get(),
                     std::span<const std::uint8_t>(kDefaultAircraftFvm, kDefaultAircraftFvmBytes), nullptr};
  if (cli.output.empty() == cli.update.empty())
    return fail_on(cluster, "give either -o DB (a new database, or --resume) or --update DB (an existing one)");
  if (!cli.update.empty() && cli.resume)
    return fail_on(cluster, "--update and --resume: an update cut short is finished by --resume -o DB with the new inputs");
  options.output_dir = cli.update.empty() ? cli.output : cli.update;
  options.update = !cli.update.empty();
  if (cli.max_error_m > 0) options.plan.max_error_m = cli.max_error_m;
  if (cli.spacing_m > 0) options.plan.spacing_m = cli.spacing_m;
  // With detail the posts default to the spacing the detail was made for, unless a source is
  // finer still (the plan's default is the finest source's, ETOPO5's 9 km alone).
  const SurfaceInfo& info = (*surface)->info();
  if (cli.spacing_m <= 0 && info.synthetic_detail && info.native_spacing_m > surface_opts->detail.spacing_m)
    options.plan.spacing_m = surface_opts->detail.spacing_m;
  options.sources = {surface_opts->inputs, surface_opts->source_crs};
  options.threads = cli.threads;
  options.cluster = &cluster;
  options.resume = cli.resume;
  options.progress = !cli.quiet;
  options.name = cli.name;
  options.command_line = describe(cli) + " " + describe_visuals(options.visuals, cli.imagery, cli.culture);
  // The files' contents, not only their paths: an update or a resume must see a replaced file.
  for (const auto& [what, path] : {std::pair<const char*, std::string>{"imagery", cli.imagery}, {"culture", cli.culture.vector_path}}) {
    if (path.empty()) continue;
    auto digest = file_sha256(path);
    if (Status s = cluster.agree_on(digest); !s) return fail_on(cluster, s.error());
    options.command_line += std::string(" ") + what + "_sha256=" + *digest;
  }
  options.created_by = std::string("fvss-db ") + FVSS_VERSION;
  std::optional<FeatureSet> features;
  if (!cli.features.empty()) {
    auto read = read_features(cli.features, cli.features_crs.empty() ? std::nullopt : std::optional(cli.features_crs),
                              info.frame);
    if (Status s = cluster.agree_on(read); !s) return fail_on(cluster, s.error());
    auto digest = file_sha256(cli.features);
    if (Status s = cluster.agree_on(digest); !s) return fail_on(cluster, s.error());
    features = std::move(*read);
    options.features = &*features;
    options.features_record.path = cli.features;
    options.features_record.sha256 = *digest;
    options.features_record.crs = cli.features_crs;
    options.feature_band_m = cli.feature_band_m;
    options.feature_heights_fit = cli.feature_heights == "fit";
    options.command_line += " features=" + cli.features + " features_crs=" + cli.features_crs +
                            " feature_band=" + std::to_string(cli.feature_band_m) + " feature_heights=" + cli.feature_heights;
  }
  auto report = build_database(**surface, options);
  if (!report) return fail_on(cluster, report.error());
  if (!cluster.is_root()) return 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::uint64_t triangles = 0, bytes = 0;
  for (const auto& l : report->manifest.levels) {
    triangles += l.triangle_count;
    bytes += l.bytes;
  }
  std::printf("%s: %llu tiles in %zu levels (%lld built, %lld kept), %llu triangles, %.1f MiB, finest budget %.3g m; "
              "%.1f s, %.2f M source samples/s%s\n",
              options.output_dir.c_str(), static_cast<unsigned long long>(report->manifest.tile_count),
              report->manifest.levels.size(), static_cast<long long>(report->tiles_built),
              static_cast<long long>(report->tiles_kept), static_cast<unsigned long long>(triangles),
              static_cast<double>(bytes) / (1 << 20), report->manifest.levels.back().error_budget_m, seconds,
              static_cast<double>(report->source_samples) / seconds / 1e6,
              cluster.ranks() > 1 ? (" on " + std::to_string(cluster.ranks()) + " ranks").c_str() : "");
  print_sample_bound(info, *report);
  if (options.update) {
    if (report->update_rebuilt_all_because.empty())
      std::printf("update: the inputs of %llu finest tiles changed: %lld of %llu tiles rebuilt, the others kept\n",
                  static_cast<unsigned long long>(report->update_changed_finest), static_cast<long long>(report->tiles_built),
                  static_cast<unsigned long long>(report->manifest.tile_count));
    else
      std::printf("update: every tile rebuilt (%lld): %s\n", static_cast<long long>(report->tiles_built),
                  report->update_rebuilt_all_because.c_str());
  }
  if (const auto& f = report->manifest.features)
    std::printf("features: %llu from %s, %.0f m^2, %llu outline segments made edges, %llu posts changed (max cut %.2f m, "
                "max fill %.2f m, band %.0f m); heights %s%s\n",
                static_cast<unsigned long long>(f->count), f->path.c_str(), f->area_m2,
                static_cast<unsigned long long>(f->segments), static_cast<unsigned long long>(f->posts), f->max_cut_m,
                f->max_fill_m, f->band_m, f->fit_to_terrain ? "fitted to the terrain, moved by up to " : "as surveyed",
                f->fit_to_terrain ? (std::to_string(f->max_shift_m) + " m").c_str() : "");
  return 0;
}

}  // namespace

void add_build_command(CLI::App& app, int& exit_code) {
  auto cli = std::make_shared<BuildCli>();
  CLI::App* cmd = app.add_subcommand("build", "Build a tiled, error-bounded terrain database from elevation files");
  add_surface_options(*cmd, cli->surface);
  cmd->add_option("-o,--output", cli->output, "Database directory to create");
  cmd->add_option("--update", cli->update,
                  "Bring this complete database up to date with the inputs given: rebuild only the tiles whose inputs "
                  "changed and their ancestors");
  cmd->add_option("--max-error", cli->max_error_m,
                  "Finest level's error budget in metres, doubling per coarser level (default: spacing / 30)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--spacing", cli->spacing_m, "Finest post spacing in metres (default: the finest source's, or --detail-spacing with --detail)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", cli->threads, "Worker threads (default: one per core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--name", cli->name, "Database name recorded in the manifest (default: the directory's name)");
  cmd->add_flag("--resume", cli->resume, "Finish an interrupted build in -o, keeping its valid finished tiles");
  cmd->add_flag("-q,--quiet", cli->quiet, "No progress on stderr");
  cmd->add_flag("--no-texture", cli->no_texture, "No terrain textures");
  cmd->add_option("--texture-size", cli->texture_size, "Texels per tile side, a power of two (default 256: a post's spacing)");
  cmd->add_option("--imagery", cli->imagery, "Imagery to drape (any 8-bit raster GDAL reads, in the CRS it declares)");
  cmd->add_flag("--no-culture", cli->no_culture, "No buildings or trees");
  cmd->add_option("--culture", cli->culture.vector_path,
                  "Buildings and trees from a vector file (any OGR format: points, footprints); default: procedural");
  cmd->add_option("--features", cli->features,
                  "Airfields and water to conform the terrain to: any vector file OGR reads, classes by the fvss_class "
                  "property (pipeline/features/feature_set.h)");
  cmd->add_option("--features-crs", cli->features_crs, "CRS of --features when the file declares none (EPSG:4326, ...)");
  cmd->add_option("--feature-band", cli->feature_band_m, "Width in metres of the band that blends each feature into the terrain")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--feature-heights", cli->feature_heights,
                  "surveyed (default): the heights the features give; fit: each feature's given heights moved as a "
                  "whole to the terrain's level under it (over a coarse or biased source)")
      ->check(CLI::IsMember({"surveyed", "fit"}));
  cmd->add_option("--culture-crs", cli->culture.vector_crs, "CRS of --culture when the file declares none (EPSG:4326, ...)");
  cmd->add_option("--city", cli->culture.city, "NAME,LAT,LON: the centre of the procedural city (Shenyang,41.8,123.4)");
  cmd->callback([cli, &exit_code] { exit_code = run_build(*cli); });
}

}  // namespace fvss::pipeline::tool
