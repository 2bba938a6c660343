// The build driver and the checker together, on analytic surfaces: a build that check accepts
// (error bound on every tile re-measured from the surface, identical shared borders, skirts),
// byte-identical rebuilds whatever the thread count, an interrupted build that never looks
// complete and resumes to the same bytes, and check catching each kind of damage.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/file_write.h"
#include "formats/tile_codec.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/check/db_check.h"
#include "tests/pipeline/analytic_surface.h"
#include "tests/pipeline/db_files.h"
#include "tests/support/shared_data.h"

namespace fvss::pipeline {
namespace {

namespace fs = std::filesystem;

test::AnalyticSurface small_surface(double side_m = 5110) {
  return test::AnalyticSurface(side_m, side_m * 0.75, 10, test::rugged_terrain(800, 12, 7));
}

BuildOptions options_for(const fs::path& dir, int threads) {
  BuildOptions o;
  o.output_dir = dir.string();
  o.plan.max_error_m = 0.5;
  o.threads = threads;
  o.progress = false;
  o.created_by = "build_test";
  o.name = "test";  // the default name is the directory's, which differs between the copies compared
  return o;
}

TEST(Build, CheckAcceptsTheDatabaseAndReMeasuresEveryTileFromTheSurface) {
  const auto surface = small_surface();
  const fs::path dir = test::scratch_dir("build_check") / "db";
  auto report = build_database(surface, options_for(dir, 2));
  ASSERT_TRUE(report.ok()) << report.error();
  // 511 x 383 intervals of 10 m: two finest tiles of 256 intervals a side each way, one root.
  EXPECT_EQ(report->manifest.levels.size(), 2u);
  EXPECT_EQ(report->manifest.tile_count, 4u + 1u);
  for (const auto& level : report->manifest.levels) EXPECT_LE(level.max_measured_error_m, level.error_budget_m);
  EXPECT_FALSE(fs::exists(dir / kBuildStateDir)) << "a finished build leaves no scratch state";

  CheckOptions check;
  check.sources = &surface;
  auto result = check_database(dir.string(), check);
  ASSERT_TRUE(result.ok()) << result.error();
  EXPECT_TRUE(result->ok()) << result->failures.front();
  EXPECT_EQ(result->tiles_remeasured, report->manifest.tile_count);
  EXPECT_GT(result->borders_compared, 0u);
  EXPECT_LE(result->worst_remeasured_over_recorded_m, 0.0) << "re-measured from the same surface: never above the record";
}

TEST(Build, IsByteIdenticalWhateverTheThreadCount) {
  const auto surface = small_surface();
  const fs::path base = test::scratch_dir("build_determinism");
  ASSERT_TRUE(build_database(surface, options_for(base / "one", 1)).ok());
  ASSERT_TRUE(build_database(surface, options_for(base / "two", 2)).ok());
  const auto one = test::read_tree(base / "one"), two = test::read_tree(base / "two");
  ASSERT_EQ(one.size(), two.size());
  for (const auto& [path, bytes] : one) {
    ASSERT_TRUE(two.count(path)) << path;
    EXPECT_TRUE(bytes == two.at(path)) << path << " differs between a 1-thread and a 2-thread build";
  }
}

TEST(Build, RefusesToOverwriteAndToResumeWhatIsNotAnUnfinishedBuild) {
  const auto surface = small_surface(2550);
  const fs::path dir = test::scratch_dir("build_refuse") / "db";
  ASSERT_TRUE(build_database(surface, options_for(dir, 2)).ok());
  auto again = build_database(surface, options_for(dir, 2));
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().find("not empty"), std::string::npos) << again.error();
  auto resume = options_for(dir, 2);
  resume.resume = true;
  auto resumed = build_database(surface, resume);
  ASSERT_FALSE(resumed.ok());
  EXPECT_NE(resumed.error().find("already a complete database"), std::string::npos) << resumed.error();
}

pid_t spawn_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

std::size_t finished_tiles(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir / "tiles", ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    n += it->path().extension() == ".fvt" && !formats::is_partial_path(it->path());
  return n;
}

TEST(Build, KilledMidBuildNeverLooksCompleteAndResumesToTheSameBytes) {
  const fs::path base = test::scratch_dir("build_resume");
  const std::string child = FVSS_BUILD_CHILD_EXE;
  // The reference: the same build, uninterrupted.
  const pid_t whole = spawn_child({child, (base / "whole").string(), "2049", "2"});
  int status = 0;
  waitpid(whole, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  // One thread, killed (SIGKILL: no handler, no cleanup) once some but not all tiles are done.
  const fs::path cut = base / "cut";
  const pid_t pid = spawn_child({child, cut.string(), "2049", "1"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (finished_tiles(cut) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before it could be killed";
  const std::size_t left = finished_tiles(cut);
  ASSERT_GT(left, 0u);
  ASSERT_LT(left, 85u) << "the child finished before it could be killed";
  EXPECT_FALSE(fs::exists(cut / kManifestFile)) << "an interrupted build must not look complete";
  auto not_a_db = check_database(cut.string(), {});
  ASSERT_FALSE(not_a_db.ok());
  EXPECT_NE(not_a_db.error().find("unfinished build"), std::string::npos) << not_a_db.error();

  // A writer killed mid-file leaves its hidden temporary (formats/file_write.h); plant one
  // where the kill may not have left any.
  fs::create_directories(cut / "tiles/1/0");
  std::ofstream(cut / "tiles/1/0/.0.partial-99999.fvt") << "half a tile";

  const pid_t resumed = spawn_child({child, cut.string(), "2049", "2", "--resume"});
  waitpid(resumed, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Whatever the kill left half-written is gone: the same files, byte for byte.
  const auto a = test::read_tree(base / "whole"), b = test::read_tree(cut);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) EXPECT_TRUE(b.count(path) && bytes == b.at(path)) << path;
}

TEST(Check, FindsCorruptionBrokenBordersMissingTilesAndErrorsOverTheRecord) {
  const auto surface = small_surface();
  const fs::path base = test::scratch_dir("check_damage");
  const fs::path good = base / "good";
  ASSERT_TRUE(build_database(surface, options_for(good, 2)).ok());
  auto damaged = [&](const std::string& name) {
    const fs::path dir = base / name;
    fs::copy(good, dir, fs::copy_options::recursive);
    return dir;
  };
  auto first_failure = [](const fs::path& dir, const ElevationSurface* sources) {
    CheckOptions o;
    o.sources = sources;
    auto r = check_database(dir.string(), o);
    EXPECT_TRUE(r.ok());
    EXPECT_FALSE(r->ok()) << dir;
    return r->failures.empty() ? std::string() : r->failures.front();
  };

  const fs::path flipped = damaged("flipped");
  test::flip_byte(flipped / "tiles/1/1/1.fvt", 200);
  EXPECT_NE(first_failure(flipped, nullptr).find("tiles/1/1/1.fvt"), std::string::npos);

  const fs::path missing = damaged("missing");
  fs::remove(missing / "tiles/1/0/1.fvt");
  // The same words every reader of a database gives for an absent tile (formats::Database).
  EXPECT_NE(first_failure(missing, nullptr).find("tiles/1/0/1.fvt: no such file"), std::string::npos);

  // A tile whose east border vertex is lifted by one height step: re-encoded with valid
  // checksums, so only the border comparison can see it.
  const fs::path border = damaged("border");
  {
    auto bytes = formats::read_file(border / "tiles/1/0/0.fvt", formats::kMaxDatabaseFileBytes);
    auto tile = formats::decode_tile(*bytes);
    ASSERT_TRUE(tile.ok());
    for (std::uint32_t k = 0; k < tile->mesh.surface_vertex_count; ++k)
      if (tile->mesh.vertices[k].u == 256 && tile->mesh.vertices[k].v > 0 && tile->mesh.vertices[k].v < 256) {
        tile->mesh.vertices[k].height_q += 1;
        break;
      }
    ASSERT_TRUE(formats::write_file_atomically(border / "tiles/1/0/0.fvt", formats::encode_tile(*tile)).ok());
  }
  const std::string border_failure = first_failure(border, nullptr);
  EXPECT_NE(border_failure.find("border vertices differ"), std::string::npos) << border_failure;

  // Check against other sources (the terrain 3 m higher in one corner): re-measured errors
  // exceed what the tiles record.
  const test::AnalyticSurface other(5110, 5110 * 0.75, 10, [base_fn = test::rugged_terrain(800, 12, 7)](double x, double y) {
    return base_fn(x, y) + (x < 1000 && y < 1000 ? 3.0 : 0.0);
  });
  const std::string remeasured = first_failure(good, &other);
  EXPECT_NE(remeasured.find("re-measured error"), std::string::npos) << remeasured;
}

}  // namespace
}  // namespace fvss::pipeline
