#include "tests/support/xvfb.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace fvss::test {
namespace {

// Reads the display number Xvfb writes once it accepts connections ("N\n").
std::string read_display_number(int fd) {
  std::string text;
  char c = 0;
  while (read(fd, &c, 1) == 1 && c != '\n') text += c;
  return text;
}

}  // namespace

void XvfbEnvironment::SetUp() {
  if (const char* given = std::getenv("FVSS_TEST_DISPLAY")) {
    setenv("DISPLAY", given, 1);
    return;
  }
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const std::string fd_text = std::to_string(fds[1]);
  std::vector<std::string> args{"Xvfb", "-displayfd", fd_text, "-screen", "0", "1280x720x24",
                                "-nolisten", "tcp", "-noreset"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", 0, 0);
  const int rc = posix_spawnp(&pid_, "Xvfb", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  ASSERT_EQ(rc, 0) << "could not start Xvfb (install it with `make deps`)";
  const std::string number = read_display_number(fds[0]);
  close(fds[0]);
  ASSERT_FALSE(number.empty()) << "Xvfb started but reported no display";
  setenv("DISPLAY", (":" + number).c_str(), 1);
}

void XvfbEnvironment::TearDown() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
  pid_ = 0;
}

}  // namespace fvss::test
