// The terrain's field pattern: deterministic, seamless where it repeats, and a patchwork of
// several crops (not one colour, not noise): most neighbouring texels agree, field edges do not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "runtime/terrain/field_pattern.h"

namespace fvss::terrain {
namespace {

constexpr int kTexels = 512;

double channel_difference(const osg::Image& image, int i0, int j0, int i1, int j1) {
  const unsigned char* a = image.data(i0, j0);
  const unsigned char* b = image.data(i1, j1);
  return (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) / (3 * 255.0);
}

TEST(FieldPattern, SameSeedSameTexelsOtherSeedOtherFields) {
  const auto a = make_field_pattern(kTexels, 1), b = make_field_pattern(kTexels, 1), c = make_field_pattern(kTexels, 2);
  EXPECT_EQ(std::memcmp(a->data(), b->data(), a->getTotalSizeInBytes()), 0);
  EXPECT_NE(std::memcmp(a->data(), c->data(), a->getTotalSizeInBytes()), 0);
}

// Across the wrap (last column to first, last row to first) texels differ no more than between
// neighbours inside the pattern: the repetition has no seam.
TEST(FieldPattern, TilesWithoutASeam) {
  const auto image = make_field_pattern(kTexels, 1);
  double inside = 0, across_s = 0, across_t = 0;
  for (int k = 0; k < kTexels; ++k) {
    across_s += channel_difference(*image, kTexels - 1, k, 0, k);
    across_t += channel_difference(*image, k, kTexels - 1, k, 0);
    inside += channel_difference(*image, kTexels / 2, k, kTexels / 2 + 1, k);
  }
  EXPECT_LT(across_s, 2.0 * inside + 1.0);
  EXPECT_LT(across_t, 2.0 * inside + 1.0);
}

TEST(FieldPattern, IsAPatchworkOfSeveralCrops) {
  const auto image = make_field_pattern(kTexels, 1);
  // Colour classes at 1/16 of the range per channel: the per-texel grain (+-4 %) stays within
  // one or two classes of its crop.
  std::map<std::tuple<int, int, int>, int> classes;
  int alike_neighbours = 0;
  for (int j = 0; j < kTexels; ++j)
    for (int i = 0; i < kTexels; ++i) {
      const unsigned char* t = image->data(i, j);
      ++classes[{t[0] / 16, t[1] / 16, t[2] / 16}];
      if (i + 1 < kTexels && channel_difference(*image, i, j, i + 1, j) < 0.03) ++alike_neighbours;
    }
  int large = 0;
  for (const auto& [key, count] : classes) large += count > kTexels * kTexels / 50;  // over 2 % of the pattern
  EXPECT_GE(large, 5) << "fewer than five colours each cover 2 % of the pattern";
  // Fields, not noise: within a field strip neighbours are alike (strips are 9 or more texels).
  EXPECT_GT(alike_neighbours, 0.75 * kTexels * (kTexels - 1));
}

}  // namespace
}  // namespace fvss::terrain
