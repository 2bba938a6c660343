// A corrupt, truncated or hostile tile file is one clear error, never a crash or a huge
// allocation: the runtime pages tiles from disks and networks it does not control. Run these
// under `make sanitize` too: ASan/UBSan turn any out-of-bounds read into a failure.
#include <gtest/gtest.h>
#include <zlib.h>

#include <random>

#include "formats/tile_codec.h"
#include "tests/formats/golden_tile_v1.h"
#include "tests/formats/tile_fixtures.h"

using namespace fvss::formats;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes golden_bytes() { return Bytes(std::begin(fvss::test::kGoldenTileV1), std::end(fvss::test::kGoldenTileV1)); }

std::uint32_t get_u32(const Bytes& bytes, std::size_t offset) {
  return bytes[offset] | bytes[offset + 1] << 8 | bytes[offset + 2] << 16 | std::uint32_t{bytes[offset + 3]} << 24;
}

void put_u32(Bytes& bytes, std::size_t offset, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::uint32_t crc(const std::uint8_t* data, std::size_t size) {
  return static_cast<std::uint32_t>(crc32(0L, data, static_cast<uInt>(size)));
}

// Recomputes every checksum after a test has edited the bytes, so the edit reaches the checks
// behind the checksums (what a hostile file, as opposed to a damaged one, would do).
void reseal(Bytes& bytes) {
  const std::size_t directory = get_u32(bytes, 12);
  const std::size_t sections = get_u32(bytes, 112);
  const bool table_fits = directory <= bytes.size() && 24 * sections + 4 <= directory;
  const std::size_t table = table_fits ? directory - 4 - 24 * sections : 0;
  for (std::size_t i = 0; table_fits && i < sections; ++i) {
    const std::size_t entry = table + 24 * i;
    const std::size_t offset = get_u32(bytes, entry + 8), size = get_u32(bytes, entry + 12);
    if (offset + size <= bytes.size()) put_u32(bytes, entry + 20, crc(&bytes[offset], size));
  }
  if (directory <= bytes.size()) put_u32(bytes, directory - 4, crc(bytes.data(), directory - 4));
}

std::size_t section_entry(const Bytes& bytes, std::size_t index) {
  return get_u32(bytes, 12) - 4 - 24 * get_u32(bytes, 112) + 24 * index;
}

std::string decode_error(const Bytes& bytes) {
  const auto tile = decode_tile(bytes);
  return tile.ok() ? std::string("(decoded)") : tile.error();
}

Bytes terrain_bytes() { return encode_tile(fvss::test::terrain_tile(33, 300, 1)); }

}  // namespace

TEST(TileMalformed, EveryTruncationIsAnError) {
  for (const Bytes& whole : {golden_bytes(), terrain_bytes()}) {
    for (std::size_t length = 0; length < whole.size(); ++length) {
      const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(length));
      const auto tile = decode_tile(cut);
      ASSERT_FALSE(tile.ok()) << "decoded a tile cut at " << length << " of " << whole.size();
      if (length < kTileFixedHeaderBytes) {
        EXPECT_EQ(tile.error(), "truncated at byte " + std::to_string(length) + " (a tile header is 128 bytes)");
      }
    }
  }
}

TEST(TileMalformed, EveryFlippedByteIsAnError) {
  // The checksums cover every byte but the magic and the first header fields, which have
  // their own checks: no single damaged byte may decode.
  for (const Bytes& whole : {golden_bytes(), terrain_bytes()}) {
    for (std::size_t i = 0; i < whole.size(); ++i)
      for (const std::uint8_t mask : {0x01, 0x80, 0xff}) {
        Bytes damaged = whole;
        damaged[i] ^= mask;
        ASSERT_FALSE(decode_tile(damaged).ok()) << "byte " << i << " ^ " << int(mask);
      }
  }
}

TEST(TileMalformed, FlippedBytesBehindResealedChecksumsNeverCrash) {
  // A hostile file fixes its checksums: every header and directory byte changed, then resealed,
  // must decode to a valid tile or fail cleanly. Any decoded tile satisfies check_tile.
  const Bytes whole = golden_bytes();
  const std::size_t directory = get_u32(whole, 12);
  for (std::size_t i = 20; i < directory - 4; ++i)
    for (const std::uint8_t mask : {0x01, 0x10, 0x80, 0xff}) {
      Bytes damaged = whole;
      damaged[i] ^= mask;
      reseal(damaged);
      const auto tile = decode_tile(damaged);
      if (tile.ok()) {
        EXPECT_TRUE(check_tile(*tile).ok()) << "byte " << i;
      }
    }
}

