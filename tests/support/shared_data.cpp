#include "tests/support/shared_data.h"

namespace fvss::test {

std::optional<std::filesystem::path> shared_file(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(FVSS_SHARED_DATA_DIR) / relative;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return std::filesystem::canonical(path);
}

std::filesystem::path etopo5_path() { return FVSS_ETOPO5_PATH; }

std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(FVSS_TEST_SCRATCH_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace fvss::test
