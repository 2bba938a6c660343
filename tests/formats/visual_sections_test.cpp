// The texture and culture sections and the BC1 decoder: lossless, deterministic, frozen per
// version, and decoding never trusts its bytes.
#include <gtest/gtest.h>

#include <random>

#include "formats/bc1.h"
#include "formats/culture_section.h"
#include "formats/texture_section.h"
#include "tests/formats/golden_visual_v1.h"
#include "tests/formats/visual_fixtures.h"

using namespace fvss::formats;

namespace {

std::vector<std::uint8_t> golden(std::span<const std::uint8_t> bytes) { return {bytes.begin(), bytes.end()}; }

std::string hex_of(const std::vector<std::uint8_t>& bytes) {
  std::string text;
  char buffer[8];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "0x%02x,%s", bytes[i], (i + 1) % 12 == 0 ? "\n" : " ");
    text += buffer;
  }
  return text;
}

}  // namespace

TEST(Bc1, DecodesBothColourModesAsTheSpecificationSays) {
  // Four-colour mode (c0 > c1): pure red and pure blue, indices 0, 1, 2, 3 in the first row.
  const std::uint8_t four[8] = {0x00, 0xf8, 0x1f, 0x00, 0xe4, 0x00, 0x00, 0x00};
  std::uint8_t rgba[64];
  decode_bc1_block(four, rgba);
  EXPECT_EQ(rgba[0], 255);  // texel 0: colour 0, red
  EXPECT_EQ(rgba[2], 0);
  EXPECT_EQ(rgba[4 + 3], 255);
  EXPECT_EQ(rgba[4 + 2], 255);  // texel 1: index 1, blue
  EXPECT_EQ(rgba[8 + 0], 170);  // texel 2: 2/3 red + 1/3 blue
  EXPECT_EQ(rgba[8 + 2], 85);
  EXPECT_EQ(rgba[12 + 0], 85);  // texel 3: 1/3 red + 2/3 blue
  EXPECT_EQ(rgba[12 + 2], 170);
  EXPECT_EQ(rgba[16 + 0], 255);  // second row: index 0
  // Three-colour mode (c0 <= c1): index 2 is the midpoint, index 3 transparent black.
  const std::uint8_t three[8] = {0x1f, 0x00, 0x00, 0xf8, 0xe4, 0, 0, 0};
  decode_bc1_block(three, rgba);
  EXPECT_EQ(rgba[8 + 0], 127);
  EXPECT_EQ(rgba[8 + 2], 127);
  EXPECT_EQ(rgba[12 + 3], 0);
  EXPECT_EQ(rgba[12 + 0], 0);
}

TEST(Bc1, LevelSizesRoundUpToWholeBlocks) {
  EXPECT_EQ(bc1_level_bytes(256, 256), 64u * 64 * 8);
  EXPECT_EQ(bc1_level_bytes(2, 1), 8u);
  EXPECT_EQ(bc1_level_bytes(5, 4), 16u);
  EXPECT_EQ(mip_extent(256, 3), 32u);
  EXPECT_EQ(mip_extent(8, 5), 1u);
  const auto texels = decode_bc1_level(std::vector<std::uint8_t>(16, 0), 5, 4);
  EXPECT_EQ(texels.size(), 5u * 4 * 4);
}

TEST(TextureSection, GoldenTextureEncodesToTheFrozenBytes) {
  const TileSection section = encode_texture_section(fvss::test::golden_texture());
  EXPECT_EQ(section.type, fourcc("TEXR"));
  EXPECT_EQ(section.bytes, golden(fvss::test::kGoldenTextureV1)) << hex_of(section.bytes);
  const auto decoded = decode_texture_section(fvss::test::kGoldenTextureV1);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, fvss::test::golden_texture());
}

TEST(TextureSection, RandomTexturesRoundTripExactly) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const TileTexture texture = fvss::test::random_texture(rng);
    ASSERT_TRUE(check_tile_texture(texture).ok()) << check_tile_texture(texture).error();
    const auto decoded = decode_texture_section(encode_texture_section(texture).bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    ASSERT_EQ(*decoded, texture) << "texture " << i;
  }
}

TEST(TextureSection, UniformTexturesAreStoredCompressed) {
  TileTexture texture = fvss::test::golden_texture();
  texture.width = texture.height = 256;
  texture.levels.clear();
  for (int k = 0; k < 9; ++k)
    texture.levels.emplace_back(bc1_level_bytes(mip_extent(256, k), mip_extent(256, k)), std::uint8_t{0x42});
  const TileSection section = encode_texture_section(texture);
  EXPECT_LT(section.bytes.size(), 1000u) << "a uniform (sea) texture of 43,704 texel bytes compresses";
  const auto decoded = decode_texture_section(section.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, texture);
}

TEST(TextureSection, EveryTruncationIsAnError) {
  const auto bytes = encode_texture_section(fvss::test::golden_texture()).bytes;
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    const auto decoded = decode_texture_section(std::span(bytes).first(size));
    ASSERT_FALSE(decoded.ok()) << "a " << size << "-byte prefix decoded";
  }
}

