// Progress of a long stage of fvss-db (build, check, synth) on stderr, the one reporter of the
// pipeline: done/total, rate and ETA. On a terminal one line is
// rewritten in place; otherwise (a log, a test) a line at most every few seconds.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace fvss::pipeline {

class Progress {
 public:
  Progress(std::string what, std::string unit, std::int64_t total, bool enabled);
  void update(std::int64_t done);  // thread-safe
  void finish();

 private:
  void print(std::int64_t done, bool final);
  std::string what_, unit_;
  std::int64_t total_;
  bool enabled_, terminal_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
  std::int64_t done_ = 0;
};

}  // namespace fvss::pipeline
