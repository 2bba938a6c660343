// Paging databases on disk: one the codec wrote (the view completes, the bytes read are the
// files' sizes, the deterministic model charges exactly them); damaged files (deleted,
// truncated, corrupted) are each one warning naming the file and its defect while their
// parents stay and the run goes on; a directory that is no database is one clear error; and a
// database fvss-db built from a real DEM pages and answers height queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numeric>

#include "runtime/paging/database_loader.h"
#include "runtime/paging/pager.h"
#include "tests/runtime/support/analytic_database.h"
#include "tests/runtime/support/paging_harness.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using fvss::formats::TileKey;
using namespace fvss::paging;
namespace fs = std::filesystem;

const fvss::test::AnalyticDatabase& db() {
  static const fvss::test::AnalyticDatabase database = [] {
    fvss::test::AnalyticSpec spec;
    spec.levels = 6;
    spec.root_size_m = 10240;
    spec.height_m = fvss::test::hills_m;
    return fvss::test::AnalyticDatabase(spec);
  }();
  return database;
}

fs::path written(const std::string& name) {
  const fs::path dir = fvss::test::scratch_dir(name);
  fvss::test::write_database(db(), dir);
  return dir;
}

std::unique_ptr<Pager> pager_over(const PagedDatabase& database, PagerOptions options) {
  return std::make_unique<Pager>(database.layout, database.loader, std::move(options));
}

bool settle(Pager& pager, const ViewCamera& camera, double& t) {
  return fvss::test::settle_pager(pager, camera, t, true);
}

const ViewCamera& camera() {
  static const ViewCamera value = fvss::test::pilot_view(db(), 2500, 2000, 300, 0.8, 0.3);
  return value;
}

}  // namespace

TEST(DatabasePaging, PagesWhatTheCodecWroteAndChargesTheBytesRead) {
  const fs::path dir = written("database_paging_ok");
  auto database = open_paged_database(dir);
  ASSERT_TRUE(database.ok()) << database.error();
  PagerOptions options;
  const LoadModel model{0.003, 50e-9};
  options.deterministic = model;
  auto pager = pager_over(*database, options);
  double t = 0;
  ASSERT_TRUE(fvss::test::settle_pager(*pager, camera(), t, false));
  const PagerStats& stats = pager->stats();
  EXPECT_EQ(stats.requests_failed, 0u);
  EXPECT_EQ(stats.evictions, 0u);
  std::uint64_t file_bytes = 0;
  for (const auto& [key, tile] : db().tiles())
    if (pager->tile(key)) file_bytes += fs::file_size(dir / fvss::formats::tile_path(key));
  EXPECT_EQ(stats.bytes_read, file_bytes);
  const double modelled = std::accumulate(stats.load_time_s.begin(), stats.load_time_s.end(), 0.0);
  EXPECT_NEAR(modelled, model.per_tile_s * stats.requests_completed + model.per_byte_s * file_bytes, 1e-9);
  EXPECT_GT(pager->drawn().size(), 20u);
  const auto h = pager->heights()->height_at(2500, 2000);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->ground.height_m, fvss::test::hills_m(2500, 2000), db().manifest().levels[h->level].max_measured_error_m + 1e-3);
}

