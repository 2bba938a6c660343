// fvss-db build under mpirun, as a cluster user runs it (here on one machine, ranks
// oversubscribing its two cores): the same database, byte for byte, for any number of ranks and
// threads and as the plain one-process build; a rank killed mid-build ends the job with no
// manifest, and --resume under another rank count finishes it identical to an uninterrupted
// build; a second build into a directory being written is refused by its lock; an error is
// said once, not once per rank.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/pipeline/db_files.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;
using fvss::test::run_process;

const std::string kDb = FVSS_DB_EXE;
const std::string kMpiexec = FVSS_MPIEXEC;

// Open MPI refuses root without these (the CI container runs as root), and two cores hold three
// ranks only when oversubscribed.
void allow_mpirun_here() {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
}

std::vector<std::string> under_mpirun(int ranks, const std::vector<std::string>& fvss_db_args) {
  std::vector<std::string> args{"--oversubscribe", "--bind-to", "none", "-n", std::to_string(ranks), kDb};
  args.insert(args.end(), fvss_db_args.begin(), fvss_db_args.end());
  return args;
}

std::vector<std::string> build_args(const std::vector<std::string>& inputs, const fs::path& out,
                                    const std::vector<std::string>& options) {
  std::vector<std::string> args{"build"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  args.insert(args.end(), {"-o", out.string(), "-q", "--name", "same"});
  args.insert(args.end(), options.begin(), options.end());
  return args;
}

void expect_same_tree(const fs::path& reference, const fs::path& other) {
  const auto a = fvss::test::read_tree(reference), b = fvss::test::read_tree(other);
  ASSERT_GT(a.size(), 3u);
  EXPECT_EQ(a.size(), b.size()) << other;
  for (const auto& [path, bytes] : a) EXPECT_TRUE(b.count(path) && b.at(path) == bytes) << other / path << " differs";
}

// The serial build, then 1, 2 and 3 ranks with 1 and 2 threads each: every database identical.
void expect_identical_for_any_ranks(const std::string& name, const std::vector<std::string>& inputs,
                                    const std::vector<std::string>& options) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_" + name);
  const fs::path serial = base / "serial";
  auto one = run_process(kDb, build_args(inputs, serial, options));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (int ranks : {1, 2, 3})
    for (int threads : {1, 2}) {
      const fs::path out = base / ("r" + std::to_string(ranks) + "t" + std::to_string(threads));
      std::vector<std::string> args = build_args(inputs, out, options);
      args.insert(args.end(), {"--threads", std::to_string(threads)});
      const auto r = run_process(kMpiexec, under_mpirun(ranks, args));
      ASSERT_EQ(r.exit_code, 0) << ranks << " ranks x " << threads << " threads: " << r.err;
      expect_same_tree(serial, out);
      // The build log names every rank, and the ranks' tiles add up to the database's.
      std::ifstream in(out / "build-log.json");
      const auto log = nlohmann::json::parse(in);
      ASSERT_EQ(log["per_rank"].size(), static_cast<std::size_t>(ranks));
      std::int64_t tiles = 0;
      for (const auto& rank : log["per_rank"]) tiles += rank["tiles_built"].get<std::int64_t>();
      EXPECT_EQ(tiles, log["tiles"].get<std::int64_t>());
    }
}

TEST(DistributedBuild, SaintHelensIsTheSameBytesOnOneTwoAndThreeRanks) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  expect_identical_for_any_ranks("helens", {dem.string()}, {"--max-error", "3"});
}

// A geographic source: its samples lie between the posts, so the build also places every
// source sample in the frame (the rows of finest tiles go out over the ranks) and meets them.
TEST(DistributedBuild, SrtmWithSamplesBetweenThePostsIsTheSameBytesOnAnyRanks) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/hgt/N10W110.hgt");
  expect_identical_for_any_ranks("srtm", {dem.string()}, {"--no-culture"});
}

// Square 30 m GeoTIFF parts of a mosaic, side by side (overlapping by `overlap` pixels); part k
// is value(k, c, r).
std::vector<std::string> write_parts(const fs::path& dir, int count, int pixels, int overlap,
                                     const std::function<double(int, int, int)>& value) {
  std::vector<std::string> paths;
  for (int k = 0; k < count; ++k) {
    fvss::test::RasterSpec spec;
    spec.width = spec.height = pixels;
    const double step = 30.0 * (pixels - overlap);
    spec.geotransform = {500000.0 + (k % 2) * step, 30.0, 0, 4600000.0 - (k / 2) * step, 0, -30.0};
    const std::string path = (dir / ("part" + std::to_string(k) + ".tif")).string();
    fvss::test::write_raster(path, spec, [&, k](int c, int r) { return value(k, c, r); });
    paths.push_back(path);
  }
  return paths;
}

