// Models from any format assimp reads (glTF/GLB, OBJ, FBX, 3DS, Collada, ...) as a SourceModel:
// triangles only (points and lines dropped), normals generated where missing, materials
// (base/diffuse colour, opacity, specular, emissive, two-sided, glTF alpha mode, the diffuse
// texture, embedded or a file next to the model), and the node hierarchy with its names and
// transforms, under one root node that turns the source's axes into the model frame
// (formats/model.h: x forward, y left, z up) and scales its units to metres.
#pragma once

#include <string>

#include "formats/result.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

// Which source direction is the model's forward (+x) and up (+z): "+x", "-x", "+y", ... The
// default is glTF's convention (+z forward, +y up).
struct SourceAxes {
  std::string forward = "+z";
  std::string up = "+y";
  double scale_to_m = 1;  // e.g. 0.01 for a model in centimetres
};

inline constexpr const char* kSourceAxesNodeName = "source_axes";

Result<SourceModel> import_model(const std::string& path, const SourceAxes& axes);

}  // namespace fvss::pipeline
