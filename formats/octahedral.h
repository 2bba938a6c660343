// Unit normals in two signed bytes (octahedral mapping, Cigolle et al. 2014, "A Survey of
// Efficient Representations for Independent Unit Vectors"): the encoding of MeshVertex and
// ModelVertex normals. Worst-case angular error of snorm8 is about 1.2 degrees.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace fvss::formats {

inline std::array<float, 3> decode_octahedral(const std::array<std::int8_t, 2>& e) {
  float x = std::max(e[0] / 127.f, -1.f), y = std::max(e[1] / 127.f, -1.f);
  const float z = 1.f - std::abs(x) - std::abs(y);
  if (z < 0) {
    const float ox = x;
    x = (1.f - std::abs(y)) * (ox >= 0 ? 1.f : -1.f);
    y = (1.f - std::abs(ox)) * (y >= 0 ? 1.f : -1.f);
  }
  const float length = std::sqrt(x * x + y * y + z * z);
  return {x / length, y / length, z / length};
}

// Precondition: n is a non-zero finite vector (normalised here).
inline std::array<std::int8_t, 2> encode_octahedral(std::array<float, 3> n) {
  const float sum = std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]);
  float x = n[0] / sum, y = n[1] / sum;
  if (n[2] < 0) {
    const float ox = x;
    x = (1.f - std::abs(y)) * (ox >= 0 ? 1.f : -1.f);
    y = (1.f - std::abs(ox)) * (y >= 0 ? 1.f : -1.f);
  }
  auto snorm8 = [](float v) { return static_cast<std::int8_t>(std::lround(std::clamp(v, -1.f, 1.f) * 127.f)); };
  return {snorm8(x), snorm8(y)};
}

}  // namespace fvss::formats
