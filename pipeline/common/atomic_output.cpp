#include "pipeline/common/atomic_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "formats/file_write.h"

namespace fvss::pipeline {
namespace {

namespace fs = std::filesystem;

// Side files drivers write next to their main file (HFA spill files beyond 2 GiB).
const char* const kSideExtensions[] = {".ige"};

}  // namespace

AtomicOutputs::~AtomicOutputs() {
  if (committed_) return;
  std::error_code ec;
  for (const Entry& e : entries_) {
    fs::remove(e.temporary, ec);
    for (const char* ext : kSideExtensions) fs::remove(fs::path(e.temporary).replace_extension(ext), ec);
  }
}

Result<std::string> AtomicOutputs::add(const std::string& final_path) {
  const fs::path target(final_path);
  if (target.filename().empty()) return Error{final_path + ": not a file name"};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error{final_path + ": the directory " + dir.string() + " does not exist"};
  if (fs::is_directory(target, ec)) return Error{final_path + ": is a directory"};
  const std::string tmp = formats::partial_path(dir / target.filename()).string();
  // Try the temporary for real: permission bits alone say nothing to root or on read-only mounts.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{final_path + ": cannot write in " + dir.string() + " (" + std::strerror(errno) + ")"};
  ::close(fd);
  ::unlink(tmp.c_str());
  entries_.push_back({tmp, final_path});
  return tmp;
}

Status AtomicOutputs::commit() {
  for (const Entry& e : entries_) {
    std::error_code ec;
    for (const char* ext : kSideExtensions) {
      const fs::path side = fs::path(e.temporary).replace_extension(ext);
      if (fs::exists(side, ec)) fs::rename(side, fs::path(e.final_path).replace_extension(ext), ec);
    }
    fs::rename(e.temporary, e.final_path, ec);
    if (ec) return Error{e.final_path + ": cannot be written (" + ec.message() + ")"};
  }
  committed_ = true;
  return Ok{};
}

}  // namespace fvss::pipeline
