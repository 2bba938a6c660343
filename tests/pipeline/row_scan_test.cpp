// The vector row scans give bit for bit what the scalar definition gives (row_scan.h): every
// row length around the vector widths, strides, and floors below, inside and above the data.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "pipeline/mesh/plane.h"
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

// An edge's bound on u, row after row, is floor (going north) or ceil (going south) of the
// edge's exact crossing u = s.u + dx (v - s.v) / dy, for coordinates up to a level-0 tile of the
// deepest plan (2^26): integer arithmetic here, the definition.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - (a % b != 0 && a < 0 ? 1 : 0); }  // b > 0

TEST(EdgeBound, IsTheExactFloorOrCeilingOnEveryRowUpToTheLargestTiles) {
  std::mt19937_64 rng(11);
  for (std::int32_t span : {300, 1 << 16, 1 << 26}) {
    std::uniform_int_distribution<std::int32_t> coord(0, span);
    for (int trial = 0; trial < 400; ++trial) {
      const TinPoint s{coord(rng), coord(rng), 0}, e{coord(rng), coord(rng), 0};
      if (s.v == e.v) continue;
      const std::int64_t step = std::int64_t{1} << (trial % 4);
      const std::int64_t v0 = std::min(s.v, e.v);
      EdgeBound edge(s, e, v0, step);
      const std::int64_t dx = e.u - s.u, dy = e.v - s.v, d = dy > 0 ? dy : -dy;
      for (std::int64_t v = v0, rows = 0; v <= std::max(s.v, e.v) && rows < 50; v += step, ++rows) {
        const std::int64_t n = std::int64_t{s.u} * dy + dx * (v - s.v);  // u = n / dy
        const std::int64_t expected = dy > 0 ? floor_div(n, d) : -floor_div(n, d);  // ceil(-n / d) for dy < 0
        ASSERT_EQ(edge.upper(), dy > 0);
        ASSERT_EQ(edge.bound(), expected) << "span " << span << " trial " << trial << " row " << v;
        edge.step();
      }
    }
  }
}
