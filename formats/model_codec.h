// The .fvm model file: one Model, losslessly, versioned and checksummed (byte layout:
// formats/VISUAL-FORMATS.md). Pure functions: the pipeline encodes, the runtime decodes on any
// thread. Decoding treats its input as hostile: sizes are checked before they are used,
// nothing is allocated beyond a fixed bound, any defect is one error line, never a crash.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "formats/model.h"
#include "formats/result.h"

namespace fvss::formats {

inline constexpr std::size_t kMaxModelNodes = 4096;
inline constexpr std::size_t kMaxModelMeshes = 65536;
inline constexpr std::size_t kMaxModelMaterials = 4096;
inline constexpr std::size_t kMaxModelTextures = 256;
inline constexpr std::size_t kMaxModelLods = 8;
inline constexpr std::uint32_t kMaxModelTextureExtent = 4096;
inline constexpr std::uint32_t kMaxMeshVertices = 1u << 22;
inline constexpr std::uint32_t kMaxMeshIndices = 3u << 23;
inline constexpr std::size_t kMaxModelNameBytes = 255;
// A whole model, decompressed: far above the aircraft (about 1 MiB) and any culture model.
inline constexpr std::size_t kMaxModelBodyBytes = std::size_t{256} << 20;

// Ok when every index names something (materials, textures, meshes, parents earlier than their
// child), every node has one mesh list per level, levels' switch distances strictly increase,
// every float is finite, rotations and axes are unit length (to 1e-3), steps positive, names at
// most kMaxModelNameBytes, counts within the limits above, and a billboard is a single node.
Status check_model(const Model& model);

// Precondition: check_model(model) is Ok (asserted). Same model, same bytes.
std::vector<std::uint8_t> encode_model(const Model& model);

Result<Model> decode_model(std::span<const std::uint8_t> bytes);

// A vertex's position in the mesh's (node's) frame, metres.
std::array<float, 3> vertex_position(const ModelMesh& mesh, const ModelVertex& vertex);
std::array<float, 2> vertex_uv(const ModelMesh& mesh, const ModelVertex& vertex);

}  // namespace fvss::formats
