// What --update decides to rebuild (pipeline/assembly/input_digests.h), on digests set by hand:
// a changed finest tile takes its eight neighbours and every ancestor whose margin reaches it,
// and nothing else; the digest of a strip does not depend on which rank adds it or when; a
// damaged digest file is refused.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "pipeline/assembly/input_digests.h"

namespace fvss::pipeline {
namespace {

// A plan of 8 x 8 finest tiles at level 3 (levels 0-3).
QuadtreePlan eight_by_eight() {
  QuadtreePlan plan;
  plan.finest_level = 3;
  plan.grid_columns = plan.grid_rows = 8 * kTileIntervals + 1;
  return plan;
}

std::vector<formats::TileKey> all_keys(int finest_level) {
  std::vector<formats::TileKey> keys;
  for (int level = 0; level <= finest_level; ++level)
    for (std::uint32_t y = 0; y < (1u << level); ++y)
      for (std::uint32_t x = 0; x < (1u << level); ++x) keys.push_back({level, x, y});
  return keys;
}

TEST(InputDigests, AChangedFinestTileRebuildsItsNeighboursAndTheAncestorsItsMarginReaches) {
  const QuadtreePlan plan = eight_by_eight();
  InputDigests before{8, 8, {}, std::vector<std::uint64_t>(64, 7)};
  InputDigests after = before;
  after.digests[3 * 8 + 5] = 8;  // finest tile (5, 3)
  const auto keys = all_keys(3);
  std::uint64_t changed = 0;
  const auto rebuild = tiles_to_rebuild(plan, before, after, keys, changed);
  EXPECT_EQ(changed, 1u);
  std::set<std::tuple<int, std::uint32_t, std::uint32_t>> got;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (rebuild[k]) got.insert({keys[k].level, keys[k].x, keys[k].y});
  std::set<std::tuple<int, std::uint32_t, std::uint32_t>> want;
  for (std::uint32_t y = 2; y <= 4; ++y)
    for (std::uint32_t x = 4; x <= 6; ++x) want.insert({3, x, y});
  // Level 2 tiles are 2 finest tiles wide and read one finest tile beyond: (2,1) holds it,
  // (1,1) and (3,1) and (2,0), (2,2) and the diagonal ones reach it through their margins
  // only where it lies within one finest tile of their squares.
  for (std::uint32_t y = 0; y < 4; ++y)
    for (std::uint32_t x = 0; x < 4; ++x) {
      const bool near_x = 5 >= 2 * static_cast<int>(x) - 1 && 5 <= 2 * static_cast<int>(x) + 2;
      const bool near_y = 3 >= 2 * static_cast<int>(y) - 1 && 3 <= 2 * static_cast<int>(y) + 2;
      if (near_x && near_y) want.insert({2, x, y});
    }
  for (std::uint32_t y = 0; y < 2; ++y)
    for (std::uint32_t x = 0; x < 2; ++x) {
      const bool near_x = 5 >= 4 * static_cast<int>(x) - 1 && 5 <= 4 * static_cast<int>(x) + 4;
      const bool near_y = 3 >= 4 * static_cast<int>(y) - 1 && 3 <= 4 * static_cast<int>(y) + 4;
      if (near_x && near_y) want.insert({1, x, y});
    }
  want.insert({0, 0, 0});
  EXPECT_EQ(got, want);
}

TEST(InputDigests, NothingChangedRebuildsNothing) {
  const QuadtreePlan plan = eight_by_eight();
  const InputDigests same{8, 8, {}, std::vector<std::uint64_t>(64, 42)};
  std::uint64_t changed = 1;
  const auto rebuild = tiles_to_rebuild(plan, same, same, all_keys(3), changed);
  EXPECT_EQ(changed, 0u);
  for (std::uint8_t r : rebuild) EXPECT_EQ(r, 0);
}

TEST(InputDigests, StripsSumToTheSameDigestInAnyOrderAndADifferentSampleChangesIt) {
  const std::int64_t columns = 2 * kTileIntervals + 1;
  const int rows = 64;
  std::vector<float> strip0(static_cast<std::size_t>(columns * rows)), strip1(strip0.size());
  for (std::size_t i = 0; i < strip0.size(); ++i) strip0[i] = static_cast<float>(i % 97), strip1[i] = static_cast<float>(i % 89);
  std::vector<std::uint64_t> a(4, 0), b(4, 0);
  add_strip_digests(strip0, 0, rows, columns, 0, 2, 2, a);
  add_strip_digests(strip1, 64, rows, columns, 1, 2, 2, a);
  add_strip_digests(strip1, 64, rows, columns, 1, 2, 2, b);  // the other way round
  add_strip_digests(strip0, 0, rows, columns, 0, 2, 2, b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[2], 0u);  // the strips lie in the first row of tiles
  std::vector<float> moved = strip1;
  moved[static_cast<std::size_t>(10 * columns + kTileIntervals + 3)] += 0.5f;  // in tile (1, 0)
  std::vector<std::uint64_t> c(4, 0);
  add_strip_digests(strip0, 0, rows, columns, 0, 2, 2, c);
  add_strip_digests(moved, 64, rows, columns, 1, 2, 2, c);
  EXPECT_EQ(c[0], a[0]);
  EXPECT_NE(c[1], a[1]);
}

TEST(InputDigests, RoundTripAndDamageRefused) {
  InputDigests d{3, 2, {{0.25, 4.0}, {0.125, 2.5}}, {1, 2, 3, 4, 5, 6}};
  const auto bytes = encode_input_digests(d);
  auto back = decode_input_digests(bytes);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->columns, 3u);
  EXPECT_EQ(back->levels, d.levels);
  EXPECT_EQ(back->digests, d.digests);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() - 1}) {
    auto truncated = decode_input_digests(std::span<const std::uint8_t>(bytes.data(), cut));
    EXPECT_FALSE(truncated) << "a file cut at " << cut << " bytes was read";
  }
  auto wrong = bytes;
  wrong[0] = 'X';
  EXPECT_FALSE(decode_input_digests(wrong));
}

}  // namespace
}  // namespace fvss::pipeline