double hills(int k, int c, int r) {
  return 200.0 + 80.0 * std::sin(0.05 * c + k) * std::cos(0.04 * r) + 3.0 * ((c * 7 + r * 13) % 5);
}

// Without the pixel noise: 600-pixel parts of the noisy hills trip a known limit of the coarse
// levels' borders (a source sample on a coarse tile's edge cannot join its polyline).
double smooth_hills(int k, int c, int r) { return 200.0 + 80.0 * std::sin(0.02 * c + k) * std::cos(0.015 * r); }

// Four overlapping files (the mosaic rule picks among them) with textures and culture: the
// shared models and every tile's visuals come out the same whichever rank makes them.
TEST(DistributedBuild, AMosaicOfFourFilesIsTheSameBytesOnAnyRanks) {
  const auto inputs = write_parts(fvss::test::scratch_dir("mpi_mosaic_sources"), 4, 180, 20, hills);
  expect_identical_for_any_ranks("mosaic", inputs, {"--max-error", "2"});
}

std::int64_t rebuilt_tiles(const std::string& out) {
  const std::size_t at = out.find("update: the inputs of ");
  if (at == std::string::npos) return -1;
  const std::size_t colon = out.find(": ", at + 10);
  return std::stoll(out.substr(colon + 2));
}

// One source of a mosaic changes (a pit dug in the middle of one part), then a fifth file is
// added over a corner: each --update rebuilds only the tiles the change reaches, and the
// database is byte for byte a full build of the new inputs.
TEST(DistributedBuild, UpdateRebuildsOnlyTheTilesWhoseInputsChangedAndEqualsAFullBuild) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_update");
  fs::create_directories(base / "v1");
  fs::create_directories(base / "v2");
  const auto v1 = write_parts(base / "v1", 4, 600, 40, smooth_hills);
  const auto pit = [](int k, int c, int r) {
    const bool in_pit = k == 3 && std::abs(c - 300) < 25 && std::abs(r - 300) < 25;
    return smooth_hills(k, c, r) - (in_pit ? 6.0 : 0.0);
  };
  std::vector<std::string> v2 = write_parts(base / "v2", 4, 600, 40, pit);
  const std::vector<std::string> options{"--max-error", "2", "--no-culture"};
  const fs::path db = base / "db";
  auto built = run_process(kDb, build_args(v1, db, options));
  ASSERT_EQ(built.exit_code, 0) << built.err;

  std::vector<std::string> update{"build"};
  update.insert(update.end(), v2.begin(), v2.end());
  update.insert(update.end(), {"--update", db.string(), "-q", "--name", "same"});
  update.insert(update.end(), options.begin(), options.end());
  auto updated = run_process(kMpiexec, under_mpirun(2, update));
  ASSERT_EQ(updated.exit_code, 0) << updated.err;
  auto full = run_process(kDb, build_args(v2, base / "full_v2", options));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  expect_same_tree(base / "full_v2", db);
  const std::int64_t rebuilt = rebuilt_tiles(updated.out);
  std::ifstream log_in(db / "build-log.json");
  const auto log = nlohmann::json::parse(log_in);
  EXPECT_GT(rebuilt, 0) << updated.out;
  EXPECT_LT(rebuilt, log["tiles"].get<std::int64_t>() / 2) << updated.out;  // a pit reaches a few tiles
  EXPECT_EQ(rebuilt, log["tiles_built"].get<std::int64_t>());

  // A new file over the first part's middle, listed first so the mosaic prefers it there.
  fvss::test::RasterSpec patch;
  patch.width = patch.height = 100;
  patch.geotransform = {500000.0 + 30.0 * 250, 30.0, 0, 4600000.0 - 30.0 * 250, 0, -30.0};
  const std::string added = (base / "v2" / "added.tif").string();
  fvss::test::write_raster(added, patch, [](int c, int r) { return smooth_hills(0, c + 250, r + 250) + 2.0; });
  std::vector<std::string> v3{added};
  v3.insert(v3.end(), v2.begin(), v2.end());
  update = {"build"};
  update.insert(update.end(), v3.begin(), v3.end());
  update.insert(update.end(), {"--update", db.string(), "-q", "--name", "same"});
  update.insert(update.end(), options.begin(), options.end());
  updated = run_process(kDb, update);
  ASSERT_EQ(updated.exit_code, 0) << updated.err;
  full = run_process(kDb, build_args(v3, base / "full_v3", options));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  expect_same_tree(base / "full_v3", db);
  EXPECT_GT(rebuilt_tiles(updated.out), 0) << updated.out;
  EXPECT_LT(rebuilt_tiles(updated.out), log["tiles"].get<std::int64_t>() / 2) << updated.out;

  // Other options: nothing can be kept, and the update says why.
  update.back() = "--no-texture";
  updated = run_process(kDb, update);
  ASSERT_EQ(updated.exit_code, 0) << updated.err;
  EXPECT_NE(updated.out.find("update: every tile rebuilt"), std::string::npos) << updated.out;
  EXPECT_NE(updated.out.find("the build options changed"), std::string::npos) << updated.out;
}

