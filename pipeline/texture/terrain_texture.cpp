#include "pipeline/texture/terrain_texture.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>

#include "pipeline/ingest/grid_height.h"
#include "pipeline/texture/bc1_encoder.h"

namespace fvss::pipeline {

namespace {

using Rgb = std::array<double, 3>;

struct TintStop {
  double height_m;
  Rgb colour;
};

// Hypsometric tint of the mid-latitude temperate ramp (plains green, hills tan, mountains brown,
// high rock grey, snow white); values chosen to read as ground under daylight.
constexpr TintStop kTint[] = {
    {0, {86, 128, 62}},     {150, {112, 150, 74}},   {400, {150, 160, 96}},  {800, {176, 160, 112}},
    {1400, {150, 124, 92}}, {2200, {130, 122, 112}}, {3000, {170, 168, 164}}, {3600, {240, 242, 245}},
};
constexpr Rgb kWater{52, 92, 140};
constexpr Rgb kRock{128, 118, 104};
constexpr double kRockSlopeStartDeg = 28;
constexpr double kRockSlopeFullDeg = 48;

Rgb tint(double height_m) {
  if (height_m <= kTint[0].height_m) return kTint[0].colour;
  for (std::size_t i = 1; i < std::size(kTint); ++i)
    if (height_m < kTint[i].height_m) {
      const double t = (height_m - kTint[i - 1].height_m) / (kTint[i].height_m - kTint[i - 1].height_m);
      Rgb c;
      for (int ch = 0; ch < 3; ++ch) c[ch] = kTint[i - 1].colour[ch] + t * (kTint[i].colour[ch] - kTint[i - 1].colour[ch]);
      return c;
    }
  return kTint[std::size(kTint) - 1].colour;
}

double hash01(std::int64_t x, std::int64_t y) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4full;
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

// Value noise in [0, 1] on a lattice of `cell_m` metres of the frame.
double value_noise(double x_m, double y_m, double cell_m) {
  const double u = x_m / cell_m, v = y_m / cell_m;
  const double fu = std::floor(u), fv = std::floor(v);
  const auto ix = static_cast<std::int64_t>(fu), iy = static_cast<std::int64_t>(fv);
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const double su = smooth(u - fu), sv = smooth(v - fv);
  const double a = hash01(ix, iy), b = hash01(ix + 1, iy), c = hash01(ix, iy + 1), d = hash01(ix + 1, iy + 1);
  return (a + (b - a) * su) + ((c + (d - c) * su) - (a + (b - a) * su)) * sv;
}

}  // namespace

Result<RgbaImage> bake_terrain_colours(const HeightGrid& heights, const TileFootprint& tile,
                                       const TextureOptions& options) {
  const GridWindow& w = heights.window;
  const std::uint32_t n = options.texels_per_side;
  if (n < 4 || n > formats::kMaxTextureExtent || !std::has_single_bit(n))
    return Error{"texture size " + std::to_string(n) + " is not a power of two in 4.." +
                 std::to_string(formats::kMaxTextureExtent)};
  const double slack = 1e-6 * tile.size_m;
  if (w.columns < 2 || w.rows < 2 || w.min_x_m > tile.origin_x_m + slack || w.min_y_m > tile.origin_y_m + slack ||
      w.min_x_m + (w.columns - 1) * w.spacing_m < tile.origin_x_m + tile.size_m - slack ||
      w.min_y_m + (w.rows - 1) * w.spacing_m < tile.origin_y_m + tile.size_m - slack)
    return Error{"the height grid does not cover the tile to texture"};
  const double spacing = texel_spacing_m(tile, n);
  const double h = w.spacing_m;  // normals at the grid's own resolution
  const double azimuth = options.sun_azimuth_deg * std::numbers::pi / 180;
  const double elevation = options.sun_elevation_deg * std::numbers::pi / 180;
  const std::array<double, 3> sun{std::sin(azimuth) * std::cos(elevation), std::cos(azimuth) * std::cos(elevation),
                                  std::sin(elevation)};
  const double flat_light = sun[2];
  RgbaImage image(n, n);
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const double x = tile.origin_x_m + i * spacing, y = tile.origin_y_m + j * spacing;
      const double z = grid_height(heights, x, y);
      const double dzdx = (grid_height(heights, x + h, y) - grid_height(heights, x - h, y)) / (2 * h);
      const double dzdy = (grid_height(heights, x, y + h) - grid_height(heights, x, y - h)) / (2 * h);
      const double norm = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1);
      const std::array<double, 3> normal{-dzdx / norm, -dzdy / norm, 1 / norm};
      const double slope_deg = std::acos(normal[2]) * 180 / std::numbers::pi;
      Rgb colour;
      if (z <= 0.5 && slope_deg < 0.5) {
        colour = kWater;
      } else {
        colour = tint(z);
        const double rock = std::clamp((slope_deg - kRockSlopeStartDeg) / (kRockSlopeFullDeg - kRockSlopeStartDeg), 0.0, 1.0);
        for (int ch = 0; ch < 3; ++ch) colour[ch] += rock * (kRock[ch] - colour[ch]);
        // Fields and woods at two scales: +-8% brightness, continuous in the frame.
        const double pattern = 0.92 + 0.10 * value_noise(x, y, 420) + 0.06 * value_noise(x, y, 90);
        for (double& c : colour) c *= pattern;
      }
      const double light = std::max(0.0, normal[0] * sun[0] + normal[1] * sun[1] + normal[2] * sun[2]);
      const double shade = std::clamp(0.40 + 0.60 * light / flat_light, 0.40, 1.25);
      std::uint8_t* out = image.at(i, j);
      for (int ch = 0; ch < 3; ++ch) out[ch] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[ch] * shade, 0.0, 255.0)));
      out[3] = 255;
    }
  return image;
}

formats::TileTexture compress_tile_texture(RgbaImage base, const TileFootprint& tile, formats::TextureOrigin origin) {
  formats::TileTexture texture;
  texture.origin = origin;
  texture.width = base.width;
  texture.height = base.height;
  texture.texel_origin_x_m = 0;
  texture.texel_origin_y_m = 0;
  texture.texel_size_m = tile.size_m / (base.width - 1);
  for (const RgbaImage& level : mip_chain(std::move(base)))
    texture.levels.push_back(encode_bc1(level.texels, level.width, level.height));
  return texture;
}

}  // namespace fvss::pipeline
