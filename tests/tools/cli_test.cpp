// The two executables behave like well-mannered command-line tools: --help and --version
// answer on stdout and exit 0; a wrong subcommand or option is one line on stderr, exit non-zero.
#include <gtest/gtest.h>

#include "tests/support/process.h"

using fvss::test::count_lines;
using fvss::test::run_process;

namespace {

class Cli : public ::testing::TestWithParam<const char*> {};

std::string tool_name(const std::string& exe) { return exe.substr(exe.find_last_of('/') + 1); }

}  // namespace

TEST_P(Cli, HelpListsUsage) {
  const auto r = run_process(GetParam(), {"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--version"), std::string::npos) << r.out;
}

TEST_P(Cli, VersionNamesToolAndVersion) {
  const auto r = run_process(GetParam(), {"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, tool_name(GetParam()) + " " FVSS_EXPECTED_VERSION "\n");
}

TEST_P(Cli, UnknownOptionIsOneLineAndNonZero) {
  const auto r = run_process(GetParam(), {"--no-such-option"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind(tool_name(GetParam()) + ": error:", 0), 0u) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Tools, Cli, ::testing::Values(FVSS_DB_EXE, FVSS_FLY_EXE));

TEST(FvssDb, UnknownSubcommandIsOneLineAndNonZero) {
  const auto r = run_process(FVSS_DB_EXE, {"frobnicate"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST(FvssDb, ProbeOfMissingFileIsOneLineAndNonZero) {
  const auto r = run_process(FVSS_DB_EXE, {"probe", "/nonexistent/dem.img"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/dem.img"), std::string::npos) << r.err;
}
