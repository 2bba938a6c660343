// The .fvt tile file: one Tile, losslessly, in a versioned, checksummed, section-based layout
// (byte layout: formats/TILE-FORMAT.md). Pure functions without shared state: the pipeline
// encodes and the runtime decodes on as many threads as they like.
//
// Decoding treats its input as hostile: every size is checked before it is used, nothing is
// allocated beyond a fixed multiple of the input's size, and any defect gives one error line
// ("bad magic ...", "unsupported tile format version 7 ...", "section VERT checksum mismatch",
// "truncated at byte N ...", "surface index 12 = 900 is out of range ..."). It never crashes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_check.h"

namespace fvss::formats {

// Bytes before the child references; read this many first to learn the directory's size.
inline constexpr std::size_t kTileFixedHeaderBytes = 128;

enum class SectionCompression : std::uint8_t { kStored = 0, kZstd = 1 };

// One entry of the section table: where a section's bytes are and how to check them.
struct TileSectionInfo {
  std::uint32_t type = 0;
  SectionCompression compression = SectionCompression::kStored;
  std::uint32_t offset = 0;       // from the start of the file
  std::uint32_t stored_size = 0;  // bytes in the file
  std::uint32_t raw_size = 0;     // bytes after decompression
  std::uint32_t crc32 = 0;        // CRC-32 (IEEE, as zlib/PNG) of the stored bytes
};

// A tile file's directory: the tile's header, its mesh's quantisation and counts, and where each
// section is. Enough to walk a database without decoding meshes.
struct TileDirectory : TileHeader {
  std::uint16_t format_version = 0;
  std::uint32_t file_size = 0;
  std::uint32_t directory_size = 0;  // fixed header + child references + section table + CRC
  double height_offset_m = 0, height_step_m = 0;
  std::uint32_t vertex_count = 0, surface_vertex_count = 0;
  std::uint32_t index_count = 0, surface_index_count = 0;
  std::vector<TileSectionInfo> sections;  // in file order

  std::uint32_t surface_triangle_count() const { return surface_index_count / 3; }
};

// Same Tile, same bytes (for a given zstd and meshoptimizer build). Precondition:
// check_tile(tile) is Ok (asserted); the pipeline checks before it encodes.
std::vector<std::uint8_t> encode_tile(const Tile& tile);

// Starts every triangle at the corner meshoptimizer's index codec would, in both the surface
// and the skirt range; triangle order, winding and the drawn mesh are unchanged. Tiles written
// after this are about 7% smaller (no rotation stream, see TILE-FORMAT.md); tiles written without
// it still round-trip exactly. For meshes without degenerate triangles, applying it twice
// changes nothing.
void canonicalise_triangle_rotation(TileMesh& mesh);

struct DecodeOptions {
  // Off only for fuzzing the inner decoders, which random bytes would never reach otherwise.
  bool verify_checksums = true;
};

Result<Tile> decode_tile(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});

// Reads and checks (magic, version, directory checksum, section ranges) only the directory.
// `prefix` is the whole file or at least its first directory_size bytes; the file's total size
// is taken from the header, so section ranges are checked against it, not against `prefix`.
Result<TileDirectory> peek_tile_directory(std::span<const std::uint8_t> prefix);

}  // namespace fvss::formats
