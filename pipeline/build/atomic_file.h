// Files that appear whole or not at all: written to "<path>.tmp" and renamed over `path`, so a
// killed build leaves only .tmp files behind, which nothing reads.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::pipeline {

Status write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes);
Status write_file_atomically(const std::string& path, const std::string& text);
Result<std::vector<std::uint8_t>> read_whole_file(const std::string& path);

}  // namespace fvss::pipeline
