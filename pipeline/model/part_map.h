// The parts map: a small JSON file that says which nodes of an imported model are the moving
// parts and how they move, and how the model's axes and units relate to ours. Example:
//
//   { "axes": { "forward": "+z", "up": "+y" }, "scale": 1.0,
//     "parts": {
//       "Prop":     { "channel": "propeller", "axis": [1, 0, 0], "pivot": [2.7, 0, 0] },
//       "GearL":    { "channel": "gear", "index": 1, "axis": [1, 0, 0], "pivot": [-0.3, 1.7, -0.5],
//                     "offset_deg": -85, "gain_deg": 85, "min_deg": -85, "max_deg": 0 },
//       "Door":     { "channel": "door", "axis": [1, 0, 0], "pivot": [0, 0, 1], "gain_deg": 70,
//                     "min_deg": 0, "max_deg": 70 },
//       "Elevator": { "channel": "elevator", "axis": [0, 1, 0], "pivot": [-4.2, 0, 0.3], "gain": -1,
//                     "min_deg": -15, "max_deg": 25 } } }
//
// Channels and their units: formats/model.h (propeller, gear, door, aileron, elevator, rudder,
// flaps). "motion" is "rotation" (default) or "translation"; pivot and axis are in the model
// frame (after "axes" and "scale"), metres; motion = offset + gain * channel value, in
// radians ("offset", "gain", "min", "max", or the same with "_deg") or metres for translations.
// Without "min"/"max" a motion is unlimited. Every failure names the file and the field.
#pragma once

#include <map>
#include <string>

#include "formats/model.h"
#include "formats/result.h"
#include "pipeline/model/assimp_import.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

struct PartSpec {
  formats::PartMotion motion;  // pivot and axis in the model frame here
  bool has_pivot = false;      // without one, the pivot is the node's origin
};

struct PartMap {
  SourceAxes axes;
  std::map<std::string, PartSpec> parts;  // by node name
};

Result<PartMap> read_part_map(const std::string& path);
Result<PartMap> parse_part_map(const std::string& json_text, const std::string& name);

// Sets each named node's motion (pivot and axis turned into the node's frame). Fails, naming
// the node and listing the model's node names, when a mapped node is absent or ambiguous.
Status apply_part_map(const PartMap& map, SourceModel& model, const std::string& model_name);

}  // namespace fvss::pipeline
