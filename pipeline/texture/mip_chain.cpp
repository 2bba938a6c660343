#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "pipeline/texture/rgba_image.h"

namespace fvss::pipeline {

namespace {

std::uint8_t srgb_byte(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255));
}

// sRGB decoding of every byte, and the encoding as the 255 linear values where the encoded
// byte steps up (found once by bisection over the floats): encoding a texel counts the steps
// at or below it, from the count at the start of its 1/4096 bucket (two steps at most lie in
// one), and gives the very byte srgb_byte gives, without a pow per texel.
struct SrgbTables {
  std::array<float, 256> to_linear{};
  std::array<float, 255> steps{};  // steps[k]: the smallest float that encodes to k + 1
  SrgbTables() {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      to_linear[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    // Non-negative floats order as their bit patterns.
    for (int k = 0; k < 255; ++k) {
      std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);
      while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (srgb_byte(std::bit_cast<float>(mid)) >= k + 1) hi = mid;
        else lo = mid + 1;
      }
      steps[k] = std::bit_cast<float>(lo);
    }
    for (int b = 0; b <= kBuckets; ++b)
      bucket_start[b] = static_cast<std::uint8_t>(
          std::upper_bound(steps.begin(), steps.end(), static_cast<float>(b) / kBuckets) - steps.begin());
  }
  std::uint8_t to_srgb(float linear) const {
    // c * 4096 is exact in float (a power of two), so its bucket's start is at or below c.
    const float c = std::clamp(linear, 0.f, 1.f);
    int k = bucket_start[static_cast<int>(c * kBuckets)];
    while (k < 255 && steps[k] <= linear) ++k;
    return static_cast<std::uint8_t>(k);
  }
  static constexpr int kBuckets = 4096;
  std::array<std::uint8_t, kBuckets + 1> bucket_start{};  // steps at or below bucket / 4096
};

RgbaImage half(const RgbaImage& above, const SrgbTables& tables) {
  RgbaImage level(std::max(1u, above.width / 2), std::max(1u, above.height / 2));
  for (std::uint32_t y = 0; y < level.height; ++y)
    for (std::uint32_t x = 0; x < level.width; ++x) {
      const std::uint32_t x0 = std::min(2 * x, above.width - 1), x1 = std::min(2 * x + 1, above.width - 1);
      const std::uint32_t y0 = std::min(2 * y, above.height - 1), y1 = std::min(2 * y + 1, above.height - 1);
      const std::uint8_t* q[4] = {above.at(x0, y0), above.at(x1, y0), above.at(x0, y1), above.at(x1, y1)};
      std::uint8_t* out = level.at(x, y);
      for (int ch = 0; ch < 3; ++ch)
        out[ch] = tables.to_srgb((tables.to_linear[q[0][ch]] + tables.to_linear[q[1][ch]] + tables.to_linear[q[2][ch]] +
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
