#include "formats/mesh_streams.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstddef>
#include <mutex>

#include "formats/byte_io.h"
#include "formats/tile_directory.h"

namespace fvss::formats {

// meshoptimizer chooses its encoding versions through process-wide setters. Pin them once so
// the bytes do not depend on the library's default: vertex codec 0 and index codec 1 are what
// tile format version 1 writes (both decodable by meshoptimizer 0.14 and later).
void pin_meshopt_versions() {
  static std::once_flag once;
  std::call_once(once, [] {
    meshopt_encodeVertexVersion(0);
    meshopt_encodeIndexVersion(1);
  });
}

namespace {

void pack_vertex(const MeshVertex& vertex, std::uint8_t* out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(vertex.u >> (8 * i));
  for (int i = 0; i < 4; ++i) out[4 + i] = static_cast<std::uint8_t>(vertex.v >> (8 * i));
  out[8] = static_cast<std::uint8_t>(vertex.height_q);
  out[9] = static_cast<std::uint8_t>(vertex.height_q >> 8);
  out[10] = static_cast<std::uint8_t>(vertex.normal_oct[0]);
  out[11] = static_cast<std::uint8_t>(vertex.normal_oct[1]);
}

// On a little-endian host MeshVertex (u32, u32, u16, i8[2], no padding) is byte for byte the
// stream's record.
constexpr bool kVertexIsItsRecord = std::endian::native == std::endian::little && sizeof(MeshVertex) == 12 &&
                                    offsetof(MeshVertex, v) == 4 && offsetof(MeshVertex, height_q) == 8 &&
                                    offsetof(MeshVertex, normal_oct) == 10;

MeshVertex unpack_vertex(const std::uint8_t* in) {
  MeshVertex vertex;
  for (int i = 0; i < 4; ++i) vertex.u |= std::uint32_t{in[i]} << (8 * i);
  for (int i = 0; i < 4; ++i) vertex.v |= std::uint32_t{in[4 + i]} << (8 * i);
  vertex.height_q = static_cast<std::uint16_t>(in[8] | in[9] << 8);
  vertex.normal_oct[0] = static_cast<std::int8_t>(in[10]);
  vertex.normal_oct[1] = static_cast<std::int8_t>(in[11]);
  return vertex;
}

// The r with original corner k == decoded corner (k + r) % 3, smallest first (a degenerate
// triangle may match several).
std::uint8_t rotation_of(const std::uint32_t* original, const std::uint32_t* decoded) {
  for (std::uint8_t r = 0; r < 3; ++r)
    if (original[0] == decoded[r] && original[1] == decoded[(r + 1) % 3] && original[2] == decoded[(r + 2) % 3])
      return r;
  assert(!"meshopt's index codec changed a triangle beyond rotation");
  return 0;
}

}  // namespace

std::size_t vertex_stream_bound(std::size_t vertex_count) {
  return meshopt_encodeVertexBufferBound(vertex_count, kPackedVertexBytes);
}

std::size_t triangle_stream_bound(std::size_t index_count, std::size_t vertex_count) {
  assert(index_count % 3 == 0);
  return 4 + meshopt_encodeIndexBufferBound(index_count, vertex_count) + (index_count / 3 + 3) / 4;
}

std::vector<std::uint8_t> encode_vertex_stream(const std::vector<MeshVertex>& vertices) {
  pin_meshopt_versions();
  std::vector<std::uint8_t> packed(vertices.size() * kPackedVertexBytes);
  for (std::size_t i = 0; i < vertices.size(); ++i) pack_vertex(vertices[i], &packed[i * kPackedVertexBytes]);
  std::vector<std::uint8_t> encoded(meshopt_encodeVertexBufferBound(vertices.size(), kPackedVertexBytes));
  const std::size_t size = meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), packed.data(),
                                                      vertices.size(), kPackedVertexBytes);
  assert(size > 0);
  encoded.resize(size);
  return encoded;
}

Result<std::vector<MeshVertex>> decode_vertex_stream(std::span<const std::uint8_t> stream, std::uint32_t count) {
  // meshopt's densest vertex encoding is 48 bytes per block of 256 vertices of 12 bytes, so more
  // than 6 vertices per encoded byte cannot be real: checked before anything is allocated.
  if (count > kMaxTileVertices || count > 6 * stream.size())
    return Error{"vertex count " + std::to_string(count) + " is impossible for a " + std::to_string(stream.size()) +
                 "-byte vertex section"};
  std::vector<MeshVertex> vertices(count);
  if constexpr (kVertexIsItsRecord) {
    // The record is MeshVertex's own memory layout here: decode in place, no second buffer.
    if (meshopt_decodeVertexBuffer(vertices.data(), count, kPackedVertexBytes, stream.data(), stream.size()) != 0)
      return Error{"section VERT is not a valid meshoptimizer vertex stream"};
    return vertices;
  }
  std::vector<std::uint8_t> packed(std::size_t{count} * kPackedVertexBytes);
  if (meshopt_decodeVertexBuffer(packed.data(), count, kPackedVertexBytes, stream.data(), stream.size()) != 0)
    return Error{"section VERT is not a valid meshoptimizer vertex stream"};
  for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = unpack_vertex(&packed[i * kPackedVertexBytes]);
  return vertices;
}