TEST(TextureSection, HostileHeadersAreRejectedWithOneLine) {
  const auto good = encode_texture_section(fvss::test::golden_texture()).bytes;
  struct Edit {
    std::size_t offset;
    std::uint8_t value;
    const char* expect;
  };
  const Edit edits[] = {
      {0, 9, "unsupported texture section version 9"},
      {2, 7, "encoding 7 is unknown"},
      {3, 5, "origin 5 is unknown"},
      {4, 6, "not a complete chain"},    // width 6: not a power of two
      {5, 0x20, "not a complete chain"}, // width 8200: beyond 4096
      {8, 3, "not a complete chain"},    // 3 levels for an 8 x 8 texture
      {9, 4, "compression 4 is unknown"},
      {10, 1, "reserved bytes"},
      {12, 0xff, "claims"},
      {9, 1, "zstd frame"},  // says zstd, holds raw blocks
  };
  for (const Edit& edit : edits) {
    auto bytes = good;
    bytes[edit.offset] = edit.value;
    const auto decoded = decode_texture_section(bytes);
    ASSERT_FALSE(decoded.ok()) << "edit at " << edit.offset;
    EXPECT_NE(decoded.error().find(edit.expect), std::string::npos) << decoded.error();
    EXPECT_EQ(decoded.error().find('\n'), std::string::npos);
  }
  auto extra = good;
  extra.push_back(0);
  EXPECT_FALSE(decode_texture_section(extra).ok()) << "a byte after the texels";
  auto nan_size = good;
  for (int i = 32; i < 40; ++i) nan_size[i] = 0xff;
  EXPECT_FALSE(decode_texture_section(nan_size).ok()) << "a NaN texel size";
}

TEST(CultureSection, GoldenCultureEncodesToTheFrozenBytes) {
  const TileSection section = encode_culture_section(fvss::test::golden_culture());
  EXPECT_EQ(section.type, fourcc("CULT"));
  EXPECT_EQ(section.bytes, golden(fvss::test::kGoldenCultureV1)) << hex_of(section.bytes);
  const auto decoded = decode_culture_section(fvss::test::kGoldenCultureV1);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, fvss::test::golden_culture());
}

TEST(CultureSection, RandomCulturesRoundTripExactly) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const TileCulture culture = fvss::test::random_culture(rng);
    ASSERT_TRUE(check_tile_culture(culture).ok()) << check_tile_culture(culture).error();
    const auto decoded = decode_culture_section(encode_culture_section(culture).bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.error();
    ASSERT_EQ(*decoded, culture) << "culture " << i;
  }
}

TEST(CultureSection, EveryTruncationAndFlipFailsCleanly) {
  std::mt19937 rng(3);
  TileCulture culture = fvss::test::random_culture(rng);
  const auto bytes = encode_culture_section(culture).bytes;
  for (std::size_t size = 0; size < bytes.size(); ++size)
    ASSERT_FALSE(decode_culture_section(std::span(bytes).first(size)).ok()) << "a " << size << "-byte prefix decoded";
  // A flipped byte either still decodes to a valid culture (a changed coordinate) or is one error.
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto flipped = bytes;
    flipped[i] ^= 0x5a;
    const auto decoded = decode_culture_section(flipped);
    if (decoded.ok()) EXPECT_TRUE(check_tile_culture(*decoded).ok());
    else EXPECT_EQ(decoded.error().find('\n'), std::string::npos);
  }
}

TEST(CultureSection, UnsafeAndForeignModelPathsAreRejected) {
  for (const char* path : {"../models/x.fvm", "/etc/passwd", "tiles/0/0/0.fvt", "models/../../x", "models\\x.fvm"}) {
    TileCulture culture = fvss::test::golden_culture();
    culture.models[0].path = path;
    EXPECT_FALSE(check_tile_culture(culture).ok()) << path;
    // Written by hand past the encoder's assertion: the decoder must refuse it too.
    TileCulture good = fvss::test::golden_culture();
    auto bytes = encode_culture_section(good).bytes;
    const std::string original = good.models[0].path;
    std::string replaced(path);
    replaced.resize(original.size(), 'x');
    std::copy(replaced.begin(), replaced.end(), bytes.begin() + 14);
    const auto decoded = decode_culture_section(bytes);
    EXPECT_FALSE(decoded.ok()) << path;
  }
}

TEST(CultureSection, AbsurdCountsAreRejectedBeforeAllocating) {
  auto bytes = encode_culture_section(fvss::test::golden_culture()).bytes;
  bytes[4] = bytes[5] = bytes[6] = 0xff;  // 16 million instances in a 100-byte section
  const auto decoded = decode_culture_section(bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_NE(decoded.error().find("out of range"), std::string::npos) << decoded.error();
  auto instances = encode_culture_section(fvss::test::golden_culture()).bytes;
  instances[4] = 200;  // 200 instances claimed, 3 stored
  EXPECT_FALSE(decode_culture_section(instances).ok());
}

TEST(CultureSection, InstancesMustNameAModelAndScalePositively) {
  TileCulture culture = fvss::test::golden_culture();
  culture.instances[1].model = 2;
  EXPECT_FALSE(check_tile_culture(culture).ok());
  culture = fvss::test::golden_culture();
  culture.instances[0].scale[2] = 0;
  EXPECT_FALSE(check_tile_culture(culture).ok());
  culture = fvss::test::golden_culture();
  culture.models[1].visibility_range_m = 0;
  EXPECT_FALSE(check_tile_culture(culture).ok());
}
