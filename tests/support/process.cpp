#include "tests/support/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <thread>
#include <fstream>
#include <sstream>

extern char** environ;

namespace fvss::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Unique per process and per run: a background process and run_process calls beside it.
std::string temp_name(const char* what) {
  static std::atomic<int> runs{0};
  return std::string(FVSS_TEST_SCRATCH_DIR) + "/proc-" + std::to_string(getpid()) + "-" + std::to_string(runs++) + "-" + what;
}

}  // namespace

BackgroundProcess::BackgroundProcess(const std::string& program, const std::vector<std::string>& args)
    : program_(program), out_path_(temp_name("out")), err_path_(temp_name("err")) {
  std::vector<std::string> argv_storage{program};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Files rather than pipes: no deadlock however much the child writes.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = 0;
  posix_spawn_file_actions_destroy(&actions);
}

BackgroundProcess::~BackgroundProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);  // by its process id, never by name
    waitpid(pid_, nullptr, 0);
  }
  std::remove(out_path_.c_str());
  std::remove(err_path_.c_str());
}

bool BackgroundProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return true;
  finished(status);
  return false;
}

void BackgroundProcess::finished(int status) {
  result_.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  pid_ = 0;
}

ProcessResult BackgroundProcess::wait(double timeout_s) {
  if (!started() && result_.exit_code < 0 && result_.err.empty()) {
    result_.err = "could not start " + program_;
    return result_;
  }
  if (pid_ > 0 && !std::isfinite(timeout_s)) {
    int status = 0;
    waitpid(pid_, &status, 0);
    finished(status);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (pid_ > 0) {  // out of time
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    finished(status);
  }
  result_.out = slurp(out_path_);
  result_.err = slurp(err_path_);
  return result_;
}

ProcessResult run_process(const std::string& program, const std::vector<std::string>& args) {
  BackgroundProcess process(program, args);
  if (!process.started()) return {-1, "", "could not start " + program};
  return process.wait(std::numeric_limits<double>::infinity());
}

int count_lines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace fvss::test
