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

// One line of samples across a tile (y fixed, kSamples a texel), left to right.
struct SampleLine {
  double origin_x_m, spacing_m;
  int count;  // kSamples x the texels
  // The sample's x, computed as a texel's centre plus its offset so every sample lies where a
  // point-by-point painter would put it.
  double x(int m) const {
    const double centre = origin_x_m + (m / kSamples) * spacing_m;
    return centre + spacing_m * ((m % kSamples + 0.5) / kSamples - 0.5);
  }
  // The first sample at or beyond x (count: none).
  int first_at(double x_m) const {
    int lo = 0, hi = count;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (x(mid) < x_m) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
};

using Runs = std::vector<std::pair<int, int>>;  // [first, end) sample indices, sorted, disjoint

// The samples of a line (y fixed) inside one ring, by the even-odd rule FeatureSurface::inside
// applies point by point: inside when an odd number of the ring's crossings of the line lie
// beyond the sample (crossing_x, so the same verdict), found once a line.
void ring_runs(const Ring& r, double y, const SampleLine& line, std::vector<double>& crossings, Runs& out) {
  crossings.clear();
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const auto& a = r[i];
    const auto& b = r[j];
    if (crosses(a, b, y)) crossings.push_back(crossing_x(a, b, y));
  }
  std::sort(crossings.begin(), crossings.end());
  out.clear();
  // Past crossings c[0..k) a sample has n - k beyond it: inside over [c[2i], c[2i+1]).
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
    const int first = line.first_at(crossings[k]), end = line.first_at(crossings[k + 1]);
    if (first < end) out.push_back({first, end});
  }
}

// The samples inside a polygon: its outer ring's runs less its holes'.
void polygon_runs(const std::vector<Ring>& polygon, double y, const SampleLine& line, std::vector<double>& crossings,
                  Runs& hole, Runs& out) {
  ring_runs(polygon[0], y, line, crossings, out);
  for (std::size_t h = 1; h < polygon.size() && !out.empty(); ++h) {
    ring_runs(polygon[h], y, line, crossings, hole);
    Runs kept;
    for (auto [first, end] : out) {
      for (auto [hf, he] : hole) {
        if (he <= first || hf >= end) continue;
        if (hf > first) kept.push_back({first, hf});
        first = std::max(first, he);
      }
      if (first < end) kept.push_back({first, end});
    }
    out.swap(kept);
  }
}

}  // namespace

void paint_features(RgbaImage& image, const TileFootprint& tile, const FeatureField& features) {
  const double spacing = texel_spacing_m(tile, image.width);
  const FrameBox box{tile.origin_x_m - spacing, tile.origin_y_m - spacing, tile.origin_x_m + tile.size_m + spacing,
                     tile.origin_y_m + tile.size_m + spacing};
  std::vector<int> meeting = features.features_meeting(box);
  std::erase_if(meeting, [&](int k) { return features.surface(k).feature().polygon.empty(); });
  if (meeting.empty()) return;
  const SampleLine line{tile.origin_x_m, spacing, static_cast<int>(image.width) * kSamples};
  std::vector<int> row, owner(static_cast<std::size_t>(line.count));
  std::vector<double> crossings;
  Runs runs, hole;
  std::vector<std::array<double, 3>> sum(image.width);
  std::vector<int> covered(image.width);
  for (std::uint32_t j = 0; j < image.height; ++j) {
    const double y = tile.origin_y_m + j * spacing;
    // The features this row of texels meets, lowest precedence first.
    row.clear();
    const FrameBox band{box.min_x_m, y - spacing / 2, box.max_x_m, y + spacing / 2};
    for (int k : meeting)
      if (features.reach(k).meets(band)) row.push_back(k);
    if (row.empty()) continue;
    std::fill(sum.begin(), sum.end(), std::array<double, 3>{0, 0, 0});
    std::fill(covered.begin(), covered.end(), 0);
    for (int sy = 0; sy < kSamples; ++sy) {
      const double ys = y + spacing * ((sy + 0.5) / kSamples - 0.5);
      // Each sample to the feature of highest precedence over it: later features overwrite.
      std::fill(owner.begin(), owner.end(), -1);
      for (int k : row) {
        polygon_runs(features.surface(k).feature().polygon, ys, line, crossings, hole, runs);
        for (auto [first, end] : runs) std::fill(owner.begin() + first, owner.begin() + end, k);
      }
      for (int m = 0; m < line.count; ++m) {
        if (owner[static_cast<std::size_t>(m)] < 0) continue;
        const auto c = colour_of(features.features()[static_cast<std::size_t>(owner[static_cast<std::size_t>(m)])].kind);
        const std::size_t i = static_cast<std::size_t>(m / kSamples);
        for (int ch = 0; ch < 3; ++ch) sum[i][ch] += c[ch];
        ++covered[i];
      }
    }
    for (std::uint32_t i = 0; i < image.width; ++i) {
      if (covered[i] == 0) continue;
      std::uint8_t* out = image.at(i, j);
      const double share = static_cast<double>(covered[i]) / (kSamples * kSamples);
      for (int ch = 0; ch < 3; ++ch)
        out[ch] = static_cast<std::uint8_t>(std::lround(out[ch] * (1 - share) + sum[i][ch] / (kSamples * kSamples)));
    }
  }
}

}  // namespace fvss::pipeline
