// The vector row scans give bit for bit what the scalar definition gives (row_scan.h): every
// row length around the vector widths, strides, and floors below, inside and above the data.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "pipeline/mesh/row_scan.h"

using namespace fvss::pipeline::mesh;

TEST(RowScan, LargestErrorIsTheScalarDefinitionsBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> height(600, 2600);
  std::uniform_real_distribution<double> slope(-3, 3);
  // Lengths around the vector widths, and whole rows of a finest tile.
  std::vector<std::int64_t> counts;
  for (std::int64_t count = 0; count <= 41; ++count) counts.push_back(count);
  for (std::int64_t count : {47, 48, 49, 63, 64, 65, 100, 257}) counts.push_back(count);
  for (std::int64_t count : counts)
    for (std::int64_t stride : {1, 2, 8})
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<float> z(static_cast<std::size_t>(count) + 1);
        for (float& h : z) h = height(rng);
        const std::int64_t i0 = rng() % 300;
        const double base = height(rng), dz_du = slope(rng);
        double scalar = 0;
        for (std::int64_t k = 0; k < count; ++k)
          scalar = std::max(scalar, std::abs(static_cast<double>(z[k]) - (base + dz_du * static_cast<double>((i0 + k) * stride))));
        for (double floor : {0.0, scalar * 0.5, scalar, scalar * 2}) {
          const double expected = std::max(floor, scalar);
          ASSERT_EQ(row_max_error(z.data(), count, i0, stride, base, dz_du, floor), expected)
              << "count " << count << " stride " << stride;
          const RowFarthest f = farthest_in_row(z.data(), count, i0, stride, base, dz_du, floor);
          if (scalar > floor) {
            ASSERT_EQ(f.error, scalar);
            std::int64_t first = 0;
            while (std::abs(static_cast<double>(z[first]) - (base + dz_du * static_cast<double>((i0 + first) * stride))) != scalar) ++first;
            ASSERT_EQ(f.index, first);
          } else {
            ASSERT_EQ(f.index, -1);
          }
        }
      }
}

TEST(RowScan, ExtremesAboveAndBelowALineAreTheScalarDefinitionsBitForBit) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> height(600, 2600);
  for (std::int64_t count = 1; count <= 41; ++count)
    for (double inv_n : {1.0, 0.5, 1.0 / 32})
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<float> z(static_cast<std::size_t>(count));
        for (float& h : z) h = height(rng);
        const std::int64_t k0 = rng() % 4;
        const double z0 = height(rng), dz = height(rng) - 1600.0;
        auto d_at = [&](std::int64_t k) { return static_cast<double>(z[k]) - (z0 + dz * (static_cast<double>(k0 + k) * inv_n)); };
        double above = 0, below = 0;
        std::int64_t above_at = -1, below_at = -1;
        for (std::int64_t k = 0; k < count; ++k) {
          if (d_at(k) > above) above = d_at(k), above_at = k;
          if (-d_at(k) > below) below = -d_at(k), below_at = k;
        }
        const RowExtremes e = extremes_in_row(z.data(), count, k0, inv_n, z0, dz, 0, 0);
        ASSERT_EQ(e.above, above) << "count " << count;
        ASSERT_EQ(e.below, below) << "count " << count;
        ASSERT_EQ(e.above_at, above_at);
        ASSERT_EQ(e.below_at, below_at);
      }
}
