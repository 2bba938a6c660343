#include "runtime/scene/aircraft_node.h"

#include <algorithm>

namespace fvss::scene {

double channel_value(const AircraftPartsState& state, formats::PartChannel channel, int index) {
  using formats::PartChannel;
  switch (channel) {
    case PartChannel::kPropeller: return state.propeller_angle_rad;
    case PartChannel::kGear: return state.gear_extension[static_cast<std::size_t>(std::clamp(index, 0, 2))];
    case PartChannel::kDoor: return state.door_open;
    case PartChannel::kAileron: return state.aileron_rad;
    case PartChannel::kElevator: return state.elevator_rad;
    case PartChannel::kRudder: return state.rudder_rad;
    case PartChannel::kFlaps: return state.flaps_rad;
    case PartChannel::kNone: break;
  }
  return 0;
}

Result<AircraftNode> AircraftNode::create(const formats::Model& model) {
  AircraftNode aircraft;
  aircraft.graph_ = build_model_graph(model, model.name);
  if (aircraft.graph_.parts.empty())
    return Error{"model '" + model.name + "' has no moving parts: it cannot be the aircraft"};
  aircraft.root_ = new osg::MatrixTransform;
  aircraft.root_->setName("aircraft");
  aircraft.root_->addChild(aircraft.graph_.root);
  aircraft.update({});
  return aircraft;
}

void AircraftNode::update(const AircraftPartsState& state) {
  for (PartHandle& part : graph_.parts)
    part.transform->setMatrix(part_matrix(part, channel_value(state, part.motion.channel, part.motion.channel_index)));
}

std::vector<std::string> AircraftNode::part_names() const {
  std::vector<std::string> names;
  for (const PartHandle& part : graph_.parts)
    if (std::find(names.begin(), names.end(), part.name) == names.end()) names.push_back(part.name);
  return names;
}

}  // namespace fvss::scene
