#include "formats/model_codec.h"

#include <meshoptimizer.h>
#include <zstd.h>

#include <cassert>
#include <cstring>
#include <memory>

#include "formats/byte_io.h"
#include "formats/mesh_streams.h"
#include "formats/tile_directory.h"

namespace fvss::formats {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'F', 'V', 'M', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kHeaderBytes = 32;
constexpr std::size_t kVertexBytes = sizeof(ModelVertex);
constexpr std::uint8_t kStored = 0;
constexpr std::uint8_t kZstd = 1;
constexpr int kZstdLevel = 12;
// Bodies beyond this are mostly texels (a runway decal's 2 MiB of markings): level 3 packs them
// as small (219 against 218 bytes on a decal's texture) in a twentieth of level 12's time.
constexpr std::size_t kLargeBodyBytes = std::size_t{1} << 20;
constexpr int kLargeBodyZstdLevel = 3;

void put_string(ByteWriter& out, const std::string& text) {
  out.u8(static_cast<std::uint8_t>(text.size()));
  out.bytes(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

std::string get_string(ByteReader& in) {
  const auto bytes = in.bytes(in.u8());
  return std::string(bytes.begin(), bytes.end());
}

template <std::size_t N>
void put_floats(ByteWriter& out, const std::array<float, N>& values) {
  for (float v : values) out.f32(v);
}

template <std::size_t N>
std::array<float, N> get_floats(ByteReader& in) {
  std::array<float, N> values;
  for (float& v : values) v = in.f32();
  return values;
}

std::vector<std::uint8_t> encode_vertices(const std::vector<ModelVertex>& vertices) {
  ByteWriter packed;
  for (const ModelVertex& v : vertices) {
    for (std::uint16_t q : v.position_q) packed.u16(q);
    packed.u8(static_cast<std::uint8_t>(v.normal_oct[0]));
    packed.u8(static_cast<std::uint8_t>(v.normal_oct[1]));
    for (std::uint16_t q : v.uv_q) packed.u16(q);
  }
  pin_meshopt_versions();
  std::vector<std::uint8_t> encoded(meshopt_encodeVertexBufferBound(vertices.size(), kVertexBytes));
  const std::size_t size =
      meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), packed.buffer().data(), vertices.size(), kVertexBytes);
  assert(size > 0);
  encoded.resize(size);
  return encoded;
}

Result<std::vector<ModelVertex>> decode_vertices(std::span<const std::uint8_t> stream, std::uint32_t count,
                                                 const std::string& what) {
  // meshopt's densest vertex encoding holds at most 6 twelve-byte vertices per byte (as tiles).
  if (count > kMaxMeshVertices || count > 6 * stream.size())
    return Error{what + ": " + std::to_string(count) + " vertices are impossible for a " +
                 std::to_string(stream.size()) + "-byte stream"};
  std::vector<std::uint8_t> packed(std::size_t{count} * kVertexBytes);
  if (meshopt_decodeVertexBuffer(packed.data(), count, kVertexBytes, stream.data(), stream.size()) != 0)
    return Error{what + " is not a valid meshoptimizer vertex stream"};
  ByteReader in(packed);
  std::vector<ModelVertex> vertices(count);
  for (ModelVertex& v : vertices) {
    for (std::uint16_t& q : v.position_q) q = in.u16();
    v.normal_oct[0] = static_cast<std::int8_t>(in.u8());
    v.normal_oct[1] = static_cast<std::int8_t>(in.u8());
    for (std::uint16_t& q : v.uv_q) q = in.u16();
  }
  return vertices;
}

void put_mesh(ByteWriter& out, const ModelMesh& mesh) {
  out.u32(mesh.material);
  put_floats(out, mesh.position_offset_m);
  put_floats(out, mesh.position_step_m);
  put_floats(out, mesh.uv_offset);
  put_floats(out, mesh.uv_step);
  out.u32(static_cast<std::uint32_t>(mesh.vertices.size()));
  out.u32(static_cast<std::uint32_t>(mesh.indices.size()));
  const auto vertices = encode_vertices(mesh.vertices);
  out.u32(static_cast<std::uint32_t>(vertices.size()));
  out.bytes(vertices);
  const auto triangles = encode_triangle_stream(mesh.indices, mesh.vertices.size());
  out.u32(static_cast<std::uint32_t>(triangles.size()));
  out.bytes(triangles);
}

Result<ModelMesh> get_mesh(ByteReader& in, std::size_t index) {
  const std::string what = "mesh " + std::to_string(index);
  ModelMesh mesh;
  mesh.material = in.u32();
  mesh.position_offset_m = get_floats<3>(in);
  mesh.position_step_m = get_floats<3>(in);
  mesh.uv_offset = get_floats<2>(in);
  mesh.uv_step = get_floats<2>(in);
  const std::uint32_t vertex_count = in.u32();
  const std::uint32_t index_count = in.u32();
  const auto vertex_stream = in.bytes(in.u32());
  const auto triangle_stream = in.bytes(in.u32());
  if (!in.ok()) return Error{what + ": " + in.error()};
  auto vertices = decode_vertices(vertex_stream, vertex_count, what);
  if (!vertices) return vertices.take_error();
  mesh.vertices = std::move(*vertices);
  // Each triangle costs at least one byte of its stream (mesh_streams.h): bounded before allocating.
  if (index_count > kMaxMeshIndices || index_count > 3 * triangle_stream.size())
    return Error{what + ": " + std::to_string(index_count) + " indices are impossible for a " +
                 std::to_string(triangle_stream.size()) + "-byte stream"};
  mesh.indices.resize(index_count);
  if (Status s = decode_triangle_stream(triangle_stream, mesh.indices, what); !s) return s.take_error();
  return mesh;
}

void put_node(ByteWriter& out, const ModelNode& node) {
  put_string(out, node.name);
  out.u32(static_cast<std::uint32_t>(node.parent));
  put_floats(out, node.translation_m);
  put_floats(out, node.rotation);
  put_floats(out, node.scale);
  for (const auto& meshes : node.lod_meshes) {
    out.u32(static_cast<std::uint32_t>(meshes.size()));
    for (std::uint32_t mesh : meshes) out.u32(mesh);
  }
  const PartMotion& m = node.motion;
  out.u8(static_cast<std::uint8_t>(m.channel));
  out.u8(m.channel_index);
  out.u8(static_cast<std::uint8_t>(m.kind));
  out.u8(m.limited ? 1 : 0);
  put_floats(out, m.pivot_m);
  put_floats(out, m.axis);
  for (float v : {m.offset, m.gain, m.min, m.max}) out.f32(v);
}

Result<ModelNode> get_node(ByteReader& in, std::size_t lod_count, std::size_t index) {
  ModelNode node;
  node.name = get_string(in);
  node.parent = static_cast<std::int32_t>(in.u32());
  node.translation_m = get_floats<3>(in);
  node.rotation = get_floats<4>(in);
  node.scale = get_floats<3>(in);
  for (std::size_t l = 0; l < lod_count && in.ok(); ++l) {
    const std::uint32_t count = in.u32();
    if (count > in.remaining() / 4) return Error{"node " + std::to_string(index) + " mesh list overruns the file"};
    std::vector<std::uint32_t> meshes(count);
    for (std::uint32_t& mesh : meshes) mesh = in.u32();
    node.lod_meshes.push_back(std::move(meshes));
  }
  PartMotion& m = node.motion;
  m.channel = static_cast<PartChannel>(in.u8());
  m.channel_index = in.u8();
  m.kind = static_cast<MotionKind>(in.u8());
  const std::uint8_t limited = in.u8();
  m.limited = limited == 1;
  m.pivot_m = get_floats<3>(in);
  m.axis = get_floats<3>(in);
  m.offset = in.f32();
  m.gain = in.f32();
  m.min = in.f32();
  m.max = in.f32();
  if (!in.ok()) return Error{"node " + std::to_string(index) + ": " + in.error()};
  if (limited > 1) return Error{"node " + std::to_string(index) + " has a bad limit flag"};
  return node;
}

std::vector<std::uint8_t> encode_body(const Model& model) {
  ByteWriter out;
  put_string(out, model.name);
  out.u8(static_cast<std::uint8_t>(model.kind));
  out.u16(static_cast<std::uint16_t>(model.lods.size()));
  for (const ModelLod& lod : model.lods) {
    out.f32(lod.switch_out_m);
    out.f32(lod.error_m);
  }
  out.u16(static_cast<std::uint16_t>(model.textures.size()));
  for (const ModelTexture& t : model.textures) {
    put_string(out, t.name);
    out.u16(static_cast<std::uint16_t>(t.width));
    out.u16(static_cast<std::uint16_t>(t.height));
    out.u8(t.repeat ? 1 : 0);
    out.bytes(t.rgba);
  }
  out.u16(static_cast<std::uint16_t>(model.materials.size()));
  for (const ModelMaterial& m : model.materials) {
    put_string(out, m.name);
    put_floats(out, m.base_color);
    put_floats(out, m.emissive);
    out.f32(m.specular);
    out.f32(m.shininess);
    out.u32(static_cast<std::uint32_t>(m.texture));
    out.u8(static_cast<std::uint8_t>(m.alpha_mode));
    out.u8(m.double_sided ? 1 : 0);
  }
  out.u32(static_cast<std::uint32_t>(model.meshes.size()));
  for (const ModelMesh& mesh : model.meshes) put_mesh(out, mesh);
  out.u32(static_cast<std::uint32_t>(model.nodes.size()));
  for (const ModelNode& node : model.nodes) put_node(out, node);
  return out.take();
}

Status get_textures_and_materials(ByteReader& in, Model& model) {
  const std::uint16_t texture_count = in.u16();
  if (texture_count > kMaxModelTextures) return Error{"model claims " + std::to_string(texture_count) + " textures"};
  for (int i = 0; i < texture_count && in.ok(); ++i) {
    ModelTexture t;
    t.name = get_string(in);
    t.width = in.u16();
    t.height = in.u16();
    const std::uint8_t repeat = in.u8();
    if (repeat > 1) return Error{"texture " + std::to_string(i) + " has a bad wrap flag"};
    t.repeat = repeat == 1;
    const auto texels = in.bytes(std::size_t{t.width} * t.height * 4);
    t.rgba.assign(texels.begin(), texels.end());
    model.textures.push_back(std::move(t));
  }
  const std::uint16_t material_count = in.u16();
  if (material_count > kMaxModelMaterials || std::size_t{material_count} * 43 > in.remaining())
    return Error{"model claims " + std::to_string(material_count) + " materials"};
  for (int i = 0; i < material_count && in.ok(); ++i) {
    ModelMaterial m;
    m.name = get_string(in);
    m.base_color = get_floats<4>(in);
    m.emissive = get_floats<3>(in);
    m.specular = in.f32();
    m.shininess = in.f32();
    m.texture = static_cast<std::int32_t>(in.u32());
    m.alpha_mode = static_cast<AlphaMode>(in.u8());
    const std::uint8_t double_sided = in.u8();
    if (double_sided > 1) return Error{"material " + std::to_string(i) + " has a bad double-sided flag"};
    m.double_sided = double_sided == 1;
    model.materials.push_back(std::move(m));
  }
  if (!in.ok()) return Error{"model: " + in.error()};
  return Ok{};
}

Result<Model> decode_body(std::span<const std::uint8_t> body) {
  ByteReader in(body);
  Model model;
  model.name = get_string(in);
  model.kind = static_cast<ModelKind>(in.u8());
  const std::uint16_t lod_count = in.u16();
  if (lod_count > kMaxModelLods) return Error{"model claims " + std::to_string(lod_count) + " levels of detail"};
  for (int l = 0; l < lod_count; ++l) model.lods.push_back({in.f32(), in.f32()});
  if (Status s = get_textures_and_materials(in, model); !s) return s.take_error();
  const std::uint32_t mesh_count = in.u32();
  if (mesh_count > kMaxModelMeshes || mesh_count > in.remaining() / 64)
    return Error{"model claims " + std::to_string(mesh_count) + " meshes"};
  for (std::uint32_t i = 0; i < mesh_count; ++i) {
    auto mesh = get_mesh(in, i);
    if (!mesh) return mesh.take_error();
    model.meshes.push_back(std::move(*mesh));
  }
  const std::uint32_t node_count = in.u32();
  if (node_count > kMaxModelNodes || node_count > in.remaining() / 60)
    return Error{"model claims " + std::to_string(node_count) + " nodes"};
  for (std::uint32_t i = 0; i < node_count; ++i) {
    auto node = get_node(in, lod_count, i);
    if (!node) return node.take_error();
    model.nodes.push_back(std::move(*node));
  }
  if (!in.ok()) return Error{"model: " + in.error()};
  if (in.remaining() != 0) return Error{"model has " + std::to_string(in.remaining()) + " bytes after its nodes"};
  if (Status s = check_model(model); !s) return s.take_error();
  return model;
}

}  // namespace

