// Normals travel as two bytes per vertex; the runtime lights terrain with what comes back, so
// the round trip must stay within the quantisation of snorm8 octahedral encoding.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "formats/vertex_attributes.h"
#include "tests/formats/tile_fixtures.h"

using namespace fvss::formats;

TEST(VertexAttributes, OctahedralNormalsRoundTripWithinQuantisation) {
  // Cigolle et al. (JCGT 2014, table 1) give a worst case of about 0.94 deg for 16-bit "oct"
  // with rounding to nearest; 200k random directions reach 0.941 deg. 0.95 deg leaves no room
  // for a wrong fold or scale (either costs several degrees).
  std::mt19937 rng(17);
  std::normal_distribution<double> gauss;
  double worst_deg = 0;
  for (int i = 0; i < 200000; ++i) {
    double n[3] = {gauss(rng), gauss(rng), gauss(rng)};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c /= length;
    const auto oct = encode_oct_normal(n[0], n[1], n[2]);
    const auto back = decode_oct_normal(oct);
    const double dot = n[0] * back[0] + n[1] * back[1] + n[2] * back[2];
    worst_deg = std::max(worst_deg, std::acos(std::min(1.0, dot)) * 180 / std::numbers::pi);
  }
  EXPECT_LT(worst_deg, 0.95);
  EXPECT_GT(worst_deg, 0.1) << "a lossless result would mean the test measures nothing";
}

TEST(VertexAttributes, AxesAndEveryPairDecodeToUnitVectors) {
  const auto up = decode_oct_normal({0, 0});
  EXPECT_FLOAT_EQ(up[2], 1.0f);
  const auto east = encode_oct_normal(1, 0, 0);
  EXPECT_EQ(east[0], 127);
  EXPECT_EQ(east[1], 0);
  const auto down = decode_oct_normal({127, 0});  // lower hemisphere folds: (1, 0) on the rim is east
  EXPECT_NEAR(down[0], 1.0f, 1e-6f);
  for (int x = -128; x <= 127; ++x)
    for (int y = -128; y <= 127; ++y) {
      const auto n = decode_oct_normal({static_cast<std::int8_t>(x), static_cast<std::int8_t>(y)});
      ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-6f) << x << ", " << y;
    }
}

TEST(VertexAttributes, LocalPositionFollowsTheGridAndQuantisation) {
  const Tile tile = fvss::test::golden_tile();
  const auto p = vertex_local_position_m(tile, tile.mesh.vertices[4]);  // u 3, v 5, q 160
  EXPECT_EQ(p[0], 90.0);
  EXPECT_EQ(p[1], 150.0);
  EXPECT_EQ(p[2], 140.0);
}
