#include "formats/tile_directory.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <string>

#include "formats/byte_io.h"
#include "formats/mesh_streams.h"
#include "formats/path_safety.h"

namespace fvss::formats {

namespace {

// PNG-style: a high byte catches 7-bit transfers, CR LF and LF catch newline conversion.
constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'F', 'V', 'T', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kReservedHeaderBytes = 12;

void write_fixed_header(ByteWriter& out, const Tile& tile, std::size_t section_count) {
  out.bytes(kMagic);
  out.u16(kTileFormatVersion);
  out.u16(static_cast<std::uint16_t>(kTileFixedHeaderBytes));
  out.u32(0);  // directory size, patched
  out.u32(0);  // file size, patched
  out.u32(static_cast<std::uint32_t>(tile.key.level));
  out.u32(tile.key.x);
  out.u32(tile.key.y);
  out.f64(tile.origin_x_m);
  out.f64(tile.origin_y_m);
  out.f64(tile.sample_spacing_m);
  out.f64(tile.mesh.height_offset_m);
  out.f64(tile.mesh.height_step_m);
  out.u32(tile.post_step);
  out.u16(tile.posts_per_side);
  out.u16(static_cast<std::uint16_t>(tile.child_paths.size()));
  out.f32(tile.error_budget_m);
  out.f32(tile.measured_error_m);
  out.f32(tile.min_height_m);
  out.f32(tile.max_height_m);
  out.u32(static_cast<std::uint32_t>(tile.mesh.vertices.size()));
  out.u32(tile.mesh.surface_vertex_count);
  out.u32(static_cast<std::uint32_t>(tile.mesh.indices.size()));
  out.u32(tile.mesh.surface_index_count);
  out.u32(static_cast<std::uint32_t>(section_count));
  out.zeros(kReservedHeaderBytes);
}

}  // namespace

std::uint32_t crc32_of(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint32_t>(::crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
}

std::vector<std::uint8_t> write_tile_file(const Tile& tile, const std::vector<SectionPayload>& sections) {
  ByteWriter out;
  write_fixed_header(out, tile, sections.size());
  for (const std::string& path : tile.child_paths) {
    out.u16(static_cast<std::uint16_t>(path.size()));
    out.bytes({reinterpret_cast<const std::uint8_t*>(path.data()), path.size()});
  }
  const std::size_t directory_size = out.size() + sections.size() * kSectionEntryBytes + 4;
  std::size_t offset = directory_size;
  for (const SectionPayload& section : sections) {
    out.u32(section.type);
    out.u8(static_cast<std::uint8_t>(section.compression));
    out.zeros(3);
    out.u32(static_cast<std::uint32_t>(offset));
    out.u32(static_cast<std::uint32_t>(section.stored.size()));
    out.u32(section.raw_size);
    out.u32(crc32_of(section.stored));
    offset += section.stored.size();
  }
  out.patch_u32(12, static_cast<std::uint32_t>(directory_size));
  out.patch_u32(16, static_cast<std::uint32_t>(offset));
  out.u32(crc32_of(out.buffer()));
  for (const SectionPayload& section : sections) out.bytes(section.stored);
  return out.take();
}

namespace {

Status read_fixed_fields(ByteReader& in, TileDirectory& header) {
  header.key.level = static_cast<int>(in.u32());
  header.key.x = in.u32();
  header.key.y = in.u32();
  header.origin_x_m = in.f64();
  header.origin_y_m = in.f64();
  header.sample_spacing_m = in.f64();
  header.height_offset_m = in.f64();
  header.height_step_m = in.f64();
  header.post_step = in.u32();
  header.posts_per_side = in.u16();
  const std::uint16_t child_count = in.u16();
  header.error_budget_m = in.f32();
  header.measured_error_m = in.f32();
  header.min_height_m = in.f32();
  header.max_height_m = in.f32();
  header.vertex_count = in.u32();
  header.surface_vertex_count = in.u32();
  header.index_count = in.u32();
  header.surface_index_count = in.u32();
  const std::uint32_t section_count = in.u32();
  for (const std::uint8_t byte : in.bytes(kReservedHeaderBytes))
    if (byte != 0) return Error{"reserved tile header bytes are not zero"};
  if (!header.key.is_valid())
    return Error{"tile key is outside the quadtree"};
  if (header.vertex_count > kMaxTileVertices || header.surface_vertex_count > header.vertex_count)
    return Error{"vertex count " + std::to_string(header.vertex_count) + " (" +
                 std::to_string(header.surface_vertex_count) + " surface) is impossible (at most " +
                 std::to_string(kMaxTileVertices) + ")"};
  if (header.index_count > kMaxTileIndices || header.surface_index_count > header.index_count)
    return Error{"index counts " + std::to_string(header.surface_index_count) + " of " +
                 std::to_string(header.index_count) + " are impossible (at most " + std::to_string(kMaxTileIndices) + ")"};
  // meshoptimizer asserts whole triangles (Debian builds it with assertions on), so this is
  // checked before any count reaches it.
  if (header.index_count % 3 != 0 || header.surface_index_count % 3 != 0)
    return Error{"index counts " + std::to_string(header.surface_index_count) + " of " +
                 std::to_string(header.index_count) + " are not whole triangles"};
  if (child_count > kMaxChildPaths) return Error{std::to_string(child_count) + " child references (at most 4)"};
  header.child_paths.resize(child_count);
  if (section_count < kCoreSectionCount)
    return Error{"tile has " + std::to_string(section_count) + " sections (needs VERT, SURF and SKRT)"};
  // Each entry takes 24 directory bytes, so a count the directory cannot hold is rejected
  // before anything is allocated for it.
  if (std::uint64_t{section_count} * kSectionEntryBytes > header.directory_size)
    return Error{"section count " + std::to_string(section_count) + " does not fit the tile directory"};
  header.sections.resize(section_count);
  return Ok{};
}

Status read_child_paths(ByteReader& in, TileDirectory& header) {
  for (std::string& path : header.child_paths) {
    const std::uint16_t length = in.u16();
    const auto bytes = in.bytes(length);
    if (!in.ok()) return Error{in.error()};
    path.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (Status status = check_reference_path(path); !status) return Error{"child " + status.error()};
  }
  return Ok{};
}

// The most raw bytes section `index` can hold for the header's counts; extra sections are
// stored as given, so their raw size is their stored size.
std::uint64_t raw_size_bound(const TileDirectory& header, std::size_t index, const TileSectionInfo& info) {
  switch (index) {
    case 0: return vertex_stream_bound(header.vertex_count);
    case 1: return triangle_stream_bound(header.surface_index_count, header.vertex_count);
    case 2: return triangle_stream_bound(header.index_count - header.surface_index_count, header.vertex_count);
    default: return info.stored_size;
  }
}

Status check_section_entry(const TileDirectory& header, const TileSectionInfo& info, std::size_t index,
                           std::uint64_t expected_offset) {
  const std::string name = "section #" + std::to_string(index) + " (" + section_type_name(info.type) + ")";
  const bool core = index < kCoreSectionCount;
  constexpr std::array<std::uint32_t, kCoreSectionCount> kCore = {kSectionVertices, kSectionSurfaceIndices,
                                                                   kSectionSkirtIndices};
  if (core && info.type != kCore[index])
    return Error{name + " is not the expected " + section_type_name(kCore[index])};
  if (!core && is_core_section_type(info.type)) return Error{name + " repeats a core section"};
  if (info.offset != expected_offset)
    return Error{name + " starts at byte " + std::to_string(info.offset) + ", expected " +
                 std::to_string(expected_offset)};
  if (info.compression == SectionCompression::kStored && info.raw_size != info.stored_size)
    return Error{name + " is stored but its sizes differ"};
  if (!core && info.compression != SectionCompression::kStored)
    return Error{name + " is compressed (extra sections are stored as given)"};
  if (info.compression == SectionCompression::kZstd && info.raw_size > kMaxZstdRatio * info.stored_size)
    return Error{name + " claims " + std::to_string(info.raw_size) + " bytes from " +
                 std::to_string(info.stored_size) + " compressed (more than 64 to 1)"};
  if (info.raw_size > raw_size_bound(header, index, info))
    return Error{name + " claims " + std::to_string(info.raw_size) + " raw bytes, more than its counts allow (" +
                 std::to_string(raw_size_bound(header, index, info)) + ")"};
  return Ok{};
}

Status read_section_table(ByteReader& in, TileDirectory& header) {
  std::uint64_t offset = header.directory_size;
  for (std::size_t i = 0; i < header.sections.size(); ++i) {
    TileSectionInfo& info = header.sections[i];
    info.type = in.u32();
    const std::uint8_t compression = in.u8();
    const auto reserved = in.bytes(3);
    info.offset = in.u32();
    info.stored_size = in.u32();
    info.raw_size = in.u32();
    info.crc32 = in.u32();
    if (!in.ok()) return Error{in.error()};
    if (compression > static_cast<std::uint8_t>(SectionCompression::kZstd))
      return Error{"section " + section_type_name(info.type) + " uses unknown compression " +
                   std::to_string(compression)};
    if (reserved[0] != 0 || reserved[1] != 0 || reserved[2] != 0)
      return Error{"section " + section_type_name(info.type) + " has non-zero reserved bytes"};
    info.compression = static_cast<SectionCompression>(compression);
    if (Status status = check_section_entry(header, info, i, offset); !status) return status;
    offset += info.stored_size;
  }
  if (offset != header.file_size)
    return Error{"sections end at byte " + std::to_string(offset) + " but the file is " +
                 std::to_string(header.file_size) + " bytes"};
  return Ok{};
}

Status read_directory_start(std::span<const std::uint8_t> prefix, TileDirectory& header) {
  if (prefix.size() < kTileFixedHeaderBytes)
    return Error{"truncated at byte " + std::to_string(prefix.size()) + " (a tile header is 128 bytes)"};
  if (std::memcmp(prefix.data(), kMagic.data(), kMagic.size()) != 0)
    return Error{"bad magic: not an FVSS tile (.fvt) file"};
  ByteReader in(prefix.subspan(kMagic.size()), kMagic.size());
  header.format_version = in.u16();
  const std::uint16_t fixed_size = in.u16();
  header.directory_size = in.u32();
  header.file_size = in.u32();
  if (header.format_version != kTileFormatVersion)
    return Error{"unsupported tile format version " + std::to_string(header.format_version) +
                 " (this build reads version " + std::to_string(kTileFormatVersion) + ")"};
  if (fixed_size != kTileFixedHeaderBytes)
    return Error{"tile header size " + std::to_string(fixed_size) + " is not 128"};
  if (header.directory_size < kTileFixedHeaderBytes + kCoreSectionCount * kSectionEntryBytes + 4 ||
      header.directory_size > header.file_size)
    return Error{"tile directory size " + std::to_string(header.directory_size) + " is impossible for a " +
                 std::to_string(header.file_size) + "-byte file"};
  if (prefix.size() < header.directory_size)
    return Error{"truncated at byte " + std::to_string(prefix.size()) + " (the tile directory is " +
                 std::to_string(header.directory_size) + " bytes)"};
  return Ok{};
}

}  // namespace

Result<TileDirectory> read_tile_directory(std::span<const std::uint8_t> prefix, bool verify_checksum) {
  TileDirectory header;
  if (Status status = read_directory_start(prefix, header); !status) return status.take_error();
  const auto directory = prefix.first(header.directory_size);
  if (verify_checksum) {
    ByteReader crc_in(directory.last(4));
    if (crc32_of(directory.first(directory.size() - 4)) != crc_in.u32())
      return Error{"tile directory checksum mismatch"};
  }
  ByteReader in(directory.first(directory.size() - 4));
  in.bytes(20);  // magic, version, sizes: read above
  if (Status status = read_fixed_fields(in, header); !status) return status.take_error();
  if (Status status = read_child_paths(in, header); !status) return status.take_error();
  if (Status status = read_section_table(in, header); !status) return status.take_error();
  if (in.remaining() != 0)
    return Error{"tile directory has " + std::to_string(in.remaining()) + " bytes after its section table"};
  return header;
}

}  // namespace fvss::formats
