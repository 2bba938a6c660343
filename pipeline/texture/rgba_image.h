// An 8-bit RGBA image in memory, row 0 first (for tile textures: the southern row).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fvss::pipeline {

struct RgbaImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> texels;  // width * height * 4

  RgbaImage() = default;
  RgbaImage(std::uint32_t w, std::uint32_t h) : width(w), height(h), texels(std::size_t{w} * h * 4, 0) {}
  std::uint8_t* at(std::uint32_t x, std::uint32_t y) { return &texels[4 * (std::size_t{y} * width + x)]; }
  const std::uint8_t* at(std::uint32_t x, std::uint32_t y) const { return &texels[4 * (std::size_t{y} * width + x)]; }
};

// The complete mip chain of `base` (base first, down to 1 x 1): each level the 2x2 box average
// of the one above in linear light (sRGB decoded, averaged, encoded), so distant terrain keeps
// its brightness instead of darkening as a plain average of gamma-encoded values does.
std::vector<RgbaImage> mip_chain(RgbaImage base);

}  // namespace fvss::pipeline