std::vector<std::uint8_t> encode_model(const Model& model) {
  assert(check_model(model).ok());
  const std::vector<std::uint8_t> raw = encode_body(model);
  assert(raw.size() <= kMaxModelBodyBytes);
  std::vector<std::uint8_t> packed(ZSTD_compressBound(raw.size()));
  // One compression context a thread, kept: a fresh one allocates and clears tens of MiB of
  // tables at this level, which cost 0.18 s a model (page faults) when a build writes a hundred
  // runway decals. The bytes are the same: the parameters are.
  thread_local const std::unique_ptr<ZSTD_CCtx, std::size_t (*)(ZSTD_CCtx*)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  const int level = raw.size() > kLargeBodyBytes ? kLargeBodyZstdLevel : kZstdLevel;
  const std::size_t packed_size = context ? ZSTD_compressCCtx(context.get(), packed.data(), packed.size(), raw.data(), raw.size(), level)
                                          : ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), level);
  const bool use_zstd = !ZSTD_isError(packed_size) && packed_size < raw.size();
  const std::span<const std::uint8_t> body =
      use_zstd ? std::span<const std::uint8_t>(packed).first(packed_size) : std::span<const std::uint8_t>(raw);

  ByteWriter out;
  out.bytes(kMagic);
  out.u16(kModelFormatVersion);
  out.u16(static_cast<std::uint16_t>(kHeaderBytes));
  out.u32(static_cast<std::uint32_t>(kHeaderBytes + body.size()));
  out.u32(static_cast<std::uint32_t>(raw.size()));
  out.u8(use_zstd ? kZstd : kStored);
  out.zeros(3);
  out.u32(crc32_of(body));
  out.u32(crc32_of(std::span<const std::uint8_t>(out.buffer())));
  out.bytes(body);
  return out.take();
}

