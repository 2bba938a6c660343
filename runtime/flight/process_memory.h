// The process's resident set size and age, for the flight information and the reports.
#pragma once

#include <cstdint>

namespace fvss::flight {

// Bytes resident now (/proc/self/statm), or 0 where that cannot be read.
std::uint64_t resident_set_bytes();
// Seconds since the process started (/proc/self/stat, resolution one clock tick, 10 ms), or a
// negative value where that cannot be read.
double process_age_s();

}  // namespace fvss::flight
