#include "pipeline/common/progress.h"

#include <unistd.h>

#include <cstdio>

namespace fvss::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

}  // namespace

Progress::Progress(std::string what, std::string unit, std::int64_t total, bool enabled)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total), enabled_(enabled), terminal_(isatty(2) != 0),
      start_(Clock::now()), last_(start_) {}

void Progress::update(std::int64_t done) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  done_ = std::max(done_, done);
  const auto now = Clock::now();
  if (seconds_between(last_, now) < (terminal_ ? 0.25 : 5.0)) return;
  last_ = now;
  print(done_, false);
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  print(total_, true);
}

void Progress::print(std::int64_t done, bool final) {
  const double elapsed = seconds_between(start_, Clock::now());
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  const double percent = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  char eta[48] = "";
  if (!final && rate > 0) std::snprintf(eta, sizeof eta, ", ETA %.0f s", static_cast<double>(total_ - done) / rate);
  else if (final) std::snprintf(eta, sizeof eta, " in %.1f s", elapsed);
  std::fprintf(stderr, "%sfvss-db: %s %lld/%lld %s (%.0f%%), %.1f %s/s%s%s", terminal_ ? "\r" : "", what_.c_str(),
               static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(), percent, rate, unit_.c_str(),
               eta, terminal_ && !final ? "\033[K" : "\n");
  std::fflush(stderr);
}

}  // namespace fvss::pipeline
