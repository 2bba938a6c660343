#include "pipeline/tool/progress.h"

#include <unistd.h>

#include <cstdio>

namespace fvss::pipeline::tool {

Progress::Progress(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (enabled_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

void Progress::operator()(double fraction_done) {
  const int percent = static_cast<int>(fraction_done * 100.0);
  if (!enabled_ || percent == last_percent_) return;
  last_percent_ = percent;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s: %3d%% (%.1f s)", label_.c_str(), percent, seconds);
  std::fflush(stderr);
}

}  // namespace fvss::pipeline::tool
