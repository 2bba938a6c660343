#include "formats/tile_codec.h"

#include <zstd.h>

#include <algorithm>
#include <cassert>

#include "formats/mesh_streams.h"
#include "formats/tile_directory.h"

namespace fvss::formats {

namespace {

// zstd level for the mesh sections. On a 16k-triangle tile's meshopt streams (58.5 kB) level 3
// gives 49.1 kB in 0.55 ms, level 9 48.5 kB in 2.0 ms, level 19 48.3 kB in 12.7 ms: beyond 3
// the pipeline pays encode time for about 1%.
constexpr int kZstdLevel = 3;

// A core section's stored form: zstd when it is smaller and within the decoder's ratio limit.
SectionPayload compress_core(std::uint32_t type, std::vector<std::uint8_t> raw) {
  std::vector<std::uint8_t> packed(ZSTD_compressBound(raw.size()));
  const std::size_t size = ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), kZstdLevel);
  const bool use = !ZSTD_isError(size) && size < raw.size() && raw.size() <= kMaxZstdRatio * size;
  if (!use) return {type, SectionCompression::kStored, static_cast<std::uint32_t>(raw.size()), std::move(raw)};
  packed.resize(size);
  return {type, SectionCompression::kZstd, static_cast<std::uint32_t>(raw.size()), std::move(packed)};
}

}  // namespace

std::vector<std::uint8_t> encode_tile(const Tile& tile) {
  assert(check_tile(tile).ok());
  const TileMesh& mesh = tile.mesh;
  const std::span<const std::uint32_t> indices(mesh.indices);
  std::vector<SectionPayload> sections;
  sections.push_back(compress_core(kSectionVertices, encode_vertex_stream(mesh.vertices)));
  sections.push_back(compress_core(kSectionSurfaceIndices,
                                   encode_triangle_stream(indices.first(mesh.surface_index_count), mesh.vertices.size())));
  sections.push_back(compress_core(kSectionSkirtIndices,
                                   encode_triangle_stream(indices.subspan(mesh.surface_index_count), mesh.vertices.size())));
  for (const TileSection& extra : tile.extra_sections)
    sections.push_back({extra.type, SectionCompression::kStored, static_cast<std::uint32_t>(extra.bytes.size()),
                        extra.bytes});
  return write_tile_file(tile, sections);
}

void canonicalise_triangle_rotation(TileMesh& mesh) {
  const std::span<std::uint32_t> indices(mesh.indices);
  formats::canonicalise_triangle_rotation(indices.first(mesh.surface_index_count), mesh.vertices.size());
  formats::canonicalise_triangle_rotation(indices.subspan(mesh.surface_index_count), mesh.vertices.size());
}

namespace {

// A section's raw bytes: a view of the file when stored, its own buffer when decompressed.
struct SectionBytes {
  std::span<const std::uint8_t> stored;
  std::vector<std::uint8_t> decompressed;
  bool compressed = false;

  std::span<const std::uint8_t> raw() const { return compressed ? std::span(decompressed) : stored; }
};

Result<SectionBytes> section_raw_bytes(std::span<const std::uint8_t> file, const TileSectionInfo& info,
                                       const DecodeOptions& options) {
  SectionBytes section;
  section.stored = file.subspan(info.offset, info.stored_size);
  if (options.verify_checksums && crc32_of(section.stored) != info.crc32)
    return Error{"section " + section_type_name(info.type) + " checksum mismatch"};
  if (info.compression == SectionCompression::kStored) return section;
  section.compressed = true;
  section.decompressed.resize(info.raw_size);
  const std::size_t size = ZSTD_decompress(section.decompressed.data(), section.decompressed.size(),
                                           section.stored.data(), section.stored.size());
  if (ZSTD_isError(size) || size != info.raw_size)
    return Error{"section " + section_type_name(info.type) + " does not decompress to its " +
                 std::to_string(info.raw_size) + " bytes"};
  return section;
}

Status decode_mesh(std::span<const std::uint8_t> file, const TileDirectory& header, const DecodeOptions& options,
                   TileMesh& mesh) {
  mesh.height_offset_m = header.height_offset_m;
  mesh.height_step_m = header.height_step_m;
  mesh.surface_vertex_count = header.surface_vertex_count;
  mesh.surface_index_count = header.surface_index_count;
  auto vertex_bytes = section_raw_bytes(file, header.sections[0], options);
  if (!vertex_bytes) return vertex_bytes.take_error();
  auto vertices = decode_vertex_stream(vertex_bytes->raw(), header.vertex_count);
  if (!vertices) return vertices.take_error();
  mesh.vertices = std::move(*vertices);

  // Each triangle costs at least one byte of its section (see decode_triangle_stream), so the
  // counts are bounded by the sections' sizes before the index array is allocated.
  const std::size_t skirt_count = header.index_count - header.surface_index_count;
  if (header.surface_index_count > 3 * std::size_t{header.sections[1].raw_size} ||
      skirt_count > 3 * std::size_t{header.sections[2].raw_size})
    return Error{"index counts " + std::to_string(header.surface_index_count) + " of " +
                 std::to_string(header.index_count) + " are impossible for their sections"};
  auto surface = section_raw_bytes(file, header.sections[1], options);
  if (!surface) return surface.take_error();
  auto skirt = section_raw_bytes(file, header.sections[2], options);
  if (!skirt) return skirt.take_error();
  mesh.indices.resize(header.index_count);
  const std::span<std::uint32_t> indices(mesh.indices);
  if (Status status = decode_triangle_stream(surface->raw(), indices.first(header.surface_index_count), "SURF"); !status)
    return status;
  return decode_triangle_stream(skirt->raw(), indices.subspan(header.surface_index_count), "SKRT");
}

}  // namespace

Result<TileDirectory> peek_tile_directory(std::span<const std::uint8_t> prefix) { return read_tile_directory(prefix); }

Result<Tile> decode_tile(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  auto header = read_tile_directory(bytes, options.verify_checksums);
  if (!header) return header.take_error();
  if (header->file_size != bytes.size())
    return Error{"tile file is " + std::to_string(bytes.size()) + " bytes but its header says " +
                 std::to_string(header->file_size)};
  Tile tile;
  static_cast<TileHeader&>(tile) = *header;
  if (Status status = decode_mesh(bytes, *header, options, tile.mesh); !status) return status.take_error();
  for (std::size_t i = 3; i < header->sections.size(); ++i) {
    auto raw = section_raw_bytes(bytes, header->sections[i], options);
    if (!raw) return raw.take_error();
    const auto content = raw->raw();
    tile.extra_sections.push_back({header->sections[i].type, std::vector<std::uint8_t>(content.begin(), content.end())});
  }
  if (Status status = check_tile(tile); !status) return status.take_error();
  return tile;
}

}  // namespace fvss::formats
