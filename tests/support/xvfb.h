// A private X server for rendering tests: each test program that renders starts its own Xvfb
// on a free display (Xvfb picks it and tells us through -displayfd, so parallel test programs
// never collide) and sets DISPLAY for itself and the processes it starts.
// FVSS_TEST_DISPLAY=:N uses an existing display instead.
#pragma once

#include <gtest/gtest.h>

#include <sys/types.h>

namespace fvss::test {

class XvfbEnvironment : public ::testing::Environment {
 public:
  void SetUp() override;
  void TearDown() override;

 private:
  pid_t pid_ = 0;
};

}  // namespace fvss::test
