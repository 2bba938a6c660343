// What a resident tile costs, in bytes, as the viewer holds it: on the CPU side the tile's header,
// its ground field (formats/height_query.h, for the gear) and the render arrays; on the GPU side
// the same arrays in buffers. Headless runs charge the same amounts, so their budgets and
// figures mean what they mean in the viewer.
#pragma once

#include <cstddef>
#include <cstdint>

#include "formats/tile.h"

namespace fvss::paging {

struct TileMemory {
  std::uint64_t cpu_bytes = 0;
  std::uint64_t gpu_bytes = 0;

  std::uint64_t total() const { return cpu_bytes + gpu_bytes; }
};

// The render layout the viewer builds (runtime/terrain/tile_geometry.h): float position, float
// normal, RGBA8 colour per vertex; 16-bit indices when the vertices allow, else 32-bit.
inline constexpr std::size_t kRenderVertexBytes = 12 + 12 + 4;
// Scene-graph objects per tile (transform, geode, geometry, arrays, primitive set): an estimate.
inline constexpr std::size_t kRenderNodeOverheadBytes = 2048;
// A culture instance as runtime/scene/culture_node.h draws it: an osg::MatrixTransform (about
// 400 bytes with its matrix, bound and child list) and its share of the cell's group.
inline constexpr std::size_t kCultureInstanceBytes = 448;

std::uint64_t render_array_bytes(std::size_t vertex_count, std::size_t index_count);
// formats::TileHeightField: 24 bytes a surface vertex, 12 a triangle, and its grid of about two
// triangles a cell with each triangle listed in about three cells (an estimate).
std::uint64_t ground_field_bytes(std::size_t surface_vertex_count, std::size_t surface_triangle_count);
// Precondition: `decoded` still has its mesh.
TileMemory tile_memory(const formats::Tile& decoded);

}  // namespace fvss::paging
