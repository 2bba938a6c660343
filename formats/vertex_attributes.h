// What a MeshVertex means, in one place for the writer and the readers: its position relative
// to the tile's south-west corner and its normal, decoded from the octahedral snorm8 pair
// (Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors",
// JCGT 3(2) 2014, the "oct" mapping).
#pragma once

#include <array>
#include <cstdint>

#include "formats/tile.h"

namespace fvss::formats {

inline double vertex_height_m(const TileMesh& mesh, const MeshVertex& vertex) {
  return mesh.height_offset_m + vertex.height_q * mesh.height_step_m;
}

// Metres east, north and up from the tile's south-west corner at height 0: the tile-local
// position the runtime places with the tile's double-precision origin.
inline std::array<double, 3> vertex_local_position_m(const Tile& tile, const MeshVertex& vertex) {
  return {vertex.u * tile.sample_spacing_m, vertex.v * tile.sample_spacing_m, vertex_height_m(tile.mesh, vertex)};
}

// Unit vector (x east, y north, z up) to its octahedral snorm8 pair; the input need not be
// normalised but must not be zero.
std::array<std::int8_t, 2> encode_oct_normal(double x, double y, double z);
// The unit normal of a pair; any pair decodes (to a unit vector).
std::array<float, 3> decode_oct_normal(std::int8_t x, std::int8_t y);

}  // namespace fvss::formats
