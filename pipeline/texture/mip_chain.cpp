#include <algorithm>
#include <array>
#include <cmath>

#include "pipeline/texture/rgba_image.h"

namespace fvss::pipeline {

namespace {

struct SrgbTables {
  std::array<float, 256> to_linear{};
  SrgbTables() {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      to_linear[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
  }
};

std::uint8_t to_srgb(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255));
}

RgbaImage half(const RgbaImage& above, const SrgbTables& tables) {
  RgbaImage level(std::max(1u, above.width / 2), std::max(1u, above.height / 2));
  for (std::uint32_t y = 0; y < level.height; ++y)
    for (std::uint32_t x = 0; x < level.width; ++x) {
      const std::uint32_t x0 = std::min(2 * x, above.width - 1), x1 = std::min(2 * x + 1, above.width - 1);
      const std::uint32_t y0 = std::min(2 * y, above.height - 1), y1 = std::min(2 * y + 1, above.height - 1);
      const std::uint8_t* q[4] = {above.at(x0, y0), above.at(x1, y0), above.at(x0, y1), above.at(x1, y1)};
      std::uint8_t* out = level.at(x, y);
      for (int ch = 0; ch < 3; ++ch)
        out[ch] = to_srgb((tables.to_linear[q[0][ch]] + tables.to_linear[q[1][ch]] + tables.to_linear[q[2][ch]] +
                           tables.to_linear[q[3][ch]]) / 4);
      out[3] = static_cast<std::uint8_t>((q[0][3] + q[1][3] + q[2][3] + q[3][3] + 2) / 4);
    }
  return level;
}

}  // namespace

std::vector<RgbaImage> mip_chain(RgbaImage base) {
  static const SrgbTables tables;
  std::vector<RgbaImage> chain;
  chain.push_back(std::move(base));
  while (chain.back().width > 1 || chain.back().height > 1) chain.push_back(half(chain.back(), tables));
  return chain;
}

}  // namespace fvss::pipeline