std::vector<std::uint8_t> encode_triangle_stream(std::span<const std::uint32_t> indices, std::size_t vertex_count) {
  assert(indices.size() % 3 == 0);
  pin_meshopt_versions();
  std::vector<std::uint8_t> encoded(meshopt_encodeIndexBufferBound(indices.size(), vertex_count));
  const std::size_t size = meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), indices.size());
  assert(size > 0);
  encoded.resize(size);

  std::vector<std::uint32_t> decoded(indices.size());
  const int status = meshopt_decodeIndexBuffer(decoded.data(), decoded.size(), sizeof(std::uint32_t), encoded.data(),
                                               encoded.size());
  assert(status == 0);
  (void)status;
  const std::size_t triangles = indices.size() / 3;
  std::vector<std::uint8_t> rotations((triangles + 3) / 4);
  bool rotated = false;
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint8_t r = rotation_of(&indices[3 * t], &decoded[3 * t]);
    rotations[t / 4] = static_cast<std::uint8_t>(rotations[t / 4] | r << (2 * (t % 4)));
    rotated = rotated || r != 0;
  }

  ByteWriter out;
  out.reserve(4 + encoded.size() + rotations.size());
  out.u32(static_cast<std::uint32_t>(encoded.size()));
  out.bytes(encoded);
  if (rotated) out.bytes(rotations);
  return out.take();
}

void canonicalise_triangle_rotation(std::span<std::uint32_t> indices, std::size_t vertex_count) {
  assert(indices.size() % 3 == 0);
  pin_meshopt_versions();
  std::vector<std::uint8_t> encoded(meshopt_encodeIndexBufferBound(indices.size(), vertex_count));
  encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), indices.size()));
  const int status = meshopt_decodeIndexBuffer(indices.data(), indices.size(), sizeof(std::uint32_t), encoded.data(),
                                               encoded.size());
  assert(status == 0);
  (void)status;
}

Status decode_triangle_stream(std::span<const std::uint8_t> stream, std::span<std::uint32_t> out,
                              const std::string& name) {
  if (out.size() % 3 != 0) return Error{"section " + name + " holds a partial triangle"};
  ByteReader in(stream);
  const std::uint32_t codec_size = in.u32();
  const auto codec = in.bytes(codec_size);
  if (!in.ok()) return Error{"section " + name + ": " + in.error()};
  const std::size_t triangles = out.size() / 3;
  const std::size_t rotation_size = in.remaining();
  if (rotation_size != 0 && rotation_size != (triangles + 3) / 4)
    return Error{"section " + name + " rotation stream is " + std::to_string(rotation_size) + " bytes, expected " +
                 std::to_string((triangles + 3) / 4)};
  // meshopt's index decoder reads at least one code byte per triangle and a 16-byte tail: a
  // count the stream cannot hold is rejected before decoding (its documented precondition).
  if (codec.size() < 17 + triangles)
    return Error{"index count " + std::to_string(out.size()) + " is impossible for the " +
                 std::to_string(codec.size()) + "-byte section " + name};
  if (meshopt_decodeIndexBuffer(out.data(), out.size(), sizeof(std::uint32_t), codec.data(), codec.size()) != 0)
    return Error{"section " + name + " is not a valid meshoptimizer index stream"};
  if (rotation_size == 0) return Ok{};
  const auto rotations = in.bytes(rotation_size);
  for (std::size_t t = 0; t < triangles; ++t) {
    const unsigned r = (rotations[t / 4] >> (2 * (t % 4))) & 3u;
    std::uint32_t* tri = &out[3 * t];
    if (r == 1) std::rotate(tri, tri + 1, tri + 3);
    else if (r == 2) std::rotate(tri, tri + 2, tri + 3);
    else if (r == 3) return Error{"section " + name + " rotation of triangle " + std::to_string(t) + " is 3"};
  }
  const unsigned used_bits = 2 * (triangles % 4);
  if (used_bits != 0 && (rotations.back() >> used_bits) != 0)
    return Error{"section " + name + " rotation stream has non-zero padding"};
  return Ok{};
}

}  // namespace fvss::formats
