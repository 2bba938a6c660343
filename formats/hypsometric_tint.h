// The colour of bare ground by height, one ramp for every room that draws a tile: the pipeline
// bakes it into textures (pipeline/texture/terrain_texture.h, under slope rock, forest and town)
// and the runtime gives it to the vertices of a tile without a texture, so a tile looks the same
// whether or not it carries its texture. Inline: the texture baker asks it for every texel.
#pragma once

#include <array>
#include <cstddef>
#include <iterator>

namespace fvss::formats {

namespace tint_detail {

struct TintStop {
  double height_m;
  std::array<double, 3> colour;
};

// The mid-latitude temperate ramp: plains green, hills tan, mountains brown, high rock grey,
// snow white; values chosen to read as ground under daylight.
inline constexpr TintStop kTint[] = {
    {0, {86, 128, 62}},     {150, {112, 150, 74}},   {400, {150, 160, 96}},  {800, {176, 160, 112}},
    {1400, {150, 124, 92}}, {2200, {130, 122, 112}}, {3000, {170, 168, 164}}, {3600, {240, 242, 245}},
};

}  // namespace tint_detail

// Red, green, blue in 0..255 (not rounded); linear between the stops, held beyond the ends.
inline std::array<double, 3> hypsometric_tint(double height_m) {
  using tint_detail::kTint;
  if (height_m <= kTint[0].height_m) return kTint[0].colour;
  for (std::size_t i = 1; i < std::size(kTint); ++i)
    if (height_m < kTint[i].height_m) {
      const double t = (height_m - kTint[i - 1].height_m) / (kTint[i].height_m - kTint[i - 1].height_m);
      std::array<double, 3> c;
      for (int ch = 0; ch < 3; ++ch) c[ch] = kTint[i - 1].colour[ch] + t * (kTint[i].colour[ch] - kTint[i - 1].colour[ch]);
      return c;
    }
  return kTint[std::size(kTint) - 1].colour;
}

}  // namespace fvss::formats
