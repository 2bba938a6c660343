#include "runtime/paging/tile_memory.h"

namespace fvss::paging {

std::uint64_t render_array_bytes(std::size_t vertex_count, std::size_t index_count) {
  const std::size_t index_bytes = vertex_count <= 65536 ? 2 : 4;
  return std::uint64_t{vertex_count} * kRenderVertexBytes + std::uint64_t{index_count} * index_bytes;
}

std::uint64_t decoded_tile_bytes(const formats::Tile& tile) {
  std::uint64_t bytes = sizeof(formats::Tile);
  bytes += tile.mesh.vertices.capacity() * sizeof(formats::MeshVertex);
  bytes += tile.mesh.indices.capacity() * sizeof(std::uint32_t);
  for (const auto& path : tile.child_paths) bytes += sizeof(path) + path.capacity();
  for (const auto& section : tile.extra_sections) bytes += sizeof(section) + section.bytes.capacity();
  return bytes;
}

TileMemory tile_memory(const formats::Tile& tile) {
  const std::uint64_t arrays = render_array_bytes(tile.mesh.vertices.size(), tile.mesh.indices.size());
  return {decoded_tile_bytes(tile) + arrays + kRenderNodeOverheadBytes, arrays};
}

}  // namespace fvss::paging
