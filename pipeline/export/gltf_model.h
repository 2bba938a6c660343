// A model file (formats/model.h: culture or aircraft) in glTF, its finest level with its
// materials and textures embedded; model axes x, y, z up become glTF's x, z, -y.
//  - model_instance_mesh: one mesh in the model's space, every node's rest transform baked into
//    its vertices, for EXT_mesh_gpu_instancing (whose instance transforms apply in the node's
//    own space, so a node tree cannot be instanced as it is). A billboard (a tree the runtime
//    turns to face the eye, which glTF cannot) becomes two crossed copies of its quads, both
//    sides drawn.
//  - model_glb: a file of its own, the node tree kept with each node named as the model's part
//    (propeller, elevator ...) at its rest transform, for tools that animate parts by name.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/model.h"
#include "pipeline/export/glb_writer.h"

namespace fvss::pipeline::exporting {

struct InstanceMesh {
  int mesh = -1;
  float radius_m = 0;  // of the mesh's vertices about the model's origin
};

InstanceMesh model_instance_mesh(GlbWriter& glb, const formats::Model& model);

std::vector<std::uint8_t> model_glb(const formats::Model& model, const std::string& generator);

}  // namespace fvss::pipeline::exporting
