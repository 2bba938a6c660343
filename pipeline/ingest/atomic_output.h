// Output files that never look complete before they are: a writer creates them under a hidden
// temporary name in the destination's directory (".NAME.partial-PID.EXT", same file system, so
// the final rename is atomic), and commit() renames every one of them at the end. Without
// commit() (an error, an exception) the temporaries are removed; a killed process leaves only
// hidden ".partial" files, never a file under the name the user asked for.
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
