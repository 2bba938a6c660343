// What the model optimiser measures before and after each of its steps, summed over the meshes
// drawn at the finest level of detail: triangles, vertices, bytes as drawn and as stored, draw
// calls, and meshoptimizer's GPU figures (post-transform cache misses per triangle for a
// 16-entry FIFO cache, overdraw seen from 6 directions, vertex fetch bytes over the buffer size).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "formats/model.h"

namespace fvss::pipeline {

struct MeshStats {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t draw_calls = 0;
  std::size_t gpu_bytes = 0;  // as the runtime draws: 32-byte float vertices, 16- or 32-bit indices
  double acmr = 0;            // transformed vertices per triangle (lower is better; 0.5 is the ideal)
  double overdraw = 0;        // shaded pixels per covered pixel (1 is the ideal)
  double overfetch = 0;       // fetched vertex bytes over the buffer's size (1 is the ideal)
};

inline constexpr std::size_t kDrawnVertexBytes = 32;  // float position, normal, texture coordinate

MeshStats measure_meshes(const std::vector<const formats::ModelMesh*>& meshes);

// One line of a report: "name: 12,400 -> 9,100 triangles, ..." with the figures that changed.
std::string describe_change(const std::string& step, const MeshStats& before, const MeshStats& after);

}  // namespace fvss::pipeline
