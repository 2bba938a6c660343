#include "runtime/flight/process_memory.h"

#include <dirent.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <ctime>

namespace fvss::flight {

std::uint64_t resident_set_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int read = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  if (read != 2) return 0;
  return static_cast<std::uint64_t>(resident) * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

double process_age_s() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return -1;
  char text[1024] = {};
  const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  // Field 22 (starttime, clock ticks after boot) follows the command name in parentheses,
  // which may itself hold spaces: count from the last ')'.
  const char* p = std::strrchr(text, ')');
  if (!n || !p) return -1;
  unsigned long long start_ticks = 0;
  int field = 2;
  for (const char* c = p + 1; *c && field < 22; ++c)
    if (*c == ' ' && ++field == 22 && std::sscanf(c + 1, "%llu", &start_ticks) != 1) return -1;
  timespec boot{};
  if (clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return -1;
  return boot.tv_sec + boot.tv_nsec * 1e-9 - static_cast<double>(start_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

int open_file_count() {
  DIR* dir = opendir("/proc/self/fd");
  if (!dir) return -1;
  int count = 0;
  while (const dirent* e = readdir(dir))
    if (e->d_name[0] != '.') ++count;
  closedir(dir);
  return count - 1;  // the directory's own descriptor, open while it was read
}

std::uint64_t heap_free_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  return static_cast<std::uint64_t>(mallinfo2().fordblks);
#else
  return 0;
#endif
}

void release_free_heap_pages() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void FreePageReturn::tick() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  release_free_heap_pages();
  next_ = now + kPeriod;
}

void return_large_blocks_to_the_system() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);  // a fixed threshold: no dynamic raising
#endif
}

std::uint64_t heap_in_use_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 m = mallinfo2();
  return static_cast<std::uint64_t>(m.uordblks) + static_cast<std::uint64_t>(m.hblkhd);  // small blocks + mmapped
#else
  return 0;
#endif
}

}  // namespace fvss::flight
