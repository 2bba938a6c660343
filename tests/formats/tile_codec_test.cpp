// The tile codec is lossless and deterministic, and its bytes are frozen per format version:
// the pipeline writes tiles the runtime of any later build must still read.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formats/tile_codec.h"
#include "tests/formats/golden_tile_v1.h"
#include "tests/formats/tile_fixtures.h"

using namespace fvss::formats;
using fvss::test::golden_tile;
using fvss::test::random_tile;
using fvss::test::terrain_tile;

namespace {

std::string hex_of(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    text += "0x";
    text += digits[bytes[i] >> 4];
    text += digits[bytes[i] & 15];
    text += (i + 1) % 12 == 0 ? ",\n" : ", ";
  }
  return text;
}

}  // namespace

TEST(TileCodec, GoldenTileEncodesToTheFrozenBytes) {
  const std::vector<std::uint8_t> bytes = encode_tile(golden_tile());
  const std::vector<std::uint8_t> golden(std::begin(fvss::test::kGoldenTileV1), std::end(fvss::test::kGoldenTileV1));
  // A difference here is a change of format version 1: bump kTileFormatVersion and keep the
  // old bytes decodable instead. The new bytes are printed to make that review possible.
  EXPECT_EQ(bytes, golden) << "encoded bytes of the golden tile:\n" << hex_of(bytes);
}

TEST(TileCodec, FrozenBytesDecodeToTheGoldenTile) {
  const auto tile = decode_tile(fvss::test::kGoldenTileV1);
  ASSERT_TRUE(tile.ok()) << tile.error();
  EXPECT_EQ(*tile, golden_tile());
}

TEST(TileCodec, GoldenTileHeaderPeeks) {
  const auto header = peek_tile_directory(fvss::test::kGoldenTileV1);
  ASSERT_TRUE(header.ok()) << header.error();
  EXPECT_EQ(header->format_version, 1);
  EXPECT_EQ(header->key, (TileKey{2, 1, 3}));
  EXPECT_EQ(header->error_budget_m, 2.0f);
  EXPECT_EQ(header->measured_error_m, 1.25f);
  EXPECT_EQ(header->surface_triangle_count(), 4u);
  EXPECT_EQ(header->child_paths, golden_tile().child_paths);
  ASSERT_EQ(header->sections.size(), 4u);
  EXPECT_EQ(header->sections[3].type, fourcc("TEST"));
  EXPECT_EQ(header->file_size, sizeof(fvss::test::kGoldenTileV1));
}

TEST(TileCodec, PeekNeedsOnlyTheDirectory) {
  const auto header = peek_tile_directory(fvss::test::kGoldenTileV1);
  ASSERT_TRUE(header.ok()) << header.error();
  const std::span<const std::uint8_t> all(fvss::test::kGoldenTileV1);
  EXPECT_TRUE(peek_tile_directory(all.first(header->directory_size)).ok());
  const auto short_prefix = peek_tile_directory(all.first(header->directory_size - 1));
  ASSERT_FALSE(short_prefix.ok());
  EXPECT_NE(short_prefix.error().find("truncated at byte"), std::string::npos) << short_prefix.error();
}

TEST(TileCodec, RandomTilesRoundTripExactly) {
  std::mt19937 rng(20240611);
  for (int i = 0; i < 500; ++i) {
    const Tile tile = random_tile(rng);
    ASSERT_TRUE(check_tile(tile).ok()) << check_tile(tile).error();
    const auto bytes = encode_tile(tile);
    const auto decoded = decode_tile(bytes);
    ASSERT_TRUE(decoded.ok()) << "tile " << i << ": " << decoded.error();
    ASSERT_EQ(fvss::test::tile_difference(*decoded, tile), "") << "tile " << i;
  }
}

TEST(TileCodec, TerrainTileRoundTripsExactly) {
  const Tile tile = terrain_tile(257, 16000, 7);
  ASSERT_TRUE(check_tile(tile).ok()) << check_tile(tile).error();
  EXPECT_GT(tile.mesh.indices.size(), tile.mesh.surface_index_count) << "the fixture has skirts";
  const auto decoded = decode_tile(encode_tile(tile));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(fvss::test::tile_difference(*decoded, tile), "");
}

TEST(TileCodec, SameTileGivesSameBytes) {
  const Tile tile = terrain_tile(65, 1000, 3);
  const auto first = encode_tile(tile);
  Tile copy = tile;  // a distinct object with equal contents
  EXPECT_EQ(encode_tile(copy), first);
  const auto decoded = decode_tile(first);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(encode_tile(*decoded), first) << "decode then encode reproduces the file";
}

TEST(TileCodec, UnknownExtraSectionsAreCarried) {
  Tile tile = golden_tile();
  tile.extra_sections.push_back({0xdeadbeef, std::vector<std::uint8_t>(1000, 7)});
  tile.extra_sections.push_back({fourcc("TEXR"), {}});
  const auto decoded = decode_tile(encode_tile(tile));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(decoded->extra_sections, tile.extra_sections);
}

