// Memory freed during a flight goes back to the system (runtime/flight/process_memory.h): what
// keeps a soak's resident set flat while tiles come and go. Measured on this process's own
// resident set, with a pattern of blocks that leaves the allocator free pages it keeps.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "runtime/flight/process_memory.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FVSS_OWN_ALLOCATOR 1  // the sanitizers' allocator, not glibc's, serves malloc
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define FVSS_OWN_ALLOCATOR 1
#endif
#endif

namespace {

using fvss::flight::resident_set_bytes;

constexpr std::size_t kBlock = 4000;       // below any mmap threshold: from the heap's arena
constexpr std::size_t kBlocks = 16 * 1024;  // about 64 MiB

// Allocates and touches kBlocks blocks, then frees all but one in 64 (a block in use in every
// quarter megabyte, so the heap cannot shrink from its top): returns those kept.
std::vector<char*> leave_holes() {
  std::vector<char*> blocks(kBlocks);
  for (char*& b : blocks) {
    b = static_cast<char*>(std::malloc(kBlock));
    std::memset(b, 1, kBlock);
  }
  std::vector<char*> kept;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i % 64 == 63) kept.push_back(blocks[i]);
    else std::free(blocks[i]);
  }
  return kept;
}

TEST(ProcessMemory, FreedPagesGoBackToTheSystemOncePerPeriod) {
  if (resident_set_bytes() == 0) GTEST_SKIP() << "/proc/self/statm cannot be read here";
#if !defined(__GLIBC__) || defined(FVSS_OWN_ALLOCATOR)
  GTEST_SKIP() << "the pages are returned with glibc's malloc_trim, and a sanitizer's allocator serves malloc here";
#endif
  fvss::flight::FreePageReturn returns;
  const std::vector<char*> first = leave_holes();
  const double held = static_cast<double>(resident_set_bytes());
  returns.tick();  // the first tick returns them
  const double after = static_cast<double>(resident_set_bytes());
  // About 63 MiB are free; at least 40 MiB of them must leave the resident set.
  EXPECT_LT(after, held - 40.0 * 1048576) << "resident " << held / 1048576 << " MiB before, " << after / 1048576 << " after";

  const std::vector<char*> second = leave_holes();
  const double held_again = static_cast<double>(resident_set_bytes());
  returns.tick();  // within the period: nothing is done (the viewer calls it every frame)
  EXPECT_GT(static_cast<double>(resident_set_bytes()), held_again - 8.0 * 1048576);
  for (char* b : first) std::free(b);
  for (char* b : second) std::free(b);
}

}  // namespace
