#include "pipeline/assembly/build_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/file_write.h"
#include "formats/manifest.h"
#include "formats/tile.h"
#include "pipeline/assembly/build_driver.h"

namespace fvss::pipeline {
namespace fs = std::filesystem;

std::string build_fingerprint(const QuadtreePlan& plan) {
  nlohmann::json sources = nlohmann::json::array();
  for (const auto& s : plan.surface.sources) sources.push_back({s.path, s.sha256, s.driver});
  char numbers[512];
  std::snprintf(numbers, sizeof numbers, "%.17g %.17g %.17g %d %.17g %lld %lld", plan.origin_x_m, plan.origin_y_m,
                plan.spacing_m, plan.finest_level, plan.finest_error_m, static_cast<long long>(plan.last_data_column),
                static_cast<long long>(plan.last_data_row));
  if (plan.vertex_units != 1)  // so the fingerprints of builds on the posts keep their bytes
    std::snprintf(numbers + std::strlen(numbers), sizeof numbers - std::strlen(numbers), " units %d", plan.vertex_units);
  const nlohmann::json j = {{"tile_format", formats::kTileFormatVersion},
                            {"manifest_format", formats::kManifestFormatVersion},
                            {"frame", plan.surface.frame.proj_definition},
                            {"plan", numbers},
                            {"synthetic_detail", plan.surface.synthetic_detail},
                            {"sources", sources}};
  return j.dump(2) + "\n";
}

namespace {

// What the interrupted build was writing when it was killed: half-written temporaries that
// nothing reads, removed so the finished database holds only its own files.
Status remove_partial_files(const fs::path& root) {
  std::error_code ec;
  std::vector<fs::path> partial;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() && formats::is_partial_path(it->path())) partial.push_back(it->path());
  if (ec) return Error{"cannot list " + root.string() + ": " + ec.message()};
  for (const fs::path& file : partial)
    if (!fs::remove(file, ec) && ec) return Error{"cannot remove " + file.string() + ": " + ec.message()};
  return Ok{};
}

constexpr const char* kLockFile = "lock";
constexpr const char* kStaleFile = "stale.txt";

// The process holding the lock on `file`, 0 when nobody does (or there is no such file).
pid_t lock_holder(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  struct flock probe{};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  const pid_t holder = ::fcntl(fd, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK ? probe.l_pid : 0;
  ::close(fd);
  return holder;
}

std::string held_by(const std::string& dir, pid_t pid) {
  return "another fvss-db build is writing " + dir + " (process " + std::to_string(pid) +
         " holds its lock): wait for it to end, or stop it and --resume";
}

Result<OutputLock> take_lock(const std::string& dir, const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return Error{"cannot create " + file.string() + ": " + std::strerror(errno)};
  struct flock lock{};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (::fcntl(fd, F_SETLK, &lock) != 0) {
    const int why = errno;
    ::close(fd);
    if (why == EACCES || why == EAGAIN) return Error{held_by(dir, lock_holder(file))};
    return Error{"cannot lock " + file.string() + ": " + std::strerror(why)};
  }
  return OutputLock(fd);
}

}  // namespace

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

Status write_stale_list(const std::string& dir, const std::vector<std::string>& tile_paths) {
  std::string text;
  for (const std::string& p : tile_paths) text += p + "\n";
  const fs::path root(dir);
  if (Status s = formats::write_file_atomically(root / kBuildStateDir / kStaleFile, text); !s) return s;
  std::error_code ec;
  if (!fs::remove(root / kManifestFile, ec) && ec) return Error{"cannot remove " + (root / kManifestFile).string() + ": " + ec.message()};
  return remove_stale_tiles(dir);
}

Status remove_stale_tiles(const std::string& dir) {
  const fs::path root(dir);
  const fs::path list = root / kBuildStateDir / kStaleFile;
  std::error_code ec;
  if (!fs::exists(list, ec)) return Ok{};
  auto text = formats::read_text_file(list, formats::kMaxManifestBytes * 64);
  if (!text) return Error{"cannot read " + list.string() + ": " + text.error()};
  std::size_t start = 0;
  while (start < text->size()) {
    const std::size_t end = text->find('\n', start);
    const std::string path = text->substr(start, end - start);
    start = end == std::string::npos ? text->size() : end + 1;
    if (path.empty() || path.find("..") != std::string::npos) continue;  // only our own tile paths
    if (!fs::remove(root / path, ec) && ec) return Error{"cannot remove " + (root / path).string() + ": " + ec.message()};
  }
  if (!fs::remove(list, ec) && ec) return Error{"cannot remove " + list.string() + ": " + ec.message()};
  return Ok{};
}

Result<OutputLock> prepare_output(const std::string& dir, const std::string& fingerprint, OutputMode mode) {
  const bool resume = mode == OutputMode::kResume;
  std::error_code ec;
  const fs::path root(dir);
  const fs::path state = root / kBuildStateDir / "state.json";
  const fs::path lock_file = root / kBuildStateDir / kLockFile;
  if (const pid_t holder = lock_holder(lock_file)) return Error{held_by(dir, holder)};
  if (resume) {
    if (fs::exists(root / kManifestFile, ec))
      return Error{dir + " is already a complete database (manifest.json exists): nothing to resume"};
    auto previous = formats::read_text_file(state, formats::kMaxManifestBytes);
    if (!previous) return Error{dir + " holds no unfinished build to resume (no " + state.string() + ")"};
    if (*previous != fingerprint)
      return Error{dir + " was started with other inputs or options: cannot resume it with these"};
    auto lock = take_lock(dir, lock_file);
    if (!lock) return lock.take_error();
    if (Status s = remove_partial_files(root); !s) return s.take_error();
    if (Status s = remove_stale_tiles(dir); !s) return s.take_error();
    return lock;
  }
  if (mode == OutputMode::kUpdate) {
    if (!fs::exists(root / kManifestFile, ec))
      return Error{dir + " is not a complete database (no manifest.json): nothing to update (an update cut short is "
                         "finished by --resume -o " + dir + " with the new inputs)"};
    fs::create_directories(root / kBuildStateDir, ec);
    if (ec) return Error{"cannot create " + (root / kBuildStateDir).string() + ": " + ec.message()};
    auto lock = take_lock(dir, lock_file);
    if (!lock) return lock.take_error();
    if (Status s = formats::write_file_atomically(state, fingerprint); !s) return s.take_error();
    return lock;
  }
  if (fs::exists(root, ec) && !fs::is_empty(root, ec))
    return Error{dir + " exists and is not empty (use --resume to finish an interrupted build there)"};
  fs::create_directories(root / kBuildStateDir, ec);
  if (ec) return Error{"cannot create " + dir + ": " + ec.message()};
  auto lock = take_lock(dir, lock_file);
  if (!lock) return lock.take_error();
  fs::create_directories(root / "tiles", ec);
  if (ec) return Error{"cannot create " + (root / "tiles").string() + ": " + ec.message()};
  if (Status s = formats::write_file_atomically(state, fingerprint); !s) return s.take_error();
  return lock;
}

}  // namespace fvss::pipeline
