// The output directory of a build: refusing to overwrite anything that is not ours, and the
// state that lets `--resume` tell whether a half-built directory was made by the same plan.
#pragma once

#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/plan/quadtree_plan.h"

namespace fvss::pipeline {

// What identifies a build: plan geometry, budgets, sources and their checksums, versions.
std::string build_fingerprint(const QuadtreePlan& plan);

// Held by the one process that writes a database (rank 0 of a distributed build) from the
// start of the build to its manifest: an fcntl() lock on DB/.fvss-build/lock, which the kernel
// (or the NFS lock manager) drops when the process ends however it ends, so a killed build
// leaves nothing to clean up before --resume, and a second build into the directory while the
// first runs is refused instead of racing it.
class OutputLock {
 public:
  explicit OutputLock(int fd) : fd_(fd) {}
  OutputLock(OutputLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  OutputLock& operator=(OutputLock&&) = delete;
  ~OutputLock();

 private:
  int fd_;
};

enum class OutputMode {
  kFresh,   // the directory is created (or must be empty); its state is written
  kResume,  // it must hold an unfinished build of the same fingerprint
  kUpdate,  // it must be a complete database; the state of its update (new fingerprint) is written
};
// The directory's lock is taken first, whatever the mode. A resume first removes the tiles an
// interrupted update had marked stale (write_stale_list), so none of them is kept.
Result<OutputLock> prepare_output(const std::string& dir, const std::string& fingerprint, OutputMode mode);

// An update's turn from a complete database to an unfinished one: the tiles it will rebuild and
// those the new plan no longer has are listed in the build state first, then the manifest is
// removed, then those tiles. Killed at any point, the directory is either still the complete
// old database or an unfinished build whose --resume cannot keep a stale tile.
Status write_stale_list(const std::string& dir, const std::vector<std::string>& tile_paths);
Status remove_stale_tiles(const std::string& dir);

}  // namespace fvss::pipeline
