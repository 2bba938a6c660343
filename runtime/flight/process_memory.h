// The process's resident set size, age and open files, for the flight information and the reports.
#pragma once

#include <chrono>
#include <cstdint>

namespace fvss::flight {

// Bytes resident now (/proc/self/statm), or 0 where that cannot be read.
std::uint64_t resident_set_bytes();
// Seconds since the process started (/proc/self/stat, resolution one clock tick, 10 ms), or a
// negative value where that cannot be read.
double process_age_s();
// File descriptors open now (/proc/self/fd), or -1 where that cannot be read: what a soak
// watches for leaked handles.
int open_file_count();
// Bytes the C heap has handed out and not had back (glibc's mallinfo2, every arena), or 0 where
// unknown: against the resident set it tells a leak (this grows) from memory the allocator
// keeps after it was freed (only the resident set grows).
std::uint64_t heap_in_use_bytes();
// Large blocks (tile files and meshes being decoded) from their own mappings, returned to the
// system when freed. glibc's default raises that threshold after each such free, after which
// the blocks come from the heap arenas, which keep the pages: on a 2-hour soak over the demo
// database the heap in use stayed at 4-19 MiB while the resident set ratcheted up with every
// new transient peak (+3.8 MiB/h, make soak). Called once at startup.
void return_large_blocks_to_the_system();
// Bytes free inside the heap's arenas (mallinfo2's fordblks): kept by the allocator, resident
// until returned; or 0 where unknown.
std::uint64_t heap_free_bytes();
// Returns the free pages inside every arena to the system (malloc_trim). The viewer's many
// threads (loaders, llvmpipe's rasterisers) leave free holes between blocks still in use that
// the allocator does not give back by itself: in a 10-minute hand-flown session over the demo
// database at a 96 MiB budget the resident set only ever rose, by steps of about 30 MiB (316 to
// 351 MiB), while the pager's tiles stayed at 94 MiB. With this every 10 s (a few
// milliseconds) it falls back again (348 to 319 MiB in a 5-minute session), though the arenas'
// free bytes still grow (7 to 58 MiB: holes smaller than a page).
void release_free_heap_pages();

// release_free_heap_pages() every 10 wall seconds, from the loop of whatever flies the database
// (the viewer's frame loop, the headless flight's), so both keep the same memory. A headless
// 2-hour soak without it ratcheted the resident set up to each new transient peak of the heap
// (the heap in use, net of the recorder, swung between 2 and 19 MiB with the route while the
// resident set rose from 24 to 30 MiB: +2.1 MiB/h, make soak).
class FreePageReturn {
 public:
  // Returns the pages when the period has passed since the last return; costs a few
  // milliseconds when it does, a clock read when not.
  void tick();

 private:
  static constexpr std::chrono::seconds kPeriod{10};
  std::chrono::steady_clock::time_point next_{};
};

}  // namespace fvss::flight
