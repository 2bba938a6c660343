// Where tests find the real data of ../shared/data, and the skip that says so when it is absent
// (a user's clone has no ../shared; CI and developer machines do).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

namespace fvss::test {

// The absolute path of a file under ../shared/data, or nullopt when it is not there.
std::optional<std::filesystem::path> shared_file(const std::string& relative);

// ETOPO5 from Debian's ferret-datasets; `make deps` installs it, so it is always present.
std::filesystem::path etopo5_path();

// A fresh, empty directory for one test, removed by the next run of the same test.
std::filesystem::path scratch_dir(const std::string& name);

}  // namespace fvss::test

// Declares `var` as the path of a shared data file, or skips the test with a clear message.
#define FVSS_SHARED_FILE_OR_SKIP(var, relative)                                             \
  const auto var##_found = ::fvss::test::shared_file(relative);                             \
  if (!var##_found)                                                                         \
    GTEST_SKIP() << "../shared/data/" << (relative) << " is absent: this test needs the "  \
                 << "shared real-data folder next to the repository";                      \
  const std::filesystem::path var = *var##_found
