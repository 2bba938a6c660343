#include "tests/app/hills_database.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {

namespace fs = std::filesystem;

const fs::path& hills_database() {
  static const fs::path db = [] {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path dir = scratch_dir("fly_database_" + test);
    const fs::path grid = write_hills_grid(dir, {241, 181, 123.3, 41.75});
    const auto r = run_process(FVSS_DB_EXE, {"build", grid.string(), "--source-crs", "EPSG:4326", "--spacing", "40",
                                             "--no-culture", "-o", (dir / "hills").string(), "-q"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir / "hills";
  }();
  return db;
}

}  // namespace fvss::test
