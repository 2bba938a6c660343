#include "pipeline/visual/feature_paint.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fvss::pipeline {
namespace {

// sRGB colours, chosen to read as their surfaces under the baked terrain's lighting.
std::array<double, 3> colour_of(FeatureClass c) {
  switch (c) {
    case FeatureClass::kRunway: return {58, 60, 63};
    case FeatureClass::kTaxiway: return {78, 80, 83};
    case FeatureClass::kApron: return {146, 146, 140};
    case FeatureClass::kWater:
    case FeatureClass::kRiver: return {40, 72, 104};
    case FeatureClass::kShore: return {0, 0, 0};
  }
  return {0, 0, 0};
}

constexpr int kSamples = 4;  // per texel side

}  // namespace

void paint_features(RgbaImage& image, const TileFootprint& tile, const FeatureField& features) {
  const double spacing = texel_spacing_m(tile, image.width);
  const FrameBox box{tile.origin_x_m - spacing, tile.origin_y_m - spacing, tile.origin_x_m + tile.size_m + spacing,
                     tile.origin_y_m + tile.size_m + spacing};
  std::vector<int> meeting = features.features_meeting(box);
  std::erase_if(meeting, [&](int k) { return features.surface(k).feature().polygon.empty(); });
  if (meeting.empty()) return;
  std::vector<int> row, here;
  for (std::uint32_t j = 0; j < image.height; ++j) {
    const double y = tile.origin_y_m + j * spacing;
    // The features this row of texels meets, then each texel's among them.
    row.clear();
    const FrameBox band{box.min_x_m, y - spacing / 2, box.max_x_m, y + spacing / 2};
    for (int k : meeting)
      if (features.reach(k).meets(band)) row.push_back(k);
    if (row.empty()) continue;
    for (std::uint32_t i = 0; i < image.width; ++i) {
      const double x = tile.origin_x_m + i * spacing;
      const FrameBox texel{x - spacing / 2, y - spacing / 2, x + spacing / 2, y + spacing / 2};
      here.clear();
      for (int k : row)
        if (features.reach(k).meets(texel)) here.push_back(k);
      if (here.empty()) continue;
      std::array<double, 3> sum{0, 0, 0};
      int covered = 0;
      for (int sy = 0; sy < kSamples; ++sy)
        for (int sx = 0; sx < kSamples; ++sx) {
          const formats::FramePoint p{x + spacing * ((sx + 0.5) / kSamples - 0.5), y + spacing * ((sy + 0.5) / kSamples - 0.5)};
          for (auto k = here.rbegin(); k != here.rend(); ++k)  // the highest precedence first
            if (features.surface(*k).inside(p)) {
              const auto c = colour_of(features.features()[static_cast<std::size_t>(*k)].kind);
              for (int ch = 0; ch < 3; ++ch) sum[ch] += c[ch];
              ++covered;
              break;
            }
        }
      if (covered == 0) continue;
      std::uint8_t* out = image.at(i, j);
      const double share = static_cast<double>(covered) / (kSamples * kSamples);
      for (int ch = 0; ch < 3; ++ch)
        out[ch] = static_cast<std::uint8_t>(std::lround(out[ch] * (1 - share) + sum[ch] / (kSamples * kSamples)));
    }
  }
}

}  // namespace fvss::pipeline
