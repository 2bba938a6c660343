// Runs one of our executables as a user would, and captures what it says.
#pragma once

#include <string>
#include <vector>

namespace fvss::test {

struct ProcessResult {
  int exit_code = -1;  // the process's exit status; 128 + N when killed by signal N
  std::string out;
  std::string err;
};

ProcessResult run_process(const std::string& program, const std::vector<std::string>& args);

// Number of lines in a text (a last line without '\n' counts).
int count_lines(const std::string& text);

}  // namespace fvss::test
