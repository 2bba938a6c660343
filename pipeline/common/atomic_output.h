// Several output files that appear together, written by someone else (GDAL drivers), by the
// project's one convention for files that never look complete before they are
// (formats/file_write.h): add() gives each its hidden temporary path in the destination's
// directory, commit() renames every one of them at the end. Without commit() (an error, an
// exception) the temporaries are removed. Single files use formats::write_file_atomically.
#pragma once

#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::pipeline {

class AtomicOutputs {
 public:
  AtomicOutputs() = default;
  AtomicOutputs(const AtomicOutputs&) = delete;
  AtomicOutputs& operator=(const AtomicOutputs&) = delete;
  ~AtomicOutputs();

  // A temporary path for `final_path`, after checking its directory exists and is writable.
  Result<std::string> add(const std::string& final_path);

  // Renames every temporary (and any side file a driver wrote next to it, e.g. HFA's .ige) to
  // its final name.
  Status commit();

 private:
  struct Entry {
    std::string temporary, final_path;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace fvss::pipeline
