#include "formats/bc1.h"

#include <algorithm>
#include <cassert>

namespace fvss::formats {

std::size_t bc1_level_bytes(std::uint32_t width, std::uint32_t height) {
  return std::size_t{(width + 3) / 4} * ((height + 3) / 4) * kBc1BlockBytes;
}

std::uint32_t mip_extent(std::uint32_t base, int level) { return std::max<std::uint32_t>(1, base >> level); }

namespace {

// RGB565 to 8 bits a channel by bit replication, which is what the S3TC specification and
// Mesa's decoder use (so exports show the texels the GPU shows).
void expand_565(std::uint16_t c, std::uint8_t out[4]) {
  const unsigned r = c >> 11 & 31, g = c >> 5 & 63, b = c & 31;
  out[0] = static_cast<std::uint8_t>(r << 3 | r >> 2);
  out[1] = static_cast<std::uint8_t>(g << 2 | g >> 4);
  out[2] = static_cast<std::uint8_t>(b << 3 | b >> 2);
  out[3] = 255;
}

std::uint8_t mix(unsigned a, unsigned b, unsigned wa, unsigned wb, unsigned d) {
  return static_cast<std::uint8_t>((wa * a + wb * b) / d);
}

}  // namespace

void decode_bc1_block(const std::uint8_t block[kBc1BlockBytes], std::uint8_t rgba_out[64]) {
  const std::uint16_t c0 = static_cast<std::uint16_t>(block[0] | block[1] << 8);
  const std::uint16_t c1 = static_cast<std::uint16_t>(block[2] | block[3] << 8);
  std::uint8_t palette[4][4];
  expand_565(c0, palette[0]);
  expand_565(c1, palette[1]);
  for (int ch = 0; ch < 3; ++ch) {
    if (c0 > c1) {
      palette[2][ch] = mix(palette[0][ch], palette[1][ch], 2, 1, 3);
      palette[3][ch] = mix(palette[0][ch], palette[1][ch], 1, 2, 3);
    } else {
      palette[2][ch] = mix(palette[0][ch], palette[1][ch], 1, 1, 2);
      palette[3][ch] = 0;
    }
  }
  palette[2][3] = 255;
  palette[3][3] = c0 > c1 ? 255 : 0;
  const std::uint32_t bits = static_cast<std::uint32_t>(block[4]) | static_cast<std::uint32_t>(block[5]) << 8 |
                             static_cast<std::uint32_t>(block[6]) << 16 | static_cast<std::uint32_t>(block[7]) << 24;
  for (int i = 0; i < 16; ++i) std::copy_n(palette[bits >> (2 * i) & 3], 4, rgba_out + 4 * i);
}

std::vector<std::uint8_t> decode_bc1_level(std::span<const std::uint8_t> blocks, std::uint32_t width,
                                           std::uint32_t height) {
  assert(blocks.size() == bc1_level_bytes(width, height));
  std::vector<std::uint8_t> rgba(std::size_t{width} * height * 4);
  const std::uint32_t blocks_x = (width + 3) / 4;
  std::uint8_t texels[64];
  for (std::uint32_t by = 0; by < (height + 3) / 4; ++by)
    for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
      decode_bc1_block(&blocks[(std::size_t{by} * blocks_x + bx) * kBc1BlockBytes], texels);
      for (std::uint32_t y = 0; y < 4 && 4 * by + y < height; ++y)
        for (std::uint32_t x = 0; x < 4 && 4 * bx + x < width; ++x)
          std::copy_n(&texels[4 * (4 * y + x)], 4, &rgba[4 * ((std::size_t{4} * by + y) * width + 4 * bx + x)]);
    }
  return rgba;
}

}  // namespace fvss::formats
