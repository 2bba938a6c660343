// A model (.fvm file, formats/model_codec.h): the database's format for the aircraft and for
// culture models. Quantised meshes, materials, embedded textures, a node hierarchy whose named
// parts carry a pivot, an axis and a range so the runtime moves them, and a chain of levels of
// detail with their switch distances and measured errors.
//
// Frames: right-handed, metres, z up. Aircraft: x forward (nose), y left (port wing), z up,
// origin at the aircraft's reference point; the FDM's body axes (x forward, y right, z down)
// are this frame turned 180 degrees about x. Culture: origin at the base centre on the ground.
//
// A node's local transform is T(translation) * R(rotation) * S(scale) relative to its parent;
// a moving part then applies its motion about its pivot: local * T(pivot) * M(motion) * T(-pivot),
// where M is a rotation by `motion` radians about `axis` (right-handed) or a translation by
// `motion` metres along it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fvss::formats {

inline constexpr std::uint16_t kModelFormatVersion = 1;

struct ModelVertex {
  std::array<std::uint16_t, 3> position_q{};  // position = position_offset_m + q * position_step_m, per axis
  std::array<std::int8_t, 2> normal_oct{};    // unit normal, octahedral snorm8 (as formats/tile.h)
  std::array<std::uint16_t, 2> uv_q{};        // texture coordinate = uv_offset + q * uv_step

  bool operator==(const ModelVertex&) const = default;
};
static_assert(sizeof(ModelVertex) == 12, "the vertex codec needs a multiple-of-4 stride");

struct ModelMesh {
  std::uint32_t material = 0;
  std::array<float, 3> position_offset_m{};
  std::array<float, 3> position_step_m{1, 1, 1};
  std::array<float, 2> uv_offset{};
  std::array<float, 2> uv_step{1, 1};
  std::vector<ModelVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise front faces

  bool operator==(const ModelMesh&) const = default;
};

enum class AlphaMode : std::uint8_t { kOpaque = 0, kMask = 1, kBlend = 2 };  // kMask: alpha test at 0.5

struct ModelMaterial {
  std::string name;
  std::array<float, 4> base_color{1, 1, 1, 1};  // RGBA in 0..1, multiplies the texture
  std::array<float, 3> emissive{0, 0, 0};
  float specular = 0;   // 0..1
  float shininess = 0;  // Phong exponent, 0..128
  std::int32_t texture = -1;  // index into Model::textures, -1: none
  AlphaMode alpha_mode = AlphaMode::kOpaque;
  bool double_sided = false;

  bool operator==(const ModelMaterial&) const = default;
};

struct ModelTexture {
  std::string name;
  std::uint32_t width = 0;  // 1..4096
  std::uint32_t height = 0;
  bool repeat = true;  // wrap mode: repeat, or clamp to edge
  std::vector<std::uint8_t> rgba;  // width * height RGBA8 texels, row 0 at t = 0 (bottom, as OpenGL)

  bool operator==(const ModelTexture&) const = default;
};

// What drives a moving part, and the unit of its channel value:
//   kPropeller  propeller angle, rad (any value)        kGear   extension of leg channel_index, 0 up .. 1 down
//   kDoor       0 closed .. 1 open                     kFlaps  flap deflection, rad, trailing edge down > 0
//   kAileron    right aileron deflection, rad, trailing edge down > 0 (the left one moves opposite)
//   kElevator   rad, trailing edge down > 0            kRudder rad, trailing edge left > 0
// (the surface signs are the flight model's, runtime/fdm/controls.h SurfaceDeflections).
enum class PartChannel : std::uint8_t {
  kNone = 0, kPropeller = 1, kGear = 2, kDoor = 3, kAileron = 4, kElevator = 5, kRudder = 6, kFlaps = 7,
};
inline constexpr int kPartChannelCount = 8;
enum class MotionKind : std::uint8_t { kRotation = 0, kTranslation = 1 };

struct PartMotion {
  PartChannel channel = PartChannel::kNone;
  std::uint8_t channel_index = 0;  // gear leg (0 nose, 1 left, 2 right); 0 for other channels
  MotionKind kind = MotionKind::kRotation;
  std::array<float, 3> pivot_m{};    // in the node's frame
  std::array<float, 3> axis{1, 0, 0};  // unit, in the node's frame
  // motion = offset + gain * channel value (rad or m), clamped to [min, max] when limited.
  float offset = 0;
  float gain = 1;
  bool limited = false;
  float min = 0;
  float max = 0;

  bool operator==(const PartMotion&) const = default;
};

struct ModelNode {
  std::string name;
  std::int32_t parent = -1;  // index of an earlier node, -1 for a root
  std::array<float, 3> translation_m{};
  std::array<float, 4> rotation{0, 0, 0, 1};  // unit quaternion x, y, z, w
  std::array<float, 3> scale{1, 1, 1};
  // lod_meshes[l]: indices into Model::meshes drawn at this node when level l is selected; one
  // entry per Model::lods entry.
  std::vector<std::vector<std::uint32_t>> lod_meshes;
  PartMotion motion;  // channel kNone: a rigid node

  bool operator==(const ModelNode&) const = default;
};

struct ModelLod {
  // Level l is drawn while the eye is nearer than lods[l].switch_out_m and not nearer than
  // lods[l - 1].switch_out_m: distances strictly increase.
  float switch_out_m = 0;
  float error_m = 0;  // measured deviation of this level's surface from level 0's (0 for level 0)

  bool operator==(const ModelLod&) const = default;
};

// kBillboard: the runtime turns the model about its z axis to face the eye (trees).
enum class ModelKind : std::uint8_t { kObject = 0, kBillboard = 1 };

struct Model {
  std::string name;
  ModelKind kind = ModelKind::kObject;
  std::vector<ModelLod> lods;
  std::vector<ModelMaterial> materials;
  std::vector<ModelTexture> textures;
  std::vector<ModelMesh> meshes;
  std::vector<ModelNode> nodes;

  bool operator==(const Model&) const = default;
};

}  // namespace fvss::formats
