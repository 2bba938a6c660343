#include "tests/pipeline/analytic_surface.h"

#include <algorithm>
#include <cmath>

namespace fvss::test {
namespace {

double hash01(std::int64_t i, std::int64_t j, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^ seed;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) / static_cast<double>(1ull << 53);
}

double value_noise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const std::int64_t i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = hash01(i, j, seed), b = hash01(i + 1, j, seed), c = hash01(i, j + 1, seed), d = hash01(i + 1, j + 1, seed);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

}  // namespace

AnalyticSurface::AnalyticSurface(double width_m, double height_m, double spacing_m, HeightFn height)
    : height_(std::move(height)) {
  info_.frame = {0, 0, "+proj=tmerc +lat_0=0 +lon_0=0 +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m"};
  info_.data_max_x_m = width_m;
  info_.data_max_y_m = height_m;
  info_.native_spacing_m = spacing_m;
  // The exact range over the native grid (what a real source's statistics scan gives).
  info_.min_height_m = info_.max_height_m = height_(0, 0);
  for (double y = 0; y <= height_m; y += spacing_m)
    for (double x = 0; x <= width_m; x += spacing_m) {
      info_.min_height_m = std::min(info_.min_height_m, height_(x, y));
      info_.max_height_m = std::max(info_.max_height_m, height_(x, y));
    }
  // No file backs a formula: the checksum field (64 hex digits, as the manifest requires) is
  // all zeros, which no real file has.
  info_.sources.push_back({"analytic", std::string(64, '0'), "formula"});
}

Result<pipeline::HeightGrid> AnalyticSurface::sample(const pipeline::GridWindow& w) const {
  pipeline::HeightGrid grid{w, {}};
  grid.heights_m.resize(static_cast<std::size_t>(w.columns) * static_cast<std::size_t>(w.rows));
  for (int j = 0; j < w.rows; ++j)
    for (int i = 0; i < w.columns; ++i) {
      const double x = std::clamp(w.min_x_m + i * w.spacing_m, info_.data_min_x_m, info_.data_max_x_m);
      const double y = std::clamp(w.min_y_m + j * w.spacing_m, info_.data_min_y_m, info_.data_max_y_m);
      grid.heights_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(w.columns) + static_cast<std::size_t>(i)] =
          static_cast<float>(height_(x, y));
    }
  return grid;
}

AnalyticSurface::HeightFn rugged_terrain(double relief_m, double roughness_m, std::uint32_t seed) {
  return [=](double x, double y) {
    const double hills = relief_m * 0.5 * (1 + std::sin(x / 2300.0) * std::cos(y / 1700.0));
    const double ridge = relief_m * 0.3 * std::max(0.0, 1 - std::abs(x - 0.6 * y - 2000) / 1500.0);
    double noise = 0, amplitude = roughness_m, scale = 1.0 / 400.0;
    for (int octave = 0; octave < 5; ++octave, amplitude *= 0.5, scale *= 2)
      noise += amplitude * (value_noise(x * scale, y * scale, seed + static_cast<std::uint32_t>(octave)) - 0.5);
    return hills + ridge + noise;
  };
}

}  // namespace fvss::test
