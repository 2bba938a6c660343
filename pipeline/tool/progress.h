// Progress of a long command on stderr, only when it is a terminal (logs and tests stay clean):
// one line rewritten in place, "label: 42% (12.3 s)", and a final newline.
#pragma once

#include <chrono>
#include <string>

namespace fvss::pipeline::tool {

class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();
  void operator()(double fraction_done);

 private:
  std::string label_;
  bool enabled_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fvss::pipeline::tool