TEST(TileMalformed, RandomSectionBytesNeverCrash) {
  // Garbage inside the meshopt and zstd streams, with checksums off so it reaches them.
  std::mt19937 rng(99);
  const Bytes whole = terrain_bytes();
  const std::size_t directory = get_u32(whole, 12);
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes damaged = whole;
    for (int n = 1 + trial % 8; n > 0; --n)
      damaged[std::uniform_int_distribution<std::size_t>(directory, whole.size() - 1)(rng)] =
          static_cast<std::uint8_t>(rng());
    const auto tile = decode_tile(damaged, DecodeOptions{.verify_checksums = false});
    if (tile.ok()) {
      EXPECT_TRUE(check_tile(*tile).ok());
    }
  }
}

TEST(TileMalformed, ErrorsNameWhatIsWrong) {
  Bytes bytes = golden_bytes();
  bytes[1] = 'X';
  EXPECT_EQ(decode_error(bytes), "bad magic: not an FVSS tile (.fvt) file");

  bytes = golden_bytes();
  bytes[8] = 7;
  EXPECT_EQ(decode_error(bytes), "unsupported tile format version 7 (this build reads version 1)");

  bytes = golden_bytes();
  bytes[get_u32(bytes, 12) - 1] ^= 0x40;
  EXPECT_EQ(decode_error(bytes), "tile directory checksum mismatch");

  bytes = golden_bytes();
  bytes[get_u32(bytes, 12) + 2] ^= 0x40;  // inside the VERT payload
  EXPECT_EQ(decode_error(bytes), "section VERT checksum mismatch");

  bytes = golden_bytes();
  bytes.push_back(0);
  EXPECT_EQ(decode_error(bytes), "tile file is " + std::to_string(bytes.size()) + " bytes but its header says " +
                                     std::to_string(bytes.size() - 1));
}

TEST(TileMalformed, AbsurdCountsAreRejectedBeforeAllocating) {
  struct Case {
    std::size_t offset;
    std::uint32_t value;
    const char* expected;
  };
  for (const Case& c : {Case{96, 0xffffffffu, "vertex count 4294967295 (5 surface) is impossible (at most 4194304)"},
                        Case{96, 1000, "vertex count 1000 is impossible"},
                        Case{104, 0xfffffff0u, "index counts"},
                        Case{108, 0xffffffffu, "index counts"},
                        Case{112, 0xffffffffu, "section count 4294967295 does not fit"},
                        Case{112, 2, "needs VERT, SURF and SKRT"},
                        Case{72, 3, "post step 3 is not a power of two"},
                        Case{20, 30, "tile key is outside the quadtree"}}) {
    Bytes bytes = golden_bytes();
    put_u32(bytes, c.offset, c.value);
    reseal(bytes);
    EXPECT_NE(decode_error(bytes).find(c.expected), std::string::npos)
        << "offset " << c.offset << ": " << decode_error(bytes);
  }
}

TEST(TileMalformed, HugeSizesAreRejected) {
  Bytes bytes = golden_bytes();
  put_u32(bytes, 12, 0xffffffffu);
  EXPECT_NE(decode_error(bytes).find("tile directory size 4294967295 is impossible"), std::string::npos);

  bytes = golden_bytes();
  put_u32(bytes, 16, 0xffffffffu);
  EXPECT_FALSE(decode_tile(bytes).ok());

  bytes = golden_bytes();
  put_u32(bytes, section_entry(bytes, 0) + 12, 0x7fffffffu);  // VERT stored size
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("section #1 (SURF) starts at byte"), std::string::npos) << decode_error(bytes);

  bytes = golden_bytes();
  bytes[section_entry(bytes, 3) + 4] = 0;  // the extra section, stored, claiming 2 GiB raw
  put_u32(bytes, section_entry(bytes, 3) + 16, 0x7fffffffu);
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section #3 (TEST) is stored but its sizes differ");

  bytes = golden_bytes();
  bytes[section_entry(bytes, 3) + 4] = 1;  // an extra section may not be compressed in version 1
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section #3 (TEST) is compressed (extra sections are stored as given)");

  // A zstd VERT within 64:1 but beyond what 7 vertices can ever encode to: refused before
  // decompressing (a 256 MiB file could otherwise claim 16 GiB).
  bytes = golden_bytes();
  put_u32(bytes, section_entry(bytes, 0) + 16, 64 * get_u32(bytes, section_entry(bytes, 0) + 12));
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("section #0 (VERT) claims 4672 raw bytes, more than its counts allow"),
            std::string::npos)
      << decode_error(bytes);

  bytes = golden_bytes();
  const std::size_t entry = section_entry(bytes, 0);
  bytes[entry + 4] = 1;  // claim zstd with a raw size far beyond 64:1
  put_u32(bytes, entry + 16, 0x7fffffffu);
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("more than 64 to 1"), std::string::npos) << decode_error(bytes);
}