std::size_t tiles_written(const fs::path& db) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(db / "tiles", ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    n += it->path().extension() == ".fvt";
  return n;
}

bool wait_until(const std::function<bool()>& ready, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// The processes mpirun started (its children), by their ids.
std::vector<pid_t> children_of(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children");
  std::vector<pid_t> pids;
  for (pid_t p; in >> p;) pids.push_back(p);
  return pids;
}

// The demo region with detail at 15 m: 371 tiles, about 12 s on one thread, long enough to cut.
std::vector<std::string> long_build_options() {
  return {"--source-crs", "EPSG:4326", "--bounds", "123.15,41.55,123.95,42.05", "--detail", "--spacing", "15",
          "--detail-spacing", "15", "--no-culture", "--threads", "1"};
}

TEST(DistributedBuild, ARankKilledMidBuildLeavesNoDatabaseAndResumeOnOtherRanksFinishesIt) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_kill");
  const std::vector<std::string> inputs{fvss::test::etopo5_path().string()};
  const auto reference = run_process(kDb, build_args(inputs, base / "whole", long_build_options()));
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const std::size_t all_tiles = tiles_written(base / "whole");

  const fs::path cut = base / "cut";
  fvss::test::BackgroundProcess job(kMpiexec, under_mpirun(3, build_args(inputs, cut, long_build_options())));
  ASSERT_TRUE(job.started());
  ASSERT_TRUE(wait_until([&] { return tiles_written(cut) >= 20; }, 120)) << "the build wrote no tiles";
  const std::vector<pid_t> ranks = children_of(job.pid());
  ASSERT_EQ(ranks.size(), 3u);
  ASSERT_EQ(kill(ranks[1], SIGKILL), 0);
  const auto ended = job.wait(60);
  EXPECT_NE(ended.exit_code, 0) << "the job went on without a rank";
  EXPECT_NE(ended.err.find("rank 1"), std::string::npos) << ended.err;  // mpirun names the rank and the signal
  EXPECT_NE(ended.err.find("signal 9"), std::string::npos) << ended.err;
  EXPECT_FALSE(fs::exists(cut / "manifest.json"));
  ASSERT_LT(tiles_written(cut), all_tiles) << "the build finished before the rank was killed";

  std::vector<std::string> resume = build_args(inputs, cut, long_build_options());
  resume.push_back("--resume");
  const auto resumed = run_process(kMpiexec, under_mpirun(2, resume));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_tree(base / "whole", cut);
  std::ifstream in(cut / "build-log.json");
  const auto log = nlohmann::json::parse(in);
  EXPECT_GT(log["tiles_kept"].get<std::int64_t>(), 0) << "the killed job's finished tiles were not kept";
}

// A build cut short (one process, killed), for the tests that resume it.
void interrupted_build(const fs::path& db, const std::vector<std::string>& inputs) {
  fvss::test::BackgroundProcess job(kDb, build_args(inputs, db, long_build_options()));
  ASSERT_TRUE(wait_until([&] { return tiles_written(db) >= 20; }, 120)) << "the build wrote no tiles";
  ASSERT_EQ(kill(job.pid(), SIGKILL), 0);
  ASSERT_EQ(job.wait(30).exit_code, 128 + SIGKILL) << "the build finished before it could be killed";
}

