#include "runtime/terrain/field_pattern.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fvss::terrain {
namespace {

using Rgb = std::array<float, 3>;

// Crop albedos as the pattern stores them (display 0..1, before the sun's light): young and
// mature crops, maize, ripening wheat, ploughed soil, harvested stalks, fresh rice; with their shares.
struct Crop {
  Rgb colour;
  float share;
};
constexpr Crop kCrops[] = {
    {{0.28f, 0.38f, 0.19f}, 0.26f}, {{0.20f, 0.30f, 0.15f}, 0.18f}, {{0.47f, 0.44f, 0.24f}, 0.14f},
    {{0.41f, 0.34f, 0.26f}, 0.16f}, {{0.51f, 0.48f, 0.34f}, 0.10f}, {{0.31f, 0.44f, 0.20f}, 0.16f},
};
constexpr Rgb kTreeRow{0.15f, 0.24f, 0.13f};
constexpr Rgb kRoad{0.53f, 0.51f, 0.47f};
constexpr float kFurrow = 0.88f;  // the line between two strips, darker
constexpr int kBands = 6;
constexpr double kBorderM = 7, kFurrowM = 2.5;
constexpr double kStripMinM = 35, kStripMaxM = 130;

// Deterministic stream of uniform numbers in [0, 1) (splitmix64).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  }
  double between(double a, double b) { return a + (b - a) * next(); }

 private:
  std::uint64_t state_;
};

int pick_crop(Random& random) {
  double r = random.next();
  for (int i = 0; i < static_cast<int>(std::size(kCrops)); ++i) {
    if (r < kCrops[i].share) return i;
    r -= kCrops[i].share;
  }
  return 0;
}

struct Block {
  double x0, x1;             // along the band, after the band's shift
  bool strips_along_x;       // strip edges cut the x extent
  std::vector<double> cuts;  // strip edges, ascending, first = start, last = end
  std::vector<int> crops;    // one per strip
  bool road_west;            // the block's western border is a road (else a tree row)
};

struct Band {
  double y0, y1;
  double shift_m;
  std::vector<Block> blocks;
};

std::vector<Band> lay_out_fields(Random& random) {
  const double period = kFieldPatternPeriodM;
  std::vector<double> edges{0};
  for (int j = 1; j < kBands; ++j) edges.push_back((j + random.between(-0.25, 0.25)) * period / kBands);
  edges.push_back(period);
  std::vector<Band> bands;
  for (int j = 0; j < kBands; ++j) {
    Band band{edges[j], edges[j + 1], random.between(0, period), {}};
    const int columns = 5 + static_cast<int>(random.next() * 3);
    std::vector<double> xs{0};
    for (int k = 1; k < columns; ++k) xs.push_back((k + random.between(-0.3, 0.3)) * period / columns);
    xs.push_back(period);
    for (int k = 0; k < columns; ++k) {
      Block b{xs[k], xs[k + 1], random.next() < 0.5, {}, {}, random.next() < 0.4};
      const double start = b.strips_along_x ? b.x0 : band.y0, end = b.strips_along_x ? b.x1 : band.y1;
      const bool one_crop = random.next() < 0.25;
      const int crop = pick_crop(random);
      b.cuts.push_back(start);
      while (b.cuts.back() < end) {
        b.cuts.push_back(std::min(end, b.cuts.back() + random.between(kStripMinM, kStripMaxM)));
        b.crops.push_back(one_crop ? crop : pick_crop(random));
      }
      band.blocks.push_back(std::move(b));
    }
    bands.push_back(std::move(band));
  }
  return bands;
}

Rgb field_colour(const std::vector<Band>& bands, double x, double y) {
  const double period = kFieldPatternPeriodM;
  const Band* band = &bands.back();
  for (const Band& b : bands)
    if (y < b.y1) {
      band = &b;
      break;
    }
  const double xs = std::fmod(x - band->shift_m + period, period);
  const Block* block = &band->blocks.back();
  for (const Block& b : band->blocks)
    if (xs < b.x1) {
      block = &b;
      break;
    }
  const double to_band_edge = std::min(y - band->y0, band->y1 - y);
  const double to_block_edge = std::min(xs - block->x0, block->x1 - xs);
  if (to_band_edge < kBorderM) return kRoad;
  if (to_block_edge < kBorderM) return block->road_west ? kRoad : kTreeRow;
  const double c = block->strips_along_x ? xs : y;
  std::size_t s = 1;
  while (s + 1 < block->cuts.size() && c >= block->cuts[s]) ++s;
  const Rgb& crop = kCrops[block->crops[s - 1]].colour;
  const double to_cut = std::min(c - block->cuts[s - 1], block->cuts[s] - c);
  if (to_cut < kFurrowM) return {crop[0] * kFurrow, crop[1] * kFurrow, crop[2] * kFurrow};
  return crop;
}

}  // namespace

osg::ref_ptr<osg::Image> make_field_pattern(int texels_per_side, unsigned seed) {
  Random random(0x5eed0000ull + seed);
  const std::vector<Band> bands = lay_out_fields(random);
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(texels_per_side, texels_per_side, 1, GL_RGB, GL_UNSIGNED_BYTE);
  const double texel_m = kFieldPatternPeriodM / texels_per_side;
  Random grain(0x62a1000ull + seed);
  for (int j = 0; j < texels_per_side; ++j)
    for (int i = 0; i < texels_per_side; ++i) {
      const Rgb m = field_colour(bands, (i + 0.5) * texel_m, (j + 0.5) * texel_m);
      // Soil and crop grain: +-4 % per texel.
      const float g = static_cast<float>(0.96 + 0.08 * grain.next());
      unsigned char* texel = image->data(i, j);
      for (int ch = 0; ch < 3; ++ch)
        texel[ch] = static_cast<unsigned char>(std::lround(std::clamp(m[ch] * g, 0.0f, 1.0f) * 255));
    }
  return image;
}

}  // namespace fvss::terrain
