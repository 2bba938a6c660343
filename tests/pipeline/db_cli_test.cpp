// fvss-db build / info / check as a user runs them, on the real DEMs of ../shared/data and on
// ETOPO5: every tile within its budget (check --source re-measures each against the sources),
// identical shared borders (check), byte-identical rebuilds, a killed build resumed, and each
// kind of bad input answered with one error line, a non-zero exit and no manifest.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "formats/manifest_io.h"
#include "tests/pipeline/db_files.h"
#include "tests/pipeline/posts_only_build.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;
using fvss::test::count_lines;
using fvss::test::run_process;

const std::string kDb = FVSS_DB_EXE;

fvss::formats::Manifest read_manifest(const fs::path& db) {
  std::ifstream in(db / "manifest.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto m = fvss::formats::parse_manifest_json(text);
  EXPECT_TRUE(m.ok()) << m.error();
  return m ? *m : fvss::formats::Manifest{};
}

// What check --source holds a database to: the sources' own samples (where the build puts its
// posts on them, pipeline/ingest/aligned_frame.h), or the sources resampled on the posts (where
// it cannot yet: geographic grids, mosaics, turned grids, synthetic detail).
enum class Against { kSamples, kPosts };

// Builds, then checks with the sources; asserts both succeed and every level holds its budget
// against what `against` names. The database's manifest goes to `manifest` when given.
void build_and_check(const std::string& name, const std::vector<std::string>& inputs, const std::vector<std::string>& options,
                     fvss::formats::Manifest* manifest = nullptr, Against against = Against::kPosts) {
  const fs::path dir = fvss::test::scratch_dir("cli_" + name) / "db";
  std::vector<std::string> args{"build"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  args.insert(args.end(), {"-o", dir.string(), "-q"});
  args.insert(args.end(), options.begin(), options.end());
  const auto built = run_process(kDb, args);
  ASSERT_EQ(built.exit_code, 0) << built.err;
  ASSERT_TRUE(fs::exists(dir / "manifest.json"));

  std::vector<std::string> check{"check", dir.string(), "-q", "--against",
                                 against == Against::kSamples ? "samples" : "posts"};
  for (const auto& in : inputs) check.insert(check.end(), {"--source", in});
  // The options that describe the sources, as given to build.
  for (std::size_t k = 0; k < options.size(); ++k) {
    if (options[k] == "--detail") check.push_back(options[k]);
    for (const char* valued : {"--source-crs", "--detail-spacing", "--seed", "--roughness"})
      if (options[k] == valued && k + 1 < options.size()) check.insert(check.end(), {options[k], options[k + 1]});
  }
  const auto checked = run_process(kDb, check);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_NE(checked.out.find(against == Against::kSamples ? "every tile within its budget of the source samples"
                                                         : "re-measured against the sources within their recorded error"),
            std::string::npos)
      << checked.out;

  const auto info = run_process(kDb, {"info", dir.string()});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("level"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("all"), std::string::npos) << info.out;
  if (manifest) *manifest = read_manifest(dir);
}

TEST(DbCli, SaintHelensUsgsDem) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  fvss::formats::Manifest m;
  build_and_check("sainthelens", {dem.string()}, {"--max-error", "2"}, &m, Against::kSamples);
  // The source's own 30 m posts in its own projection, shifted; 327 x 468 posts need 2 levels
  // of 256 intervals, not 3.
  ASSERT_EQ(m.levels.size(), 2u);
  EXPECT_EQ(m.levels.back().post_spacing_m, 30.0);
  EXPECT_NE(m.frame.proj_definition.find("+datum=NAD27"), std::string::npos) << m.frame.proj_definition;
  EXPECT_NEAR(m.frame.grid_rotation_deg, -0.586, 0.01) << "UTM zone 10's grid against true north there";
  // The file's voids (the crater's rim) are not samples: check reports the surface against the
  // build's fill there apart. With posts on the pixels, the filled posts are vertex candidates
  // like the others, so the finest surface is within the budget of the fill too.
  const fs::path db = fs::path(FVSS_TEST_SCRATCH_DIR) / "cli_sainthelens" / "db";
  const auto checked = run_process(kDb, {"check", db.string(), "-q", "--source", dem.string()});
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  const auto at = checked.out.find("  level 1: ");
  ASSERT_NE(at, std::string::npos) << checked.out;
  unsigned long long voids = 0;
  double deviation = -1;
  ASSERT_EQ(std::sscanf(checked.out.c_str() + at, "  level 1: %llu void positions, the surface within %lf m", &voids,
                        &deviation), 2)
      << checked.out;
  EXPECT_GT(voids, 4000u);
  EXPECT_GE(deviation, 0.0);
  EXPECT_LE(deviation, 2.0 + 1e-6);
}

// The error bound is against the user's samples: St Helens meshed from its posts alone in a
// local transverse Mercator (what a build did before source samples between the posts became
// vertices, and what the library still does for a surface given without its files: posts 0.6
// degrees turned against the UTM grid, each a blend of four samples) is within its budget of
// the resampled posts, but a 2125 m crest between neighbours at 2087 and 2084 m is 21 m above
// its surface, and check --source refuses it, naming the tile and the sample.
TEST(DbCli, CheckRefusesADatabaseInBoundOfItsPostsButNotOfItsSamples) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path dir = fvss::test::scratch_dir("cli_posts_not_samples") / "db";
  const fvss::Status built = fvss::test::build_posts_only(dem, dir, "46.187,-122.189", 1);
  ASSERT_TRUE(built.ok()) << built.error();
  const auto posts = run_process(kDb, {"check", dir.string(), "-q", "--source", dem.string(), "--against", "posts"});
  EXPECT_EQ(posts.exit_code, 0) << posts.err;
  const auto samples = run_process(kDb, {"check", dir.string(), "-q", "--source", dem.string()});
  EXPECT_NE(samples.exit_code, 0);
  EXPECT_NE(samples.err.find("tiles break their error budget against the source samples"), std::string::npos) << samples.err;
  EXPECT_NE(samples.err.find("sample 2125.000 m"), std::string::npos) << samples.err;
}

