#include "formats/texture_section.h"

#include <zstd.h>

#include <bit>
#include <cassert>
#include <cmath>

#include "formats/bc1.h"
#include "formats/byte_io.h"

namespace fvss::formats {

namespace {

constexpr std::size_t kHeaderBytes = 40;
constexpr std::uint8_t kStored = 0;
constexpr std::uint8_t kZstd = 1;
// Mostly-uniform textures (sea, plains) compress far beyond the mesh sections' ratio; the raw
// size is bounded by the extents anyway (at most 11 MiB for 4096 x 4096 with its mips).
constexpr int kZstdLevel = 9;

bool valid_extent(std::uint32_t extent) {
  return extent >= 4 && extent <= kMaxTextureExtent && std::has_single_bit(extent);
}

int full_chain_levels(std::uint32_t width, std::uint32_t height) {
  return std::bit_width(std::max(width, height));
}

std::size_t chain_bytes(std::uint32_t width, std::uint32_t height, int levels) {
  std::size_t total = 0;
  for (int k = 0; k < levels; ++k) total += bc1_level_bytes(mip_extent(width, k), mip_extent(height, k));
  return total;
}

}  // namespace

Status check_tile_texture(const TileTexture& texture) {
  if (texture.encoding != TextureEncoding::kBc1)
    return Error{"texture encoding " + std::to_string(static_cast<int>(texture.encoding)) + " is unknown"};
  if (texture.origin != TextureOrigin::kBakedFromElevation && texture.origin != TextureOrigin::kDrapedImagery)
    return Error{"texture origin " + std::to_string(static_cast<int>(texture.origin)) + " is unknown"};
  if (!valid_extent(texture.width) || !valid_extent(texture.height))
    return Error{"texture extent " + std::to_string(texture.width) + " x " + std::to_string(texture.height) +
                 " is not a power of two in 4.." + std::to_string(kMaxTextureExtent)};
  const int levels = full_chain_levels(texture.width, texture.height);
  if (static_cast<int>(texture.levels.size()) != levels)
    return Error{"texture has " + std::to_string(texture.levels.size()) + " mip levels, a " +
                 std::to_string(texture.width) + " x " + std::to_string(texture.height) + " chain has " +
                 std::to_string(levels)};
  for (int k = 0; k < levels; ++k) {
    const std::size_t expected = bc1_level_bytes(mip_extent(texture.width, k), mip_extent(texture.height, k));
    if (texture.levels[k].size() != expected)
      return Error{"texture mip level " + std::to_string(k) + " is " + std::to_string(texture.levels[k].size()) +
                   " bytes, expected " + std::to_string(expected)};
  }
  if (!std::isfinite(texture.texel_origin_x_m) || !std::isfinite(texture.texel_origin_y_m) ||
      !(std::isfinite(texture.texel_size_m) && texture.texel_size_m > 0))
    return Error{"texture placement is not finite with a positive texel size"};
  return Ok{};
}

TileSection encode_texture_section(const TileTexture& texture) {
  assert(check_tile_texture(texture).ok());
  std::vector<std::uint8_t> raw;
  for (const auto& level : texture.levels) raw.insert(raw.end(), level.begin(), level.end());
  std::vector<std::uint8_t> packed(ZSTD_compressBound(raw.size()));
  const std::size_t packed_size = ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), kZstdLevel);
  const bool use_zstd = !ZSTD_isError(packed_size) && packed_size < raw.size();

  ByteWriter out;
  out.u16(kTextureSectionVersion);
  out.u8(static_cast<std::uint8_t>(texture.encoding));
  out.u8(static_cast<std::uint8_t>(texture.origin));
  out.u16(static_cast<std::uint16_t>(texture.width));
  out.u16(static_cast<std::uint16_t>(texture.height));
  out.u8(static_cast<std::uint8_t>(texture.levels.size()));
  out.u8(use_zstd ? kZstd : kStored);
  out.u16(0);
  out.u32(static_cast<std::uint32_t>(raw.size()));
  out.f64(texture.texel_origin_x_m);
  out.f64(texture.texel_origin_y_m);
  out.f64(texture.texel_size_m);
  if (use_zstd)
    out.bytes(std::span<const std::uint8_t>(packed).first(packed_size));
  else
    out.bytes(raw);
  return {kSectionTexture, out.take()};
}

