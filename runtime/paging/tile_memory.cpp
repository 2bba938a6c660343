#include "runtime/paging/tile_memory.h"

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
  const std::uint64_t arrays = render_array_bytes(decoded.mesh.vertices.size(), decoded.mesh.indices.size());
  return {header + ground + arrays + kRenderNodeOverheadBytes, arrays};
}

}  // namespace fvss::paging
