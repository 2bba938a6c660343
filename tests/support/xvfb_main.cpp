// main() of the test programs that render: GoogleTest with a private Xvfb display.
#include <gtest/gtest.h>

#include "tests/support/xvfb.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new fvss::test::XvfbEnvironment);
  return RUN_ALL_TESTS();
}