TEST(TileCodec, TerrainMeshSectionsAreCompact) {
  // meshopt's codecs promise well under 2 bytes per triangle for indices and a fraction of the
  // raw 12 bytes per vertex for these smooth, fetch-ordered vertices; 8 bytes per surface
  // triangle for the whole file (skirts, directory included) is a generous ceiling that a
  // broken compression path (raw storage: about 18 bytes per triangle) would exceed.
  const Tile tile = terrain_tile(257, 16000, 11);
  const auto bytes = encode_tile(tile);
  const double per_triangle = static_cast<double>(bytes.size()) / (tile.mesh.surface_index_count / 3);
  EXPECT_LT(per_triangle, 8.0) << bytes.size() << " bytes";
}

TEST(TileCodec, CanonicalRotationDropsTheRotationStreamAndKeepsTheMesh) {
  Tile tile = terrain_tile(129, 4000, 5);
  const auto before = encode_tile(tile);
  Tile canonical = tile;
  canonicalise_triangle_rotation(canonical.mesh);
  const auto after = encode_tile(canonical);
  EXPECT_LT(after.size(), before.size());
  // Same triangles, same winding, same order: each canonical triangle is a rotation of the input.
  ASSERT_EQ(canonical.mesh.indices.size(), tile.mesh.indices.size());
  for (std::size_t t = 0; t < tile.mesh.indices.size(); t += 3) {
    const std::uint32_t* a = &tile.mesh.indices[t];
    const std::uint32_t* b = &canonical.mesh.indices[t];
    const bool rotation = (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) ||
                          (a[0] == b[1] && a[1] == b[2] && a[2] == b[0]) ||
                          (a[0] == b[2] && a[1] == b[0] && a[2] == b[1]);
    ASSERT_TRUE(rotation) << "triangle " << t / 3;
  }
  const auto decoded = decode_tile(after);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(decoded->mesh.indices, canonical.mesh.indices);
  Tile twice = canonical;
  canonicalise_triangle_rotation(twice.mesh);
  EXPECT_EQ(twice.mesh.indices, canonical.mesh.indices);
}

TEST(TileCheck, EachRuleHasItsOwnError) {
  struct Case {
    const char* expected;
    void (*edit)(Tile&);
  };
  const Case cases[] = {
      {"tile key 2/4/0 is outside the quadtree", [](Tile& t) { t.key = {2, 4, 0}; }},
      {"sample spacing is not a positive finite number", [](Tile& t) { t.sample_spacing_m = 0; }},
      {"post step 3 is not a power of two", [](Tile& t) { t.post_step = 3; }},
      {"posts per side 1 is below 2", [](Tile& t) { t.posts_per_side = 1; }},
      {"measured error is not a finite number >= 0", [](Tile& t) { t.measured_error_m = std::nanf(""); }},
      {"height range is not finite and ordered", [](Tile& t) { t.min_height_m = 200; }},
      {"height step is not a positive finite number", [](Tile& t) { t.mesh.height_step_m = 0; }},
      {"surface vertex count 8 exceeds vertex count 7", [](Tile& t) { t.mesh.surface_vertex_count = 8; }},
      {"index counts are not whole triangles", [](Tile& t) { t.mesh.indices.pop_back(); }},
      {"surface index 2 = 5 is out of range (5 surface vertices)", [](Tile& t) { t.mesh.indices[2] = 5; }},
      {"skirt index 17 = 7 is out of range (7 vertices)", [](Tile& t) { t.mesh.indices[17] = 7; }},
      {"vertex 2 u/v (9, 8) is outside the tile (0..8)", [](Tile& t) { t.mesh.vertices[2].u = 9; }},
      {"5 child paths (at most 4)", [](Tile& t) { t.child_paths.resize(5, "tiles/3/2/6.fvt"); }},
      {"child reference path \"../x\" leaves its directory (\".\" or \"..\")", [](Tile& t) { t.child_paths[0] = "../x"; }},
      {"extra section uses the core type SURF", [](Tile& t) { t.extra_sections[0].type = fourcc("SURF"); }},
      {"4097 extra sections (at most 4096)", [](Tile& t) { t.extra_sections.resize(4097, t.extra_sections[0]); }},
      {"extra sections hold 134217729 bytes (at most 128 MiB)",
       [](Tile& t) { t.extra_sections[0].bytes.resize((128u << 20) + 1); }},
  };
  EXPECT_TRUE(check_tile(golden_tile()).ok());
  for (const Case& c : cases) {
    Tile tile = golden_tile();
    c.edit(tile);
    const fvss::Status status = check_tile(tile);
    ASSERT_FALSE(status.ok()) << c.expected;
    EXPECT_EQ(status.error(), c.expected);
  }
}
