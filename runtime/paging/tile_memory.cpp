#include "runtime/paging/tile_memory.h"

#include "formats/culture_section.h"
#include "formats/texture_section.h"

namespace fvss::paging {

std::uint64_t render_array_bytes(std::size_t vertex_count, std::size_t index_count) {
  const std::size_t index_bytes = vertex_count <= 65536 ? 2 : 4;
  return std::uint64_t{vertex_count} * kRenderVertexBytes + std::uint64_t{index_count} * index_bytes;
}

std::uint64_t ground_field_bytes(std::size_t surface_vertex_count, std::size_t surface_triangle_count) {
  return std::uint64_t{surface_vertex_count} * 24 + std::uint64_t{surface_triangle_count} * (12 + 2 + 12);
}

TileMemory tile_memory(const formats::Tile& decoded) {
  std::uint64_t header = sizeof(formats::Tile);
  for (const auto& path : decoded.child_paths) header += sizeof(path) + path.capacity();
  for (const auto& section : decoded.extra_sections) header += sizeof(section) + section.bytes.capacity();
  const std::uint64_t ground = ground_field_bytes(decoded.mesh.surface_vertex_count, decoded.mesh.surface_index_count / 3);
  std::uint64_t gpu = render_array_bytes(decoded.mesh.vertices.size(), decoded.mesh.indices.size());
  std::uint64_t culture = 0;
  // Visual content: the texture stays compressed in video memory (and its CPU copy with the
  // image until the tile goes); culture costs a transform per instance (its models are shared
  // by every tile and not charged here).
  if (const auto* texture = formats::find_section(decoded, formats::kSectionTexture)) {
    const std::uint64_t texels = formats::texture_section_texel_bytes(texture->bytes);
    gpu += texels;
    header += texels;
  }
  if (const auto* section = formats::find_section(decoded, formats::kSectionCulture))
    culture = kCultureInstanceBytes * formats::culture_section_instance_count(section->bytes);
  return {header + ground + gpu + culture + kRenderNodeOverheadBytes, gpu};
}

}  // namespace fvss::paging
