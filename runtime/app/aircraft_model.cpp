#include "runtime/app/aircraft_model.h"

#include <algorithm>
#include <vector>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/model_codec.h"

namespace fvss::app {

Result<scene::AircraftNode> load_aircraft_model(const std::filesystem::path& file) {
  auto bytes = formats::read_file(file, formats::kMaxDatabaseFileBytes, "aircraft.model: " + file.string());
  if (!bytes) return bytes.take_error();
  auto model = formats::decode_model(*bytes);
  if (!model) return Error{"aircraft.model: " + file.string() + ": " + model.error()};
  auto node = scene::AircraftNode::create(*model);
  if (!node) return Error{"aircraft.model: " + file.string() + ": " + node.error()};
  return node;
}

scene::AircraftPartsState parts_state(const fdm::Pose& pose) {
  scene::AircraftPartsState s;
  s.propeller_angle_rad = pose.propeller_angle;
  const std::size_t legs = std::min(pose.gear_extension.size(), s.gear_extension.size());
  for (std::size_t i = 0; i < legs; ++i) s.gear_extension[i] = pose.gear_extension[i];
  s.elevator_rad = pose.surfaces.elevator;
  s.aileron_rad = pose.surfaces.aileron;
  s.rudder_rad = pose.surfaces.rudder;
  s.flaps_rad = pose.surfaces.flaps;
  return s;
}

}  // namespace fvss::app
