// A tile's terrain texture, carried as the tile's extra section "TEXR" (byte layout:
// formats/VISUAL-FORMATS.md): one BC1 image with its full mip chain, already in the form the GPU
// samples, and where its texels lie on the tile.
//
// Texel placement: the centre of base-level texel (0, 0) is at (texel_origin_x_m,
// texel_origin_y_m) relative to the tile's south-west corner, texels are texel_size_m apart,
// row 0 is the southern row. The pipeline centres the outermost texels on the tile's edges, so
// neighbouring tiles sample the same colour along a shared edge. A vertex at tile-local (x, y)
// has texture coordinates s = (0.5 + (x - texel_origin_x_m) / texel_size_m) / width, likewise t.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_check.h"

namespace fvss::formats {

inline constexpr std::uint32_t kSectionTexture = fourcc("TEXR");
inline constexpr std::uint16_t kTextureSectionVersion = 1;
inline constexpr std::uint32_t kMaxTextureExtent = 4096;

enum class TextureEncoding : std::uint8_t { kBc1 = 1 };
enum class TextureOrigin : std::uint8_t { kBakedFromElevation = 0, kDrapedImagery = 1 };

struct TileTexture {
  TextureEncoding encoding = TextureEncoding::kBc1;
  TextureOrigin origin = TextureOrigin::kBakedFromElevation;
  std::uint32_t width = 0;   // base level, a power of two in 4..kMaxTextureExtent
  std::uint32_t height = 0;
  double texel_origin_x_m = 0;
  double texel_origin_y_m = 0;
  double texel_size_m = 0;  // base level; level k's texels are 2^k times as large
  // levels[k] holds mip level k's blocks (bc1_level_bytes(mip_extent(width, k), ...)); the chain
  // is complete, down to 1 x 1.
  std::vector<std::vector<std::uint8_t>> levels;

  bool operator==(const TileTexture&) const = default;
};

// Precondition: check_tile_texture(texture) is Ok (asserted). Same texture, same bytes.
TileSection encode_texture_section(const TileTexture& texture);

// Ok when the encoding is known, the extents are powers of two in range, the chain is complete
// with each level of its exact size, and the placement is finite with a positive texel size.
Status check_tile_texture(const TileTexture& texture);

// Bounds-checked against hostile bytes: sizes are checked before allocation, one error line.
Result<TileTexture> decode_texture_section(std::span<const std::uint8_t> bytes);

// The texel bytes a TEXR section's texture occupies once uploaded (all its levels), read from
// its header alone; 0 when the header is not a valid one. For memory budgets, without decoding.
std::size_t texture_section_texel_bytes(std::span<const std::uint8_t> bytes);

// The tile's section of `type`, or nullptr (tiles carry each visual section at most once).
const TileSection* find_section(const Tile& tile, std::uint32_t type);

}  // namespace fvss::formats
