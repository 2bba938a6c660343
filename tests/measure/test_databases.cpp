#include "tests/measure/test_databases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "tests/support/hills_grid.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::test {

namespace fs = std::filesystem;

namespace {

// About 20 x 20 km of the hills grid.
fs::path write_hills(const fs::path& dir) { return write_hills_grid(dir, {289, 217, 123.28, 41.71}); }

fs::path fvss_db_build(const std::vector<std::string>& args, const fs::path& output) {
  std::vector<std::string> all = {"build"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"-o", output.string(), "-q"});
  const ProcessResult r = run_process(FVSS_DB_EXE, all);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return output;
}

}  // namespace

fs::path build_hills_database(const fs::path& dir) {
  return fvss_db_build({write_hills(dir).string(), "--source-crs", "EPSG:4326", "--spacing", "10", "--max-error", "2"}, dir / "hills");
}

fs::path build_coarse_shenyang_database(const fs::path& dir) {
  return fvss_db_build({etopo5_path().string(), "--source-crs", "EPSG:4326", "--bounds", "123.15,41.55,123.95,42.05",
                        "--detail", "--spacing", "240", "--detail-spacing", "240", "--name", "shenyang-coarse"},
                       dir / "shenyang");
}

fs::path write_test_config(const fs::path& dir, const fs::path& database, const std::string& paging) {
  const fs::path path = dir / "config.json";
  std::ofstream(path) << R"({"format": "fvss-app-1", "database": ")" << database.string() << R"(",
    "aircraft": {"vehicle": ")" << FVSS_SOURCE_DIR << R"(/data/aircraft/kitty_hawk_500.json"},
    "initial": {"north_m": 0, "east_m": 0, "altitude_m": 1200, "airspeed_km_h": 250},
    "window": {"width_px": 800, "height_px": 450},
    "weather": {"visibility_m": 30000, "time": "2024-06-21T10:30:00+08:00"},
    "paging": )" << paging << "}\n";
  return path;
}

fs::path write_hills_route(const fs::path& dir) {
  const fs::path path = dir / "hills_route.json";
  std::ofstream(path) << R"({"format": "fvss-route-1", "name": "hills test route",
    "initial": {"north_m": -7000, "east_m": -6000, "altitude_m": 1200, "heading_deg": 40, "airspeed_km_h": 250},
    "autopilot": {"engaged": true, "route": [
      {"north_m": 5000, "east_m": 5000, "altitude_m": 1200},
      {"north_m": 6000, "east_m": -5000, "altitude_m": 1200}]}})";
  return path;
}

}  // namespace fvss::test
