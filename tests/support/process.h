// Runs one of our executables as a user would, and captures what it says.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fvss::test {

struct ProcessResult {
  int exit_code = -1;  // the process's exit status; 128 + N when killed by signal N
  std::string out;
  std::string err;
};

ProcessResult run_process(const std::string& program, const std::vector<std::string>& args);

// One started and left running while the test does other things (drives its window, say).
// The destructor kills it (SIGKILL, by its process id) if it is still running.
class BackgroundProcess {
 public:
  BackgroundProcess(const std::string& program, const std::vector<std::string>& args);
  ~BackgroundProcess();
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;

  bool started() const { return pid_ > 0 || result_.exit_code >= 0; }
  bool running();
  pid_t pid() const { return pid_; }
  // Waits for it to end, at most `timeout_s` (then kills it: exit code 128 + 9).
  ProcessResult wait(double timeout_s);

 private:
  void finished(int status);
  std::string program_, out_path_, err_path_;
  pid_t pid_ = 0;
  ProcessResult result_;
};

// Number of lines in a text (a last line without '\n' counts).
int count_lines(const std::string& text);
// Occurrences of `what` in a text, not overlapping.
std::size_t count_of(const std::string& text, const std::string& what);

}  // namespace fvss::test