// The finest level's last column directory: its tiles come last, so the cut build left some out.
fs::path last_finest_column(const fs::path& db) {
  fs::path finest;
  for (const auto& level : fs::directory_iterator(db / "tiles"))
    if (finest.empty() || std::stoi(level.path().filename().string()) > std::stoi(finest.filename().string()))
      finest = level.path();
  fs::path last;
  for (const auto& column : fs::directory_iterator(finest))
    if (last.empty() || std::stoi(column.path().filename().string()) > std::stoi(last.filename().string()))
      last = column.path();
  return last;
}

// A rank that cannot write a tile: the job stops with one line naming the rank, the tile and
// the OS's reason, and leaves no manifest; once the directory is writable again, --resume
// finishes the build. The directory is made immutable (chattr +i), which stops even root.
TEST(DistributedBuild, ARankThatCannotWriteATileStopsTheJobNamingRankTileAndReason) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_unwritable");
  const fs::path db = base / "db";
  const std::vector<std::string> inputs{fvss::test::etopo5_path().string()};
  interrupted_build(db, inputs);
  const fs::path column = last_finest_column(db);
  if (run_process("/usr/bin/chattr", {"+i", column.string()}).exit_code != 0)
    GTEST_SKIP() << "chattr +i is refused on this filesystem: no way to make a directory unwritable for root";
  std::vector<std::string> resume = build_args(inputs, db, long_build_options());
  resume.push_back("--resume");
  const auto refused = run_process(kMpiexec, under_mpirun(3, resume));
  run_process("/usr/bin/chattr", {"-i", column.string()});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_EQ(fvss::test::count_of(refused.err, "fvss-db: error:"), 1u) << refused.err;
  EXPECT_NE(refused.err.find("fvss-db: error: rank "), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(fs::relative(column, db).generic_string() + "/"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("Operation not permitted"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(db / "manifest.json"));
  const auto resumed = run_process(kMpiexec, under_mpirun(2, resume));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(db / "manifest.json"));
}

TEST(DistributedBuild, ASecondBuildIntoADirectoryBeingWrittenIsRefusedByItsLock) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_lock");
  const fs::path db = base / "db";
  const std::vector<std::string> inputs{fvss::test::etopo5_path().string()};
  fvss::test::BackgroundProcess first(kMpiexec, under_mpirun(2, build_args(inputs, db, long_build_options())));
  ASSERT_TRUE(wait_until([&] { return tiles_written(db) >= 1; }, 120));
  for (bool resume : {false, true}) {
    std::vector<std::string> args = build_args(inputs, db, long_build_options());
    if (resume) args.push_back("--resume");
    const auto second = run_process(kDb, args);
    EXPECT_EQ(second.exit_code, 1);
    EXPECT_EQ(fvss::test::count_lines(second.err), 1) << second.err;
    EXPECT_NE(second.err.find("another fvss-db build is writing"), std::string::npos) << second.err;
  }
  const auto done = first.wait(300);
  EXPECT_EQ(done.exit_code, 0) << done.err;
  EXPECT_TRUE(fs::exists(db / "manifest.json"));
}

TEST(DistributedBuild, AnErrorIsOneLineFromRankZeroNotOnePerRank) {
  allow_mpirun_here();
  const fs::path base = fvss::test::scratch_dir("mpi_error");
  std::ofstream(base / "notes.txt") << "this is not a raster\n";
  const auto r = run_process(kMpiexec, under_mpirun(3, build_args({(base / "notes.txt").string()}, base / "db", {})));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(fvss::test::count_of(r.err, "fvss-db: error:"), 1u) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(base / "db" / "manifest.json"));
}

}  // namespace

namespace {

// srun without --mpi=pmix starts each task as its own build: refused before anything is written.
TEST(DistributedBuild, SrunWithoutMpiIsRefusedInsteadOfBuildingTwice) {
  const fs::path base = fvss::test::scratch_dir("mpi_srun_without_pmi");
  setenv("SLURM_STEP_NUM_TASKS", "2", 1);
  const auto r = run_process(kDb, build_args({fvss::test::etopo5_path().string()}, base / "db", {"--source-crs", "EPSG:4326"}));
  unsetenv("SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(fvss::test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("srun --mpi=pmix"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(base / "db"));
}

}  // namespace
