// What a resident tile costs, in bytes, as the viewer holds it: the decoded tile (kept for height
// queries) and the render arrays on the CPU side, the same arrays again in GPU buffers. Headless
// runs charge the same amounts, so their budgets and figures mean what they mean in the viewer.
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

std::uint64_t render_array_bytes(std::size_t vertex_count, std::size_t index_count);
std::uint64_t decoded_tile_bytes(const formats::Tile& tile);
TileMemory tile_memory(const formats::Tile& tile);

}  // namespace fvss::paging
