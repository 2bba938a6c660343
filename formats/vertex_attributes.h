// What a stored vertex means, in one place for the writers (tile assembly, model optimisation)
// and every reader (runtime, exports, checks, height queries): its height from the quantised
// integer, its tile-local position, and its unit normal from the octahedral snorm8 pair
// (Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors",
// JCGT 3(2) 2014, the "oct" mapping; worst-case angular error of snorm8 about 1.2 degrees).
// MeshVertex (tiles) and ModelVertex (models) share the normal encoding.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "formats/tile.h"

namespace fvss::formats {

// height = height_offset_m + height_q * height_step_m, in double: every tile of a level has an
// offset that is a multiple of its step, so a shared border vertex decodes to the same double.
inline double vertex_height_m(const TileMesh& mesh, const MeshVertex& vertex) {
  return mesh.height_offset_m + vertex.height_q * mesh.height_step_m;
}

// The quantised height of `height_m` on the mesh's height grid, or nothing when it does not
// fit 16 bits above the offset.
std::optional<std::uint16_t> quantise_vertex_height(const TileMesh& mesh, double height_m);

// Metres east, north and up from the tile's south-west corner at height 0: the tile-local
// position the runtime places with the tile's double-precision origin.
inline std::array<double, 3> vertex_local_position_m(const Tile& tile, const MeshVertex& vertex) {
  return {vertex.u * tile.sample_spacing_m, vertex.v * tile.sample_spacing_m, vertex_height_m(tile.mesh, vertex)};
}

// Unit vector (x east, y north, z up for tiles; the model's axes for models) to its octahedral
// snorm8 pair; the input need not be normalised but must not be zero.
std::array<std::int8_t, 2> encode_oct_normal(double x, double y, double z);
// The unit normal of a pair, in float as every reader draws or writes it; any pair decodes (to
// a unit vector).
std::array<float, 3> decode_oct_normal(const std::array<std::int8_t, 2>& encoded);

}  // namespace fvss::formats
