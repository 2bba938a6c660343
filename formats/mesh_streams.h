// Inside the tile codec: a tile's vertices and triangle lists as meshoptimizer streams.
//
// Vertex stream: meshopt_encodeVertexBuffer over 12-byte little-endian records (u32 u, u32 v,
// u16 height_q, i8 normal_oct[2]).
// Triangle stream: u32 n, then n bytes of meshopt_encodeIndexBuffer output, then a rotation
// stream that is either empty or ceil(triangles / 4) bytes of 2-bit values (LSB first): the
// index codec keeps each triangle and its winding but may start it at another corner, and the
// rotation r puts it back (original corner k = decoded corner (k + r) % 3). It is written only
// when some triangle needs it, so lossless costs nothing for meshes that are already canonical.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"
#include "formats/tile.h"

namespace fvss::formats {

// Pins meshoptimizer's encoder versions (process-wide setters) to vertex codec 0 and index codec
// 1, once; every encoder in formats/ calls it first (the model codec too), so bytes never depend
// on the library's defaults.
void pin_meshopt_versions();

// The largest stream a valid mesh of these counts can have (meshoptimizer's encode bounds plus
// our framing): a section claiming more raw bytes is rejected before it is decompressed.
std::size_t vertex_stream_bound(std::size_t vertex_count);
// Precondition: index_count is a multiple of 3 (meshoptimizer asserts it).
std::size_t triangle_stream_bound(std::size_t index_count, std::size_t vertex_count);

std::vector<std::uint8_t> encode_vertex_stream(const std::vector<MeshVertex>& vertices);
// `count` comes from the untrusted header: checked against the stream's size before allocating.
Result<std::vector<MeshVertex>> decode_vertex_stream(std::span<const std::uint8_t> stream, std::uint32_t count);

// Precondition: indices.size() is a multiple of 3 and every index < vertex_count.
std::vector<std::uint8_t> encode_triangle_stream(std::span<const std::uint32_t> indices, std::size_t vertex_count);
// Rotates each triangle (never reorders or rewinds it) to the corner the index codec starts it
// at, so its stream needs no rotation bytes.
void canonicalise_triangle_rotation(std::span<std::uint32_t> indices, std::size_t vertex_count);
// Decodes `out.size()` indices (a multiple of 3, checked); `name` is the section, for errors.
Status decode_triangle_stream(std::span<const std::uint8_t> stream, std::span<std::uint32_t> out,
                              const std::string& name);

}  // namespace fvss::formats