Result<TileTexture> decode_texture_section(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  const std::uint16_t version = in.u16();
  TileTexture texture;
  texture.encoding = static_cast<TextureEncoding>(in.u8());
  texture.origin = static_cast<TextureOrigin>(in.u8());
  texture.width = in.u16();
  texture.height = in.u16();
  const int level_count = in.u8();
  const std::uint8_t compression = in.u8();
  const std::uint16_t reserved = in.u16();
  const std::uint32_t raw_size = in.u32();
  texture.texel_origin_x_m = in.f64();
  texture.texel_origin_y_m = in.f64();
  texture.texel_size_m = in.f64();
  if (!in.ok()) return Error{"texture section: " + in.error()};
  if (version != kTextureSectionVersion)
    return Error{"unsupported texture section version " + std::to_string(version) + " (this build reads " +
                 std::to_string(kTextureSectionVersion) + ")"};
  if (reserved != 0) return Error{"texture section reserved bytes are not zero"};
  if (compression != kStored && compression != kZstd)
    return Error{"texture section compression " + std::to_string(compression) + " is unknown"};
  // Extents and level count first: they bound every size that follows.
  if (!valid_extent(texture.width) || !valid_extent(texture.height) ||
      level_count != full_chain_levels(texture.width, texture.height))
    return Error{"texture " + std::to_string(texture.width) + " x " + std::to_string(texture.height) + " with " +
                 std::to_string(level_count) + " mip levels is not a complete chain of power-of-two extents"};
  const std::size_t expected = chain_bytes(texture.width, texture.height, level_count);
  if (raw_size != expected)
    return Error{"texture section claims " + std::to_string(raw_size) + " texel bytes, its extents need " +
                 std::to_string(expected)};
  const auto payload = in.bytes(in.remaining());
  std::vector<std::uint8_t> raw;
  if (compression == kStored) {
    if (payload.size() != expected)
      return Error{"texture section holds " + std::to_string(payload.size()) + " texel bytes, expected " +
                   std::to_string(expected)};
    raw.assign(payload.begin(), payload.end());
  } else {
    // zstd states its content size: a frame that does not state exactly ours is rejected before
    // the claimed size is allocated.
    if (ZSTD_getFrameContentSize(payload.data(), payload.size()) != expected)
      return Error{"texture section's zstd frame does not hold its " + std::to_string(expected) + " texel bytes"};
    raw.resize(expected);
    const std::size_t size = ZSTD_decompress(raw.data(), raw.size(), payload.data(), payload.size());
    if (ZSTD_isError(size) || size != raw.size())
      return Error{"texture section does not decompress to its " + std::to_string(expected) + " bytes"};
  }
  std::size_t offset = 0;
  for (int k = 0; k < level_count; ++k) {
    const std::size_t size = bc1_level_bytes(mip_extent(texture.width, k), mip_extent(texture.height, k));
    texture.levels.emplace_back(raw.begin() + static_cast<std::ptrdiff_t>(offset),
                                raw.begin() + static_cast<std::ptrdiff_t>(offset + size));
    offset += size;
  }
  if (Status status = check_tile_texture(texture); !status) return status.take_error();
  return texture;
}

std::size_t texture_section_texel_bytes(std::span<const std::uint8_t> bytes) {
  ByteReader in(bytes);
  const std::uint16_t version = in.u16();
  in.u16();
  const std::uint32_t width = in.u16(), height = in.u16();
  if (!in.ok() || version != kTextureSectionVersion || !valid_extent(width) || !valid_extent(height)) return 0;
  return chain_bytes(width, height, full_chain_levels(width, height));
}

const TileSection* find_section(const Tile& tile, std::uint32_t type) {
  for (const TileSection& section : tile.extra_sections)
    if (section.type == type) return &section;
  return nullptr;
}

}  // namespace fvss::formats
