// `make install` gives a user the two tools and the project's data in one prefix, and the
// installed tools work from there: fly the installed aircraft definition, write the installed
// default aircraft model's twin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"

using fvss::test::run_process;
namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Install, PutsTheToolsAndTheirDataUnderThePrefix) {
  const fs::path prefix = fvss::test::scratch_dir("install") / "prefix";
  fs::remove_all(prefix);
  const auto installed = run_process(FVSS_CMAKE_COMMAND, {"--install", FVSS_BUILD_DIR, "--prefix", prefix.string()});
  ASSERT_EQ(installed.exit_code, 0) << installed.err << installed.out;

  for (const char* tool : {"fvss-db", "fvss-fly"}) {
    const auto version = run_process((prefix / "bin" / tool).string(), {"--version"});
    EXPECT_EQ(version.exit_code, 0) << tool << ": " << version.err;
    EXPECT_EQ(version.out, std::string(tool) + " " FVSS_EXPECTED_VERSION "\n");
  }
  const fs::path data = prefix / "share/fvss";
  for (const char* file : {"aircraft/kitty_hawk_500.json", "aircraft/README.md", "configs/shenyang.json",
                           "routes/low_level_300m_agl.json", "checkcases/atmos_02_initial.json",
                           "models/kitty_hawk_500.fvm"})
    EXPECT_TRUE(fs::is_regular_file(data / file)) << file;

  // The installed flight model flies the installed aircraft: the paper's trim for one second.
  const fs::path csv = prefix.parent_path() / "trim.csv";
  const auto flown = run_process((prefix / "bin/fvss-fly").string(),
                                 {"fdm", "--vehicle", (data / "aircraft/kitty_hawk_500.json").string(), "--trim",
                                  "250,3000", "--duration", "1", "--csv", csv.string()});
  EXPECT_EQ(flown.exit_code, 0) << flown.err;
  EXPECT_TRUE(fs::is_regular_file(csv));

  // The installed model is the one fvss-db writes for the default aircraft, byte for byte.
  const fs::path written = prefix.parent_path() / "aircraft.fvm";
  const auto model =
      run_process((prefix / "bin/fvss-db").string(), {"model", "--default-aircraft", written.string(), "--quiet"});
  ASSERT_EQ(model.exit_code, 0) << model.err;
  EXPECT_EQ(bytes_of(written), bytes_of(data / "models/kitty_hawk_500.fvm"));
}
