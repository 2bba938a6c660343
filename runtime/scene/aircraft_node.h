// The aircraft as the viewer draws it: a model file's graph whose moving parts follow the flight
// model. The viewer calls update() once a frame (in the update traversal) with the FDM's
// outputs; every level-of-detail copy of every part moves alike.
#pragma once

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <array>
#include <string>
#include <vector>

#include "formats/model.h"
#include "formats/result.h"
#include "runtime/scene/model_node.h"

namespace fvss::scene {

// Channel values in formats/model.h's units: the surfaces in radians with the flight model's
// signs (runtime/fdm/controls.h SurfaceDeflections), gear per leg and door in 0..1.
struct AircraftPartsState {
  double propeller_angle_rad = 0;
  std::array<double, 3> gear_extension{1, 1, 1};  // nose, left, right: 0 retracted .. 1 down
  double door_open = 0;                           // 0 closed .. 1 open
  double elevator_rad = 0;
  double aileron_rad = 0;
  double rudder_rad = 0;
  double flaps_rad = 0;
};

class AircraftNode {
 public:
  // Fails when the model has no moving part at all (a culture model given as the aircraft).
  static Result<AircraftNode> create(const formats::Model& model);

  // The aircraft in its model frame (x forward, y left, z up); the viewer places it.
  osg::MatrixTransform* node() const { return root_.get(); }
  void update(const AircraftPartsState& state);

  // Names of the moving parts (one entry per model node, not per level copy).
  std::vector<std::string> part_names() const;
  const ModelGraph& graph() const { return graph_; }

 private:
  AircraftNode() = default;
  ModelGraph graph_;
  osg::ref_ptr<osg::MatrixTransform> root_;
};

// The value of a part's channel in a parts state (0 for kNone).
double channel_value(const AircraftPartsState& state, formats::PartChannel channel, int index);

}  // namespace fvss::scene
