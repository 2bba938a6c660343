#include "tests/clients/client_support.h"

#include <gtest/gtest.h>

#include "tests/support/shared_data.h"

namespace fvss::test {

namespace fs = std::filesystem;

std::optional<fs::path> st_helens_database(const std::string& name) {
  const auto dem = shared_file("dem/usgsdem/SainteHelens.dem");
  if (!dem) return std::nullopt;
  const fs::path dir = scratch_dir(name) / "db";
  const auto r = run_process(FVSS_DB_EXE, {"build", dem->string(), "-o", dir.string(), "-q", "--city",
                                           "Toutle,46.21,-122.14"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

fs::path export_database(const fs::path& db, const std::string& format, const std::string& name) {
  const fs::path out = scratch_dir(name) / "export";
  const auto r = run_process(FVSS_DB_EXE, {"export", db.string(), "--format", format, out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

std::optional<ProcessResult> run_web_script(const std::string& script, const std::vector<std::string>& args,
                                            std::string* why) {
  const fs::path web = fs::path(FVSS_SOURCE_DIR) / "tests" / "web";
  if (!fs::exists("/usr/bin/node")) {
    *why = "node is missing: make deps installs it";
    return std::nullopt;
  }
  if (!fs::exists(web / "node_modules" / "gltf-validator")) {
    *why = "tests/web/node_modules is missing: make deps installs the npm packages";
    return std::nullopt;
  }
  std::vector<std::string> all{(web / script).string()};
  all.insert(all.end(), args.begin(), args.end());
  return run_process("/usr/bin/node", all);
}

}  // namespace fvss::test