TEST(DatabasePaging, DamagedFilesAreOneWarningEachAndTheirParentsStay) {
  const fs::path dir = written("database_paging_damaged");
  PagerOptions options;
  options.policy = PagerPolicy::kReactive;  // only what the view needs: each bad tile is one it wants
  // A camera high over the south of the database, looking north; three level-3 tiles it draws,
  // with different parents, are then deleted, truncated and corrupted.
  const ViewCamera wide = fvss::test::pilot_view(db(), 3000, 1500, 1200, M_PI / 2, 0.6);
  std::vector<TileKey> victims;
  {
    auto intact = open_paged_database(dir);
    ASSERT_TRUE(intact.ok()) << intact.error();
    auto pager = pager_over(*intact, options);
    double t = 0;
    ASSERT_TRUE(settle(*pager, wide, t));
    for (const TileKey& key : pager->drawn())
      if (key.level == 3 && std::none_of(victims.begin(), victims.end(), [&](auto& v) { return v.parent() == key.parent(); }))
        victims.push_back(key);
    ASSERT_GE(victims.size(), 3u);
    victims.resize(3);
  }
  fs::remove(dir / fvss::formats::tile_path(victims[0]));
  const fs::path truncated = dir / fvss::formats::tile_path(victims[1]);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  const fs::path corrupted = dir / fvss::formats::tile_path(victims[2]);
  {
    std::fstream f(corrupted, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(corrupted) / 2));
    f.write("\xde\xad\xbe\xef\xde\xad\xbe\xef", 8);
  }
  auto database = open_paged_database(dir);
  ASSERT_TRUE(database.ok()) << database.error();
  auto warnings = std::make_shared<std::vector<std::string>>();
  options.warn = [warnings](const std::string& line) { warnings->push_back(line); };
  auto pager = pager_over(*database, options);
  double t = 0;
  ASSERT_TRUE(settle(*pager, wide, t));
  for (int i = 0; i < 100; ++i) pager->update({t += 1.0 / 60, wide, {}});
  ASSERT_EQ(warnings->size(), 3u);
  EXPECT_EQ(pager->stats().requests_failed, 3u);
  const char* defects[] = {"no such file", "bytes but its header says", "checksum"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = fvss::formats::tile_path(victims[i]);
    const auto line = std::find_if(warnings->begin(), warnings->end(),
                                   [&](const std::string& w) { return w.find(path) != std::string::npos; });
    ASSERT_NE(line, warnings->end()) << path;
    EXPECT_NE(line->find(defects[i]), std::string::npos) << *line;
    EXPECT_EQ(std::count(line->begin(), line->end(), '\n'), 0);
    const auto& drawn = pager->drawn();
    EXPECT_NE(std::find(drawn.begin(), drawn.end(), victims[i].parent()), drawn.end()) << path;
  }
}

TEST(DatabasePaging, ADirectoryThatIsNoDatabaseIsOneClearError) {
  const fs::path empty = fvss::test::scratch_dir("database_paging_empty");
  auto none = open_paged_database(empty);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("not a database"), std::string::npos) << none.error();
  const fs::path bad = written("database_paging_bad_manifest");
  std::ofstream(bad / "manifest.json") << "{\"format_version\": 1, \"name\": 3}";
  auto broken = open_paged_database(bad);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().find("manifest.json"), std::string::npos) << broken.error();
  EXPECT_EQ(broken.error().find('\n'), std::string::npos);
}

TEST(DatabasePaging, ADatabaseFvssDbBuiltFromARealDemPages) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path dir = fvss::test::scratch_dir("database_paging_st_helens") / "db";
  const auto built = fvss::test::run_process(FVSS_DB_EXE, {"build", dem.string(), "-o", dir.string(), "--quiet"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  auto database = open_paged_database(dir);
  ASSERT_TRUE(database.ok()) << database.error();
  const auto& manifest = database->manifest;
  PagerOptions options;
  auto pager = pager_over(*database, options);
  // 300 m above the highest point, over the middle of the data, looking north and down: close
  // enough that the root's error (2 m) spans more than 2 px and the finest level is needed.
  const double x = (manifest.data_min_x_m + manifest.data_max_x_m) / 2;
  const double y = (manifest.data_min_y_m + manifest.data_max_y_m) / 2;
  const ViewCamera view = look_along({x, y, manifest.max_height_m + 300}, Vec3{0, 1, -0.5}, {0, 0, 1}, 1.0, 1.6, 720);
  double t = 0;
  ASSERT_TRUE(settle(*pager, view, t));
  EXPECT_EQ(pager->stats().requests_failed, 0u);
  const auto& drawn = pager->drawn();
  ASSERT_FALSE(drawn.empty());
  EXPECT_TRUE(std::any_of(drawn.begin(), drawn.end(), [&](const TileKey& k) {
    return k.level + 1 == static_cast<int>(manifest.levels.size());
  })) << "the finest level is drawn near the camera";
  const auto h = pager->heights()->height_at(x, y);
  ASSERT_TRUE(h);
  EXPECT_GE(h->ground.height_m, manifest.min_height_m - 1);
  EXPECT_LE(h->ground.height_m, manifest.max_height_m + 1);
  EXPECT_GT(h->ground.normal[2], 0.0);
}