Result<Model> decode_model(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kHeaderBytes) return Error{"model file is " + std::to_string(bytes.size()) + " bytes, too short"};
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return Error{"bad magic: not an FVSS model file"};
  ByteReader in(bytes.first(kHeaderBytes));
  in.bytes(sizeof kMagic);
  const std::uint16_t version = in.u16();
  const std::uint16_t header_size = in.u16();
  const std::uint32_t file_size = in.u32();
  const std::uint32_t raw_size = in.u32();
  const std::uint8_t compression = in.u8();
  const auto reserved = in.bytes(3);
  const std::uint32_t body_crc = in.u32();
  const std::uint32_t header_crc = in.u32();
  if (version != kModelFormatVersion)
    return Error{"unsupported model format version " + std::to_string(version) + " (this build reads " +
                 std::to_string(kModelFormatVersion) + ")"};
  if (crc32_of(bytes.first(kHeaderBytes - 4)) != header_crc) return Error{"model header checksum mismatch"};
  if (header_size != kHeaderBytes || reserved[0] != 0 || reserved[1] != 0 || reserved[2] != 0)
    return Error{"model header is malformed"};
  if (file_size != bytes.size())
    return Error{"model file is " + std::to_string(bytes.size()) + " bytes but its header says " +
                 std::to_string(file_size)};
  const auto body = bytes.subspan(kHeaderBytes);
  if (crc32_of(body) != body_crc) return Error{"model body checksum mismatch"};
  if (raw_size > kMaxModelBodyBytes) return Error{"model body claims " + std::to_string(raw_size) + " bytes"};
  if (compression == kStored) {
    if (raw_size != body.size()) return Error{"model body size does not match its header"};
    return decode_body(body);
  }
  if (compression != kZstd) return Error{"model body compression " + std::to_string(compression) + " is unknown"};
  if (ZSTD_getFrameContentSize(body.data(), body.size()) != raw_size)
    return Error{"model body's zstd frame does not hold its " + std::to_string(raw_size) + " bytes"};
  std::vector<std::uint8_t> raw(raw_size);
  const std::size_t size = ZSTD_decompress(raw.data(), raw.size(), body.data(), body.size());
  if (ZSTD_isError(size) || size != raw.size()) return Error{"model body does not decompress"};
  return decode_body(raw);
}

}  // namespace fvss::formats
