// The aircraft the viewer draws: the configuration's model file (.fvm, formats/model.h, made by
// `fvss-db model`) as a scene::AircraftNode whose moving parts follow the flight model's pose
// (propeller, gear legs, ailerons, elevator, rudder, flaps).
#pragma once

#include <filesystem>

#include "formats/result.h"
#include "runtime/fdm/simulation.h"
#include "runtime/scene/aircraft_node.h"

namespace fvss::app {

// One error line naming the file: missing, unreadable, not a model, or a model without parts.
Result<scene::AircraftNode> load_aircraft_model(const std::filesystem::path& file);

// The parts' channel values at an interpolated pose. Legs the vehicle lacks stay down; the
// model's door is the canopy, which the flight model does not open, so it stays closed.
scene::AircraftPartsState parts_state(const fdm::Pose& pose);

}  // namespace fvss::app
