// The FDM's gear rests on TileHeightField: it must give the height of the drawn mesh itself
// (exact at vertices, linear inside triangles, continuous across shared edges) and say so
// when a point is not on the tile.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formats/height_query.h"
#include "formats/tile_check.h"
#include "formats/vertex_attributes.h"
#include "tests/formats/tile_fixtures.h"

using namespace fvss::formats;

namespace {

double vertex_height(const Tile& tile, std::uint32_t i) {
  return vertex_height_m(tile.mesh, tile.mesh.vertices[i]);
}

// The slow reference: every surface triangle, barycentric weights by Cramer's rule in long
// double, first one that contains the point.
std::optional<double> brute_force_height(const Tile& tile, double east_m, double north_m) {
  const long double pu = east_m / tile.sample_spacing_m, pv = north_m / tile.sample_spacing_m;
  for (std::size_t t = 0; t < tile.mesh.surface_index_count; t += 3) {
    const auto& vs = tile.mesh.vertices;
    const std::uint32_t i0 = tile.mesh.indices[t], i1 = tile.mesh.indices[t + 1], i2 = tile.mesh.indices[t + 2];
    const long double ax = vs[i0].u, ay = vs[i0].v, bx = vs[i1].u, by = vs[i1].v, cx = vs[i2].u, cy = vs[i2].v;
    const long double det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    if (det == 0) continue;
    const long double l1 = ((pu - ax) * (cy - ay) - (cx - ax) * (pv - ay)) / det;
    const long double l2 = ((bx - ax) * (pv - ay) - (pu - ax) * (by - ay)) / det;
    const long double l0 = 1 - l1 - l2;
    if (l0 < -1e-12L || l1 < -1e-12L || l2 < -1e-12L) continue;
    return static_cast<double>(l0 * vertex_height(tile, i0) + l1 * vertex_height(tile, i1) + l2 * vertex_height(tile, i2));
  }
  return std::nullopt;
}

}  // namespace

TEST(HeightQuery, KnownTrianglesOfTheGoldenTile) {
  // The golden tile: a square of 8 x 8 samples (30 m) fanned around the vertex (3, 5).
  const Tile tile = fvss::test::golden_tile();
  const TileHeightField field(tile);
  EXPECT_EQ(field.triangle_count(), 4u);
  const double s = tile.sample_spacing_m;
  auto h = [&](double u, double v) { return field.height_at(tile.origin_x_m + u * s, tile.origin_y_m + v * s); };
  // Vertices: 100 + q * 0.25 m with q = 0, 40, 240, 80, 160.
  EXPECT_EQ(h(0, 0), 100.0);
  EXPECT_EQ(h(8, 0), 110.0);
  EXPECT_EQ(h(8, 8), 160.0);
  EXPECT_EQ(h(0, 8), 120.0);
  EXPECT_EQ(h(3, 5), 140.0);
  // Midpoints of the outer edges and of the spokes shared by two triangles.
  EXPECT_NEAR(*h(4, 0), 105.0, 1e-12);
  EXPECT_NEAR(*h(1.5, 2.5), 120.0, 1e-12);  // spoke (0,0)-(3,5), between two triangles
  EXPECT_NEAR(*h(5.5, 2.5), 125.0, 1e-12);  // spoke (8,0)-(3,5)
  // Inside triangle (0,0),(8,0),(3,5): at (4, 1) the weights are 0.375, 0.425, 0.2 (solve
  // 8 l1 + 3 l2 = 4, 5 l2 = 1), so 0.375*100 + 0.425*110 + 0.2*140 = 112.25.
  EXPECT_NEAR(*h(4, 1), 112.25, 1e-12);
  // Outside the square: nothing, however close.
  EXPECT_FALSE(h(-1e-9, 4).has_value());
  EXPECT_FALSE(h(8.000001, 4).has_value());
  EXPECT_FALSE(h(4, 9).has_value());
  EXPECT_FALSE(field.height_at(std::nan(""), tile.origin_y_m).has_value());
}

TEST(HeightQuery, ExactAtEveryVertexOfATerrainTile) {
  const Tile tile = fvss::test::terrain_tile(129, 3000, 21);
  const TileHeightField field(tile);
  for (std::uint32_t i = 0; i < tile.mesh.surface_vertex_count; ++i) {
    const auto& v = tile.mesh.vertices[i];
    const auto height = field.height_at(tile.origin_x_m + v.u * tile.sample_spacing_m, tile.origin_y_m + v.v * tile.sample_spacing_m);
    ASSERT_TRUE(height.has_value()) << "vertex " << i;
    // 1e-9 m: the origin (~1e5 m) plus u * 30 m rounds the query point by ~1e-11 samples.
    ASSERT_NEAR(*height, vertex_height(tile, i), 1e-9) << "vertex " << i;
  }
}

