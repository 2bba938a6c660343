// The .fvm model file: lossless and deterministic, frozen per version, and its decoder never
// trusts its bytes (every truncation and flip is one error line, hostile counts are refused
// before anything is allocated).
#include <gtest/gtest.h>

#include <zstd.h>

#include <random>

#include "formats/byte_io.h"
#include "formats/model_codec.h"
#include "formats/tile_directory.h"
#include "tests/formats/golden_visual_v1.h"
#include "tests/formats/visual_fixtures.h"

using namespace fvss::formats;

namespace {

std::string hex_of(const std::vector<std::uint8_t>& bytes) {
  std::string text;
  char buffer[8];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "0x%02x,%s", bytes[i], (i + 1) % 12 == 0 ? "\n" : " ");
    text += buffer;
  }
  return text;
}

// Rewrites the header's checksums after a hostile edit, as an attacker would, so the test
// reaches the checks behind them. Only for stored bodies (the edit is on the raw body).
std::vector<std::uint8_t> stored_model_file(const std::vector<std::uint8_t>& body) {
  ByteWriter out;
  const std::uint8_t magic[8] = {0x89, 'F', 'V', 'M', '\r', '\n', 0x1a, '\n'};
  out.bytes(magic);
  out.u16(1);
  out.u16(32);
  out.u32(static_cast<std::uint32_t>(32 + body.size()));
  out.u32(static_cast<std::uint32_t>(body.size()));
  out.u8(0);
  out.zeros(3);
  out.u32(crc32_of(body));
  out.u32(crc32_of(std::span<const std::uint8_t>(out.buffer())));
  out.bytes(body);
  return out.take();
}

}  // namespace

TEST(ModelCodec, GoldenModelEncodesToTheFrozenBytes) {
  const auto bytes = encode_model(fvss::test::golden_model());
  const std::vector<std::uint8_t> golden(std::begin(fvss::test::kGoldenModelV1), std::end(fvss::test::kGoldenModelV1));
  // A difference is a change of model format version 1: bump kModelFormatVersion instead.
  EXPECT_EQ(bytes, golden) << hex_of(bytes);
  const auto decoded = decode_model(fvss::test::kGoldenModelV1);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, fvss::test::golden_model());
}

TEST(ModelCodec, RandomModelsRoundTripExactly) {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Model model = fvss::test::random_model(rng);
    ASSERT_TRUE(check_model(model).ok()) << check_model(model).error();
    const auto decoded = decode_model(encode_model(model));
    ASSERT_TRUE(decoded.ok()) << "model " << i << ": " << decoded.error();
    ASSERT_EQ(*decoded, model) << "model " << i;
  }
}

TEST(ModelCodec, EveryTruncationAndEveryFlippedByteIsOneErrorLine) {
  const auto bytes = encode_model(fvss::test::golden_model());
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    const auto decoded = decode_model(std::span(bytes).first(size));
    ASSERT_FALSE(decoded.ok()) << "a " << size << "-byte prefix decoded";
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto flipped = bytes;
    flipped[i] ^= 0x01;
    const auto decoded = decode_model(flipped);
    ASSERT_FALSE(decoded.ok()) << "byte " << i << " flipped went unnoticed";
    EXPECT_EQ(decoded.error().find('\n'), std::string::npos);
  }
}

TEST(ModelCodec, ResealedHostileBodiesFailCleanly) {
  // With valid checksums (an attacker reseals them), every single-byte edit of the raw body is
  // either a valid model or one error line: the structural checks stand on their own.
  std::mt19937 rng(9);
  const auto file = encode_model(fvss::test::random_model(rng));
  ASSERT_EQ(file[20], 1) << "the fixture's body is zstd-compressed";
  std::vector<std::uint8_t> body(ZSTD_getFrameContentSize(file.data() + 32, file.size() - 32));
  ASSERT_EQ(ZSTD_decompress(body.data(), body.size(), file.data() + 32, file.size() - 32), body.size());
  ASSERT_TRUE(decode_model(stored_model_file(body)).ok()) << "the resealed body decodes unchanged";
  int refused = 0;
  for (std::size_t offset = 0; offset < body.size(); ++offset)
    for (std::uint8_t value : {std::uint8_t{0x00}, std::uint8_t{0xff}, static_cast<std::uint8_t>(body[offset] ^ 1)}) {
      auto edited = body;
      edited[offset] = value;
      const auto decoded = decode_model(stored_model_file(edited));
      if (decoded.ok()) {
        EXPECT_TRUE(check_model(*decoded).ok());
      } else {
        ++refused;
        EXPECT_EQ(decoded.error().find('\n'), std::string::npos);
      }
    }
  EXPECT_GT(refused, 0);
}

TEST(ModelCodec, StoredBodiesWithAbsurdCountsAreRefused) {
  // A hand-made stored body: name "", kind 0, 1 lod, 0 textures, 0 materials, then a mesh count
  // of 4 billion in a few bytes.
  ByteWriter body;
  body.u8(0);
  body.u8(0);
  body.u16(1);
  body.f32(100);
  body.f32(0);
  body.u16(0);
  body.u16(0);
  body.u32(0xffffffffu);
  const auto decoded = decode_model(stored_model_file(body.take()));
  ASSERT_FALSE(decoded.ok());
  EXPECT_NE(decoded.error().find("meshes"), std::string::npos) << decoded.error();

  ByteWriter textures;
  textures.u8(0);
  textures.u8(0);
  textures.u16(1);
  textures.f32(100);
  textures.f32(0);
  textures.u16(1);
  textures.u8(0);
  textures.u16(4096);
  textures.u16(4096);  // 64 MiB of texels claimed, none present
  textures.u8(1);
  const auto truncated = decode_model(stored_model_file(textures.take()));
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().find("truncated"), std::string::npos) << truncated.error();
}

TEST(ModelCodec, StructuralRulesHold) {
  Model model = fvss::test::golden_model();
  model.nodes[1].parent = 1;
  EXPECT_FALSE(check_model(model).ok()) << "a node is its own parent";
  model = fvss::test::golden_model();
  model.nodes[0].lod_meshes.pop_back();
  EXPECT_FALSE(check_model(model).ok()) << "a node without a mesh list for every level";
  model = fvss::test::golden_model();
  model.lods[1].switch_out_m = 100;
  EXPECT_FALSE(check_model(model).ok()) << "switch distances must increase";
  model = fvss::test::golden_model();
  model.meshes[0].indices[2] = 4;
  EXPECT_FALSE(check_model(model).ok()) << "an index beyond the vertices";
  model = fvss::test::golden_model();
  model.nodes[1].motion.axis = {1, 1, 0};
  EXPECT_FALSE(check_model(model).ok()) << "a motion axis that is not unit length";
  model = fvss::test::golden_model();
  model.materials[0].texture = 3;
  EXPECT_FALSE(check_model(model).ok()) << "a texture that does not exist";
  model = fvss::test::golden_model();
  model.kind = ModelKind::kBillboard;
  EXPECT_FALSE(check_model(model).ok()) << "a billboard has one node";
}

TEST(ModelCodec, QuantisedPositionsDequantise) {
  const Model model = fvss::test::golden_model();
  const auto p = vertex_position(model.meshes[0], model.meshes[0].vertices[2]);
  EXPECT_FLOAT_EQ(p[0], 1.f);
  EXPECT_FLOAT_EQ(p[1], 0.5f);
  EXPECT_FLOAT_EQ(p[2], 0.f);
  const auto uv = vertex_uv(model.meshes[0], model.meshes[0].vertices[2]);
  EXPECT_FLOAT_EQ(uv[0], 65535.f);
}
