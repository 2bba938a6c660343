// BC1 (DXT1, S3TC) block compression as GPUs read it: each 4x4 texel block is 8 bytes, two
// RGB565 end colours and sixteen 2-bit indices, so a texture is 4 bits per texel and is
// uploaded as it is stored (GL_COMPRESSED_RGB_S3TC_DXT1_EXT). Here the sizes and the decoder
// (exports, tests and a runtime fallback need texels); the encoder is the pipeline's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fvss::formats {

inline constexpr std::size_t kBc1BlockBytes = 8;

// Bytes of one level of width x height texels: ceil(w / 4) * ceil(h / 4) blocks.
std::size_t bc1_level_bytes(std::uint32_t width, std::uint32_t height);

// The size of mip level `level` of a base extent: max(1, base >> level).
std::uint32_t mip_extent(std::uint32_t base, int level);

// Decodes one block to 16 RGBA8 texels, row-major from the block's first row. Colour 0 <= colour
// 1 selects the three-colour mode, whose fourth index is transparent black (as the GPU does).
void decode_bc1_block(const std::uint8_t block[kBc1BlockBytes], std::uint8_t rgba_out[64]);

// Decodes a whole level. Precondition: blocks.size() == bc1_level_bytes(width, height).
// Returns width * height RGBA8 texels, rows in the blocks' order.
std::vector<std::uint8_t> decode_bc1_level(std::span<const std::uint8_t> blocks, std::uint32_t width,
                                           std::uint32_t height);

}  // namespace fvss::formats
