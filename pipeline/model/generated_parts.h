// What the generated aircraft (kitty_hawk.h, f16.h) are built from besides shapes: materials,
// nodes with their meshes, and hinged moving parts.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

formats::ModelMaterial material(const char* name, std::array<float, 4> rgba, float specular, float shininess,
                                formats::AlphaMode alpha = formats::AlphaMode::kOpaque, bool double_sided = false);

// A rotation about the hinge line from a to b (model frame): motion = offset + gain * value,
// clamped to [min, max].
formats::PartMotion hinge_motion(formats::PartChannel channel, std::uint8_t index, const Vec3f& a, const Vec3f& b,
                                 float offset, float gain, float min_rad, float max_rad);
// Appends a node with its meshes (empty meshes are dropped); returns its index.
std::uint32_t add_part(SourceModel& model, const char* name, std::int32_t parent, std::vector<SourceMesh> meshes,
                       const formats::PartMotion& motion);
std::uint32_t add_part(SourceModel& model, const char* name, std::int32_t parent, SourceMesh mesh,
                       const formats::PartMotion& motion);

}  // namespace fvss::pipeline