TEST(HeightQuery, MatchesTheBruteForceMeshEverywhere) {
  const Tile tile = fvss::test::terrain_tile(129, 3000, 22);
  const TileHeightField field(tile);
  const double size_m = tile.size_m();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(0, size_m);
  for (int i = 0; i < 20000; ++i) {
    const double e = along(rng), n = along(rng);
    const auto fast = field.sample_local(e, n);
    const auto slow = brute_force_height(tile, e, n);
    ASSERT_TRUE(fast.has_value() && slow.has_value()) << e << ", " << n;
    ASSERT_NEAR(fast->height_m, *slow, 1e-9) << e << ", " << n;
  }
}

TEST(HeightQuery, ContinuousAcrossEveryInteriorEdge) {
  // On an edge two triangles meet; either one answers, and both must give the edge's own
  // linear height, so the gear never steps at a triangle boundary.
  const Tile tile = fvss::test::terrain_tile(65, 800, 23);
  const TileHeightField field(tile);
  const auto& m = tile.mesh;
  for (std::size_t t = 0; t < m.surface_index_count; t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = m.indices[t + e], b = m.indices[t + (e + 1) % 3];
      for (const double f : {0.25, 0.5, 0.8}) {
        const double u = m.vertices[a].u + f * (double(m.vertices[b].u) - m.vertices[a].u);
        const double v = m.vertices[a].v + f * (double(m.vertices[b].v) - m.vertices[a].v);
        const auto h = field.sample_local(u * tile.sample_spacing_m, v * tile.sample_spacing_m);
        ASSERT_TRUE(h.has_value());
        ASSERT_NEAR(h->height_m, (1 - f) * vertex_height(tile, a) + f * vertex_height(tile, b), 1e-9);
      }
    }
}

TEST(HeightQuery, TileEdgesAndCornersAreInside) {
  const Tile tile = fvss::test::terrain_tile(33, 200, 24);
  const TileHeightField field(tile);
  const double size = tile.size_m();
  for (const auto& [e, n] : {std::pair{0.0, 0.0}, {size, 0.0}, {0.0, size}, {size, size}, {size / 3, 0.0}, {size, size / 7}})
    EXPECT_TRUE(field.sample_local(e, n).has_value()) << e << ", " << n;
  EXPECT_TRUE(field.contains(tile.origin_x_m + size, tile.origin_y_m));
  EXPECT_FALSE(field.contains(tile.origin_x_m + size + 0.01, tile.origin_y_m));
}

TEST(HeightQuery, NormalIsThePlaneOfTheTriangle) {
  // A tile that is one tilted plane: height rises 0.5 m per metre east, so the normal is
  // (-0.5, 0, 1) normalised everywhere.
  Tile tile = fvss::test::golden_tile();
  tile.mesh.height_offset_m = 0;
  tile.mesh.height_step_m = 1;
  for (auto& vertex : tile.mesh.vertices)
    vertex.height_q = static_cast<std::uint16_t>(0.5 * vertex.u * tile.sample_spacing_m);
  const TileHeightField field(tile);
  for (const auto& [e, n] : {std::pair{10.0, 10.0}, {200.0, 30.0}, {120.0, 200.0}}) {
    const auto ground = field.sample_local(e, n);
    ASSERT_TRUE(ground.has_value());
    EXPECT_NEAR(ground->height_m, 0.5 * e, 1e-9);
    EXPECT_NEAR(ground->normal[0], -0.5 / std::sqrt(1.25), 1e-12);
    EXPECT_NEAR(ground->normal[1], 0, 1e-12);
    EXPECT_NEAR(ground->normal[2], 1 / std::sqrt(1.25), 1e-12);
  }
}

TEST(HeightQuery, AHoleInTheMeshIsNoGround) {
  Tile tile = fvss::test::golden_tile();
  tile.mesh.indices.erase(tile.mesh.indices.begin(), tile.mesh.indices.begin() + 3);  // drop the south triangle
  tile.mesh.surface_index_count -= 3;
  const TileHeightField field(tile);
  EXPECT_FALSE(field.sample_local(4 * 30.0, 1 * 30.0).has_value());
  EXPECT_TRUE(field.sample_local(1 * 30.0, 6 * 30.0).has_value());
}

TEST(SurfaceCoverage, HeightFieldMeshesPassAndFoldsOrHolesFail) {
  EXPECT_TRUE(check_surface_coverage(fvss::test::golden_tile()).ok()) << check_surface_coverage(fvss::test::golden_tile()).error();
  const Tile terrain = fvss::test::terrain_tile(129, 3000, 25);
  EXPECT_TRUE(check_surface_coverage(terrain).ok()) << check_surface_coverage(terrain).error();

  Tile hole = fvss::test::golden_tile();
  hole.mesh.indices.erase(hole.mesh.indices.begin(), hole.mesh.indices.begin() + 3);
  hole.mesh.surface_index_count -= 3;
  EXPECT_EQ(check_surface_coverage(hole).error(), "surface triangles cover 44 of the tile's 64 square samples: a hole or an overlap");

  Tile folded = fvss::test::golden_tile();
  std::swap(folded.mesh.indices[4], folded.mesh.indices[5]);
  EXPECT_EQ(check_surface_coverage(folded).error(), "surface triangle 1 is clockwise seen from above (folded)");
}
