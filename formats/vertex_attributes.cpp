#include "formats/vertex_attributes.h"

#include <algorithm>
#include <cmath>

namespace fvss::formats {

namespace {

std::int8_t snorm8(double value) { return static_cast<std::int8_t>(std::lround(std::clamp(value, -1.0, 1.0) * 127)); }

}  // namespace

std::optional<std::uint16_t> quantise_vertex_height(const TileMesh& mesh, double height_m) {
  const double q = std::nearbyint((height_m - mesh.height_offset_m) / mesh.height_step_m);
  if (!(q >= 0 && q <= 65535)) return std::nullopt;
  return static_cast<std::uint16_t>(q);
}

std::array<std::int8_t, 2> encode_oct_normal(double x, double y, double z) {
  const double l1 = std::abs(x) + std::abs(y) + std::abs(z);
  double ox = x / l1, oy = y / l1;
  if (z < 0) {  // fold the lower hemisphere over the diagonals
    const double fx = (1 - std::abs(oy)) * (ox >= 0 ? 1 : -1), fy = (1 - std::abs(ox)) * (oy >= 0 ? 1 : -1);
    ox = fx;
    oy = fy;
  }
  return {snorm8(ox), snorm8(oy)};
}

std::array<float, 3> decode_oct_normal(const std::array<std::int8_t, 2>& encoded) {
  // snorm8: -128 and -127 both mean -1.
  float x = std::max(encoded[0] / 127.f, -1.f), y = std::max(encoded[1] / 127.f, -1.f);
  const float z = 1.f - std::abs(x) - std::abs(y);
  if (z < 0) {
    const float ox = x;
    x = (1.f - std::abs(y)) * (ox >= 0 ? 1.f : -1.f);
    y = (1.f - std::abs(ox)) * (y >= 0 ? 1.f : -1.f);
  }
  const float length = std::sqrt(x * x + y * y + z * z);
  return {x / length, y / length, z / length};
}

}  // namespace fvss::formats
