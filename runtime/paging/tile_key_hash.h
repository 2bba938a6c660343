// Hashing tile keys for unordered containers: level, x and y (each < 2^24) packed without overlap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "formats/tile_key.h"

namespace fvss::paging {

struct TileKeyHash {
  std::size_t operator()(const formats::TileKey& key) const {
    const std::uint64_t packed = std::uint64_t(key.level) << 48 | std::uint64_t(key.x) << 24 | key.y;
    return static_cast<std::size_t>(packed * 0x9E3779B97F4A7C15ull >> 16);
  }
};

}  // namespace fvss::paging
