// The OpenSceneGraph form of a model file (formats/model.h): a node per model node (an
// osg::MatrixTransform holding its rest transform and, for a moving part, its motion), one
// osg::Geometry per mesh (float vertices in VBOs), one state set per material, and the level
// of detail chain as an osg::LOD over one copy of the hierarchy per level (meshes a level
// leaves unchanged are the same osg::Geometry in both). Culture instances share one ModelGraph
// (the same osg::Geometry under many transforms); the aircraft owns one and moves its parts.
// Pure construction without GL: safe on worker threads.
#pragma once

#include <osg/Geometry>
#include <osg/LOD>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <string>
#include <vector>

#include "formats/model.h"

namespace fvss::scene {

// A moving part's transform in one level's copy of the hierarchy.
struct PartHandle {
  std::string name;
  formats::PartMotion motion;
  osg::Matrixd rest;                  // the node's rest transform (T R S)
  osg::MatrixTransform* transform;    // owned by the graph
};

struct ModelGraph {
  osg::ref_ptr<osg::Group> root;    // an osg::LOD when the model has more than one level
  std::vector<PartHandle> parts;    // every moving part, in every level's copy
  std::vector<osg::ref_ptr<osg::Geometry>> geometries;  // one per model mesh
};

// Precondition: formats::check_model(model) is Ok (decode_model guarantees it).
ModelGraph build_model_graph(const formats::Model& model, const std::string& name);

// The part's local matrix for a channel value: rest * T(pivot) * M(motion) * T(-pivot), the
// motion clamped to its range when limited (formats/model.h).
osg::Matrixd part_matrix(const PartHandle& part, double channel_value);

// OSG's matrices multiply row vectors (p' = p M): this is the model frame's rotation to the
// flight model's body axes (x forward, y right, z down), 180 degrees about x.
osg::Matrixd model_to_body();

}  // namespace fvss::scene
