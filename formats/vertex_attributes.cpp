#include "formats/vertex_attributes.h"

#include <algorithm>
#include <cmath>

namespace fvss::formats {

namespace {

double sign_not_zero(double value) { return value >= 0 ? 1.0 : -1.0; }

std::int8_t snorm8(double value) { return static_cast<std::int8_t>(std::lround(std::clamp(value, -1.0, 1.0) * 127)); }

}  // namespace

std::array<std::int8_t, 2> encode_oct_normal(double x, double y, double z) {
  const double l1 = std::abs(x) + std::abs(y) + std::abs(z);
  double ox = x / l1, oy = y / l1;
  if (z < 0) {  // fold the lower hemisphere over the diagonals
    const double fx = (1 - std::abs(oy)) * sign_not_zero(ox), fy = (1 - std::abs(ox)) * sign_not_zero(oy);
    ox = fx;
    oy = fy;
  }
  return {snorm8(ox), snorm8(oy)};
}

std::array<float, 3> decode_oct_normal(std::int8_t x, std::int8_t y) {
  // snorm8: -128 and -127 both mean -1.
  double ox = std::max(x / 127.0, -1.0), oy = std::max(y / 127.0, -1.0);
  const double z = 1 - std::abs(ox) - std::abs(oy);
  if (z < 0) {
    const double fx = (1 - std::abs(oy)) * sign_not_zero(ox), fy = (1 - std::abs(ox)) * sign_not_zero(oy);
    ox = fx;
    oy = fy;
  }
  const double length = std::sqrt(ox * ox + oy * oy + z * z);
  return {static_cast<float>(ox / length), static_cast<float>(oy / length), static_cast<float>(z / length)};
}

}  // namespace fvss::formats
