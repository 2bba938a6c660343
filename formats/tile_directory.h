// Inside the tile codec: the directory of a .fvt file (fixed header, child references, section
// table, directory CRC) and the limits decoding enforces. Not for other rooms; they use
// formats/tile_codec.h.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_codec.h"

namespace fvss::formats {

inline constexpr std::size_t kPackedVertexBytes = 12;  // u32 u, u32 v, u16 height_q, 2 x i8 normal
inline constexpr std::size_t kSectionEntryBytes = 24;
inline constexpr std::size_t kCoreSectionCount = 3;    // VERT, SURF, SKRT, always first, in this order
// A zstd section may claim at most this many raw bytes per stored byte (the encoder obeys it too).
inline constexpr std::size_t kMaxZstdRatio = 64;

struct SectionPayload {
  std::uint32_t type = 0;
  SectionCompression compression = SectionCompression::kStored;
  std::uint32_t raw_size = 0;
  std::vector<std::uint8_t> stored;
};

// CRC-32 with the IEEE polynomial, as zlib, gzip and PNG compute it.
std::uint32_t crc32_of(std::span<const std::uint8_t> bytes);

// The whole file: directory, then the payloads back to back in the given order.
std::vector<std::uint8_t> write_tile_file(const Tile& tile, const std::vector<SectionPayload>& sections);

// Parses and checks the directory; with verify_checksum off the directory CRC is not compared.
Result<TileDirectory> read_tile_directory(std::span<const std::uint8_t> prefix, bool verify_checksum = true);

}  // namespace fvss::formats