// The same St Helens frame built by fvss-db from the file: the samples between the posts are
// vertex candidates (those within a lattice unit of a tile edge join the edge's polyline), and
// every sample, the 2125 m crest included, is within its level's budget at its own position.
TEST(DbCli, SourceSamplesBetweenThePostsAreMetAtTheirOwnPositions) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path dir = fvss::test::scratch_dir("cli_samples_between_posts") / "db";
  const auto built = run_process(kDb, {"build", dem.string(), "-o", dir.string(), "-q", "--max-error", "1", "--frame",
                                       "46.187,-122.189"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  EXPECT_NE(built.out.find("source samples between the posts (the frame was given with --frame)"), std::string::npos)
      << built.out;
  const auto samples = run_process(kDb, {"check", dir.string(), "-q", "--source", dem.string()});
  EXPECT_EQ(samples.exit_code, 0) << samples.err;
  EXPECT_NE(samples.out.find("every tile within its budget of the source samples"), std::string::npos) << samples.out;
  // info says what the recorded errors are over, and with the sources shows the same table.
  const auto info = run_process(kDb, {"info", dir.string(), "--source", dem.string()});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("from the posts and every source sample at its own position"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("error against the source samples"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("    1       4      148885     1.0000"), std::string::npos) << info.out;
}

// 400 x 400 samples of 30 m in UTM 51N: gentle hills with single-sample spikes and pits of 80 m.
void write_spikes(const fs::path& path) {
  fvss::test::RasterSpec spec;
  spec.width = spec.height = 400;
  spec.geotransform = {500000.0, 30.0, 0.0, 4600000.0, 0.0, -30.0};
  fvss::test::write_raster(path.string(), spec, [](int c, int r) {
    const double ground = 300.0 + 20.0 * std::sin(c * 0.03) * std::cos(r * 0.02);
    if (c % 37 == 11 && r % 41 == 7) return ground + 80.0;
    if (c % 43 == 29 && r % 31 == 13) return ground - 80.0;
    return ground;
  });
}

// Single-sample spikes and pits (80 m over gentle hills) in a projected source: the posts are
// its samples, so the mesher meets each one, and every sample is within the budget at every
// level (check --source measures them from the file).
TEST(DbCli, SingleSampleSpikesAndPitsAreMetWithinBudget) {
  const fs::path dir = fvss::test::scratch_dir("cli_spikes_source");
  write_spikes(dir / "spikes.tif");
  fvss::formats::Manifest m;
  build_and_check("spikes", {(dir / "spikes.tif").string()}, {"--max-error", "0.5"}, &m, Against::kSamples);
  const fs::path db = fs::path(FVSS_TEST_SCRATCH_DIR) / "cli_spikes" / "db";
  const auto checked = run_process(kDb, {"check", db.string(), "-q", "--source", (dir / "spikes.tif").string()});
  EXPECT_NE(checked.out.find("void pixels (filled, not samples): 0"), std::string::npos) << checked.out;
}

// The same spikes and pits with the posts between the samples (a local transverse Mercator
// 8 km off, turned against the UTM grid): each spike is a vertex candidate at its own position
// and met within budget at every level; meshed from the posts alone, 1,231 samples are over
// the 0.5 m budget, the worst 58 m (an 80 m spike blended with its neighbours).
TEST(DbCli, SpikesAndPitsBetweenTheFramesPostsAreMetWithinBudget) {
  const fs::path dir = fvss::test::scratch_dir("cli_spikes_between_source");
  const fs::path tif = dir / "spikes.tif";
  write_spikes(tif);
  const std::vector<std::string> frame{"--frame", "41.5,123.1"};
  std::vector<std::string> options{"--max-error", "0.5"};
  options.insert(options.end(), frame.begin(), frame.end());
  build_and_check("spikes_between", {tif.string()}, options, nullptr, Against::kSamples);

  const fs::path posts_only = dir / "posts_only";
  const fvss::Status built = fvss::test::build_posts_only(tif, posts_only, "41.5,123.1", 0.5);
  ASSERT_TRUE(built.ok()) << built.error();
  const auto refused = run_process(kDb, {"check", posts_only.string(), "-q", "--source", tif.string()});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("tiles break their error budget against the source samples"), std::string::npos)
      << refused.err;
}

TEST(DbCli, ShenyangHfaAndUsgsDemCrops) {
  FVSS_SHARED_FILE_OR_SKIP(img, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.img");
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.dem");
  // ETOPO5 on a geographic grid: its samples lie between the posts and are met at their own
  // positions (the Shenyang crop was 427 m from its 266 m budget before they were vertices).
  build_and_check("shenyang_img", {img.string()}, {}, nullptr, Against::kSamples);
  build_and_check("shenyang_dem", {dem.string()}, {"--max-error", "20"});
}

TEST(DbCli, SrtmTile) {
  FVSS_SHARED_FILE_OR_SKIP(hgt, "dem/hgt/N10W110.hgt");
  build_and_check("srtm", {hgt.string()}, {"--max-error", "1"});
}

TEST(DbCli, GeoTiffs) {
  FVSS_SHARED_FILE_OR_SKIP(elev, "dem/geotiff/elev16_wgs84_512x512.tif");
  FVSS_SHARED_FILE_OR_SKIP(lux, "dem/geotiff/terra_elev_luxembourg.tif");
  FVSS_SHARED_FILE_OR_SKIP(olinda, "dem/geotiff/olinda_dem_utm25s.tif");
  build_and_check("elev16", {elev.string()}, {"--max-error", "8"});
  build_and_check("luxembourg", {lux.string()}, {}, nullptr, Against::kSamples);
  build_and_check("olinda", {olinda.string()}, {"--max-error", "0.5"}, nullptr, Against::kSamples);
}

TEST(DbCli, Etopo5ShenyangRegionWithExplicitCrs) {
  build_and_check("etopo5", {fvss::test::etopo5_path().string()},
                  {"--source-crs", "EPSG:4326", "--bounds", "120,40,126,44", "--max-error", "25"}, nullptr, Against::kSamples);
}

// With --detail the posts default to --detail-spacing (30 m), not ETOPO5's 9 km.
TEST(DbCli, Etopo5WithDetailDefaultsToTheDetailSpacing) {
  fvss::formats::Manifest m;
  build_and_check("etopo5_detail", {fvss::test::etopo5_path().string()},
                  {"--source-crs", "EPSG:4326", "--bounds", "123.3,41.75,123.45,41.85", "--detail"}, &m);
  EXPECT_TRUE(m.synthetic_detail);
  ASSERT_FALSE(m.levels.empty());
  EXPECT_NEAR(m.levels.back().post_spacing_m, 30.0, 30.0 * 0.0175) << "within the plan's fitting tolerance";
}

// The shipped Shenyang Taoxian airfield conformed into ETOPO5 with detail, as `make demo` does:
// check (reading the features from the file the manifest names) finds every outline segment
// a chain of mesh edges and every tile within its recorded error of the posts re-sampled with
// the features laid in afresh; a changed feature file is refused by its digest.
TEST(DbCli, Etopo5WithTheShenyangAirfieldFeatures) {
  const fs::path dir = fvss::test::scratch_dir("cli_features") / "db";
  const std::string features = std::string(FVSS_SOURCE_DIR) + "/data/features/shenyang_zytx.geojson";
  const auto built = run_process(kDb, {"build", fvss::test::etopo5_path().string(), "--source-crs", "EPSG:4326", "--bounds",
                                       "123.40,41.58,123.56,41.70", "--detail", "--no-culture", "--no-texture", "-o",
                                       dir.string(), "-q", "--features", features});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  EXPECT_NE(built.out.find("features: 6 from"), std::string::npos) << built.out;
  const auto m = read_manifest(dir);
  ASSERT_TRUE(m.features.has_value());
  EXPECT_GT(m.features->posts, 100u);
  EXPECT_GT(m.features->segments, 20u);
  const auto checked = run_process(kDb, {"check", dir.string(), "-q", "--source", fvss::test::etopo5_path().string(),
                                         "--source-crs", "EPSG:4326", "--detail", "--against", "posts"});
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_NE(checked.out.find("feature outline segments exact edges"), std::string::npos) << checked.out;
  const fs::path copy = dir.parent_path() / "changed.geojson";
  fs::copy_file(features, copy, fs::copy_options::overwrite_existing);
  std::ofstream(copy, std::ios::app) << "\n";
  const auto changed = run_process(kDb, {"check", dir.string(), "-q", "--features", copy.string()});
  EXPECT_EQ(changed.exit_code, 1);
  EXPECT_NE(changed.err.find("is not the feature file the database was built with"), std::string::npos) << changed.err;
}

// Two 9 km sources at opposite corners of a 27 km box (UTM 51N, 30 m): the box's other two
// corners hold no data, and no tile is built there (their heights would only be the sources'
// edges held outwards). The finest level is 4 x 4 tiles of 7.68 km: the north-western source
// covers columns 0-1 of rows 2-3, the south-eastern one columns 2-3 of rows 0-1; check accepts
// the database with its missing corners, every remaining tile re-measured against the sources.
TEST(DbCli, NoTileWhereNoSourceReaches) {
  const fs::path dir = fvss::test::scratch_dir("cli_disjoint_sources");
  fvss::test::RasterSpec spec;
  spec.width = spec.height = 300;
  const auto hills = [](int c, int r) { return 200.0 + 40.0 * std::sin(c * 0.05) * std::cos(r * 0.04); };
  spec.geotransform = {500000.0, 30.0, 0.0, 4600000.0, 0.0, -30.0};
  fvss::test::write_raster((dir / "north_west.tif").string(), spec, hills);
  spec.geotransform = {518000.0, 30.0, 0.0, 4582000.0, 0.0, -30.0};
  fvss::test::write_raster((dir / "south_east.tif").string(), spec, hills);
  fvss::formats::Manifest m;
  build_and_check("disjoint", {(dir / "north_west.tif").string(), (dir / "south_east.tif").string()},
                  {"--max-error", "2"}, &m);
  ASSERT_EQ(m.levels.size(), 3u);
  const std::vector<fvss::formats::TileRun> expected{{0, 2, 4}, {1, 2, 4}, {2, 0, 2}, {3, 0, 2}};
  EXPECT_EQ(m.finest_tile_runs, expected);
  EXPECT_EQ(m.levels[2].tile_count, 8u);
  EXPECT_EQ(m.levels[1].tile_count, 2u) << "the empty quadrants' parents are not built either";
  EXPECT_EQ(m.tile_count, 1u + 2u + 8u);
  const fs::path db = fs::path(FVSS_TEST_SCRATCH_DIR) / "cli_disjoint" / "db";  // build_and_check's
  EXPECT_FALSE(fs::exists(db / "tiles/2/0/0.fvt")) << "south-west corner: no source";
  EXPECT_FALSE(fs::exists(db / "tiles/2/3/3.fvt")) << "north-east corner: no source";
  EXPECT_TRUE(fs::exists(db / "tiles/2/0/3.fvt"));
  EXPECT_TRUE(fs::exists(db / "tiles/2/3/0.fvt"));
  const auto info = run_process(kDb, {"info", db.string()});
  EXPECT_NE(info.out.find("coverage: 8 of the data box's 4 x 4 finest tiles"), std::string::npos) << info.out;
}

// One source turned 45 degrees (a rotated geotransform): its footprint is a diamond in its
// 12.7 km box. At 10 m posts the finest level is 5 x 5 tiles of 2.56 km; the four corner tiles
// lie wholly outside the diamond (the diamond's edges run 6364 m from the box's corners along
// both axes, and a corner tile reaches 2 x 2560 = 5120 m) and are not built.
TEST(DbCli, NoTileOutsideATurnedSource) {
  const fs::path dir = fvss::test::scratch_dir("cli_turned_source");
  fvss::test::RasterSpec spec;
  spec.width = spec.height = 300;
  const double step = 30.0 / std::sqrt(2.0);
  spec.geotransform = {500000.0, step, step, 4600000.0, step, -step};
  fvss::test::write_raster((dir / "turned.tif").string(), spec,
                           [](int c, int r) { return 300.0 + 25.0 * std::sin(c * 0.07) + 15.0 * std::cos(r * 0.05); });
  fvss::formats::Manifest m;
  build_and_check("turned", {(dir / "turned.tif").string()}, {"--max-error", "2", "--spacing", "10"}, &m);
  ASSERT_EQ(m.levels.size(), 4u);
  EXPECT_EQ(m.levels[3].tile_count, 25u - 4u);
  const fs::path db = fs::path(FVSS_TEST_SCRATCH_DIR) / "cli_turned" / "db";
  for (const char* corner : {"tiles/3/0/0.fvt", "tiles/3/4/0.fvt", "tiles/3/0/4.fvt", "tiles/3/4/4.fvt"})
    EXPECT_FALSE(fs::exists(db / corner)) << corner;
  for (const char* inside : {"tiles/3/1/0.fvt", "tiles/3/2/2.fvt", "tiles/3/4/2.fvt"})
    EXPECT_TRUE(fs::exists(db / inside)) << inside;
}

// fvss-db carries the default aircraft as optimised when it was compiled; what a build writes
// must be exactly what optimising it now gives (`fvss-db model --default-aircraft`).
TEST(DbCli, TheDatabaseAircraftIsTheDefaultAircraftOptimisedNow) {
  const fs::path dir = fvss::test::scratch_dir("cli_aircraft");
  fvss::test::write_raster((dir / "small.tif").string(), {}, [](int c, int r) { return 100.0 + c - r; });
  const auto built = run_process(kDb, {"build", (dir / "small.tif").string(), "-o", (dir / "db").string(), "-q"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const auto made = run_process(kDb, {"model", "--default-aircraft", (dir / "now.fvm").string(), "--quiet"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const auto file = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string in_database = file(dir / "db/models/kitty_hawk_500.fvm");
  EXPECT_GT(in_database.size(), 10000u);
  EXPECT_TRUE(in_database == file(dir / "now.fvm")) << "the embedded aircraft is stale";
}

TEST(DbCli, SameInputAndOptionsGiveByteIdenticalDatabases) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path base = fvss::test::scratch_dir("cli_determinism");
  for (const char* name : {"a", "b"}) {
    const auto r = run_process(kDb, {"build", dem.string(), "-o", (base / name).string(), "-q", "--max-error", "3",
                                     "--name", "helens", "--threads", name[0] == 'a' ? "1" : "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto a = fvss::test::read_tree(base / "a"), b = fvss::test::read_tree(base / "b");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) EXPECT_TRUE(b.count(path) && b.at(path) == bytes) << path << " differs";
}

TEST(DbCli, KilledBuildIsNoDatabaseAndResumeFinishesIt) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path base = fvss::test::scratch_dir("cli_resume");
  const fs::path dir = base / "db";
  // 10 m posts (3x the source's) and one thread: long enough to be cut.
  std::vector<std::string> args{kDb, "build", dem.string(), "-o", dir.string(), "-q", "--spacing", "10", "--max-error", "1",
                                "--threads", "1", "--name", "cut"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, kDb.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  auto tiles_done = [&] {
    std::size_t n = 0;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir / "tiles", ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      n += it->path().extension() == ".fvt";
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (tiles_done() < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the build finished before it could be killed";
  EXPECT_FALSE(fs::exists(dir / "manifest.json"));
  const auto info = run_process(kDb, {"info", dir.string()});
  EXPECT_NE(info.exit_code, 0);
  const auto check = run_process(kDb, {"check", dir.string()});
  EXPECT_NE(check.exit_code, 0);
  EXPECT_NE(check.err.find("unfinished build"), std::string::npos) << check.err;

  // Resumed on every core: the thread count is no part of the plan, so the cut build's tiles
  // are kept (and the rest is built twice as fast).
  std::vector<std::string> resume(args.begin() + 1, args.end() - 4);
  resume.insert(resume.end(), {"--name", "cut", "--resume"});
  const auto resumed = run_process(kDb, resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(" kept)"), std::string::npos) << resumed.out;
  const auto checked = run_process(kDb, {"check", dir.string(), "-q", "--source", dem.string()});
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
}

// One line on stderr, non-zero exit, and nothing that looks like a complete database.
void expect_refused(const std::vector<std::string>& args, const fs::path& out, const std::string& says) {
  const auto r = run_process(kDb, args);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fvss-db: error:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
}

TEST(DbCli, BadInputIsOneErrorLineAndNoDatabase) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path base = fvss::test::scratch_dir("cli_bad_input");
  const fs::path out = base / "db";

  const fs::path text = base / "notes.txt";
  std::ofstream(text) << "this is not a raster\n";
  expect_refused({"build", text.string(), "-o", out.string()}, out, "notes.txt");

  const fs::path truncated = base / "truncated.dem";
  fs::copy_file(dem, truncated);
  fs::resize_file(truncated, fs::file_size(truncated) / 3);
  expect_refused({"build", truncated.string(), "-o", out.string()}, out, "truncated.dem");

  const fs::path empty = base / "all_nodata.tif";
  fvss::test::RasterSpec spec;
  spec.nodata = -9999;
  fvss::test::write_raster(empty.string(), spec, [](int, int) { return -9999.0; });
  expect_refused({"build", empty.string(), "-o", out.string()}, out, "no-data");

  expect_refused({"build", fvss::test::etopo5_path().string(), "-o", out.string(), "--bounds", "120,40,126,44"}, out,
                 "--source-crs");
  expect_refused({"build", dem.string(), "-o", out.string(), "--bounds", "10,10,11,11"}, out, "outside");
  expect_refused({"build", dem.string(), "-o", out.string(), "--spacing", "0.001"}, out, "absurd");
  expect_refused({"build", dem.string(), "-o", out.string(), "--max-error", "0.00001"}, out, "too small");
  const fs::path bowtie = base / "bowtie.geojson";
  std::ofstream(bowtie) << R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"fvss_class": "apron", "name": "X"}, )"
                           R"("geometry": {"type": "Polygon", "coordinates": [[[-122.2, 46.2], [-122.19, 46.21], [-122.19, 46.2], [-122.2, 46.21], [-122.2, 46.2]]]}}]})";
  expect_refused({"build", dem.string(), "-o", out.string(), "--features", bowtie.string()}, out, "invalid geometry");
  expect_refused({"build", dem.string(), "-o", out.string(), "--features", (base / "missing.geojson").string()}, out,
                 "missing.geojson");

  const fs::path file = base / "a_file";
  std::ofstream(file) << "x";
  expect_refused({"build", dem.string(), "-o", (file / "db").string()}, file / "db", "cannot create");

  expect_refused({"info", (base / "nothing_here").string()}, base / "nothing_here", "not a database");
  expect_refused({"check", (base / "nothing_here").string()}, base / "nothing_here", "not a database");
}

}  // namespace