TEST(TileMalformed, BadSectionTableIsRejected) {
  Bytes bytes = golden_bytes();
  bytes[section_entry(bytes, 1) + 4] = 7;
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section SURF uses unknown compression 7");

  bytes = golden_bytes();
  put_u32(bytes, section_entry(bytes, 3), fourcc("VERT"));  // the extra section posing as core
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section #3 (VERT) repeats a core section");

  bytes = golden_bytes();
  put_u32(bytes, section_entry(bytes, 0), fourcc("SURF"));
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section #0 (SURF) is not the expected VERT");

  bytes = golden_bytes();
  put_u32(bytes, section_entry(bytes, 2) + 8, get_u32(bytes, section_entry(bytes, 2) + 8) + 1);
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("section #2 (SKRT) starts at byte"), std::string::npos);

  bytes = golden_bytes();
  bytes[section_entry(bytes, 0) + 6] = 1;
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section VERT has non-zero reserved bytes");

  bytes = golden_bytes();
  bytes[120] = 1;
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "reserved tile header bytes are not zero");
}

TEST(TileMalformed, IndexOutOfRangeIsRejected) {
  // One surface vertex fewer: the triangles using the last one now point outside the surface.
  Bytes bytes = golden_bytes();
  put_u32(bytes, 100, get_u32(bytes, 100) - 1);
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("surface index 2 = 4 is out of range (4 surface vertices)"), std::string::npos)
      << decode_error(bytes);
}

TEST(TileMalformed, VertexOutsideTheTileIsRejected) {
  Bytes bytes = golden_bytes();
  bytes[72] = 2;  // post step 4 -> 2: u/v 8 is now beyond (3 - 1) * 2
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "vertex 1 u/v (8, 0) is outside the tile (0..4)");
}

TEST(TileMalformed, UnsafeChildPathsAreRejected) {
  fvss::formats::Tile tile = fvss::test::golden_tile();
  tile.child_paths = {"tiles/aa/0.fvt"};
  const Bytes clean = encode_tile(tile);
  for (const char* bad : {"..", "/t", "a\\", "c:", "./"}) {
    Bytes bytes = clean;
    const std::size_t at = kTileFixedHeaderBytes + 2 + 6;  // the "aa" after "tiles/"
    bytes[at] = static_cast<std::uint8_t>(bad[0]);
    bytes[at + 1] = static_cast<std::uint8_t>(bad[1]);
    reseal(bytes);
    EXPECT_NE(decode_error(bytes).find("child reference path"), std::string::npos) << bad << ": " << decode_error(bytes);
  }
  Bytes bytes = clean;
  bytes[kTileFixedHeaderBytes] = 0xff;  // a path length running past the directory
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("truncated at byte"), std::string::npos) << decode_error(bytes);
}

TEST(TileMalformed, CorruptCompressedSectionIsRejected) {
  Bytes bytes = terrain_bytes();
  const std::size_t entry = section_entry(bytes, 0);
  ASSERT_EQ(bytes[entry + 4], 1) << "the terrain fixture's VERT is zstd-compressed";
  bytes[get_u32(bytes, entry + 8) + 20] ^= 0x5a;
  reseal(bytes);
  EXPECT_NE(decode_error(bytes).find("section VERT"), std::string::npos) << decode_error(bytes);

  bytes = terrain_bytes();
  const std::uint32_t raw_size = get_u32(bytes, entry + 16);
  put_u32(bytes, entry + 16, raw_size - 1);
  reseal(bytes);
  EXPECT_EQ(decode_error(bytes), "section VERT does not decompress to its " + std::to_string(raw_size - 1) + " bytes");
}
