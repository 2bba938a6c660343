// Reading a file whole, bounded: the one way every room reads a file it did not just write
// (databases, tiles, models, configurations, vehicle files). A limit is always given, so a huge
// or endless file (a FIFO, /dev/zero) is one error, never an exhausted memory.
//
// Errors name the file as the caller calls it (`name`, by default the path):
// "NAME: no such file", "NAME: not a regular file", "NAME: 300000000 bytes, more than the
// 268435456 allowed", "NAME: read 10 of 20 bytes".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::formats {

Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& path, std::uintmax_t limit_bytes,
                                            const std::string& name = {});
// The first min(size, max_bytes) bytes of a regular file: for headers of larger files.
Result<std::vector<std::uint8_t>> read_file_prefix(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                                   const std::string& name = {});
Result<std::string> read_text_file(const std::filesystem::path& path, std::uintmax_t limit_bytes,
                                   const std::string& name = {});

}  // namespace fvss::formats
